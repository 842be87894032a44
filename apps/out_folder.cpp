#include "out_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "pendular/error.hpp"

namespace pendular::app {

void refuse_unusable_out(const std::string& out) {
  namespace fs = std::filesystem;
  const std::string allowed = "; allowed: a folder path that exists or can be created and written.";
  if (out.empty()) throw InputError("--out '' is refused (it is empty)" + allowed);
  std::error_code ec;
  fs::path p = fs::absolute(out, ec);
  if (ec) throw InputError("--out '" + out + "' is refused (" + ec.message() + ")" + allowed);
  if (fs::exists(p, ec) && !fs::is_directory(p, ec)) throw InputError("--out '" + out + "' is a file" + allowed);
  while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  if (!fs::is_directory(p, ec))
    throw InputError("--out '" + out + "' is refused: '" + p.string() + "' is not a folder" + allowed);
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    throw InputError("--out '" + out + "' is refused: '" + p.string() + "' cannot be written (" + std::strerror(errno) +
                     ")" + allowed);
}

}  // namespace pendular::app
