#include "out_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "pendular/error.hpp"
#include "pendular/path_kind.hpp"

namespace pendular::app {

void refuse_unusable_out(const std::string& out) {
  namespace fs = std::filesystem;
  const std::string allowed_text = "a folder path that exists or can be created and written";
  const std::string allowed = "; allowed: " + allowed_text + ".";
  if (out.empty()) throw InputError("--out '' is refused (it is empty)" + allowed);
  std::error_code ec;
  fs::path p = fs::absolute(out, ec);
  if (ec) throw InputError("--out '" + out + "' is refused (" + ec.message() + ")" + allowed);
  // Each path from --out up to the nearest that exists: a loop of links or a name too
  // long is refused here, not met as a raw file-system error when the folder is made.
  PathKind kind = path_kind(p.string(), "--out '" + out + "'", allowed_text);
  if (kind != PathKind::missing && kind != PathKind::folder) throw InputError("--out '" + out + "' is a file" + allowed);
  while (kind == PathKind::missing && p.has_parent_path() && p.parent_path() != p) {
    p = p.parent_path();
    kind = path_kind(p.string(), "--out '" + out + "'", allowed_text);
  }
  if (kind != PathKind::folder)
    throw InputError("--out '" + out + "' is refused: '" + p.string() + "' is not a folder" + allowed);
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    throw InputError("--out '" + out + "' is refused: '" + p.string() + "' cannot be written (" + std::strerror(errno) +
                     ")" + allowed);
}

}  // namespace pendular::app
