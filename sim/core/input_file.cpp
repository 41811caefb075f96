#include "sim/core/input_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "sim/core/input_error.hpp"

namespace rowsim {
namespace {

std::string kindOf(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::fifo:
      return "a FIFO";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return "of an unknown kind";
  }
}

}  // namespace

std::string readInputFile(const std::filesystem::path& file, const std::string& expected) {
  std::error_code ec;
  const std::filesystem::file_type type = std::filesystem::status(file, ec).type();
  if (type == std::filesystem::file_type::not_found) {
    throw InputError(file, "no such file; expected " + expected);
  }
  if (ec) {
    throw InputError(file, "cannot examine the file (" + ec.message() + "); expected " + expected);
  }
  if (type != std::filesystem::file_type::regular) {
    throw InputError(file, "is " + kindOf(type) + ", not a regular file; expected " + expected);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file, std::string("cannot open the file (") + std::strerror(errno) +
                               "); expected " + expected);
  }
  // One byte more than the limit tells a file at the limit from a larger one.
  std::string text;
  std::array<char, 1 << 16> chunk{};
  while (text.size() <= kMaxInputFileBytes && in) {
    in.read(chunk.data(), static_cast<std::streamsize>(
                              std::min(chunk.size(), kMaxInputFileBytes + 1 - text.size())));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(file, "read failed; expected " + expected);
  if (text.size() > kMaxInputFileBytes) {
    throw InputError(file, "is larger than 16 MiB, the most rowsim reads; expected " + expected);
  }
  return text;
}

}  // namespace rowsim
