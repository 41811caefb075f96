#pragma once
// Why a path a user names is not a regular file, in words for an error
// message: a folder or /dev/null given as a terrain or a mesh is said to be
// one, not reported as missing.

#include <filesystem>
#include <string>
#include <system_error>

namespace rowsim {

// "" for a regular file (or a link to one); otherwise "no such file", "is a
// directory, not a regular file", "is a character device, not a regular
// file", ..., or "cannot examine the file (REASON)".
inline std::string notARegularFile(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_type type = fs::status(file, ec).type();
  if (type == fs::file_type::not_found) return "no such file";
  if (ec) return "cannot examine the file (" + ec.message() + ")";
  switch (type) {
    case fs::file_type::regular:
      return "";
    case fs::file_type::directory:
      return "is a directory, not a regular file";
    case fs::file_type::character:
      return "is a character device, not a regular file";
    case fs::file_type::block:
      return "is a block device, not a regular file";
    case fs::file_type::fifo:
      return "is a FIFO, not a regular file";
    case fs::file_type::socket:
      return "is a socket, not a regular file";
    default:
      return "is of an unknown kind, not a regular file";
  }
}

}  // namespace rowsim
