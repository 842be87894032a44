#pragma once
// The --out of run, verify and study: checked before anything runs or is written.
#include <string>

#include "pendular/output_directory.hpp"  // make_out_folder

namespace pendular::app {

// --out must name a folder that exists or can be made: refuse a file, or a path whose
// nearest existing ancestor is not a writable folder, with a sentence (exit 2) before
// anything runs, instead of a raw "filesystem error" later. Nothing is created here,
// so that --check still writes nothing.
void refuse_unusable_out(const std::string& out);

// (Making it: make_out_folder, pendular/output_directory.hpp.)

}  // namespace pendular::app
