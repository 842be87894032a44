#pragma once
// The --out of run, verify and study: checked before anything runs or is written.
#include <string>

namespace pendular::app {

// --out must name a folder that exists or can be made: refuse a file, or a path whose
// nearest existing ancestor is not a writable folder, with a sentence (exit 2) before
// anything runs, instead of a raw "filesystem error" later. Nothing is created here,
// so that --check still writes nothing.
void refuse_unusable_out(const std::string& out);

// --out made, where a command is about to write into it: a folder the checks above
// could not see to be unusable (under /proc, say) is refused with a sentence (exit 2),
// not a raw "filesystem error" (exit 1).
void make_out_folder(const std::string& out);

}  // namespace pendular::app
