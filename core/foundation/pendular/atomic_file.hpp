#pragma once
// Files written whole or not at all: the one way every output of Pendular (summary,
// checkpoints, CSV headers, snapshots, study tables) replaces a file.
#include <string>

namespace pendular {

// Replaces `path` by a file holding `bytes`: written to PATH.tmp.PID (the process id:
// two processes never share a temporary file), renamed over PATH, so readers and a
// killed writer see either the old or the new complete file. `sync`:
// fsync the file and its directory too (survives a power loss, costs a disk flush).
// RunError, naming the file and the system's reason, on failure; the old file stays.
void write_file_atomically(const std::string& path, const std::string& bytes, bool sync);

}  // namespace pendular
