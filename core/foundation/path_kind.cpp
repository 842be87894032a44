#include "pendular/path_kind.hpp"

#include <filesystem>
#include <system_error>

#include "pendular/error.hpp"

namespace pendular {

PathKind path_kind(const std::string& path, const std::string& what, const std::string& allowed) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw InputError(what + " cannot be used (" + ec.message() + "); allowed: " + allowed + ".");
  switch (st.type()) {
    case fs::file_type::not_found:
    case fs::file_type::none:
      return PathKind::missing;
    case fs::file_type::directory:
      return PathKind::folder;
    case fs::file_type::regular:
      return PathKind::file;
    default:
      return PathKind::other;
  }
}

}  // namespace pendular
