#pragma once
// What a path given on the command line or in a scene names, with the file system's own
// errors (a loop of symbolic links, a name too long, a folder that cannot be searched)
// turned into one sentence about the input that gave the path, instead of a raw
// std::filesystem error text later (session 29's audit).
#include <string>

namespace pendular {

enum class PathKind { missing, file, folder, other };

// `what` names the input in the sentence (e.g. "--out 'x'"); `allowed` ends it (e.g. "a
// folder path that exists or can be created and written"). Missing (no such file, or a
// parent that is not a folder) is a kind, not an error: the caller says what that means.
PathKind path_kind(const std::string& path, const std::string& what, const std::string& allowed);

}  // namespace pendular
