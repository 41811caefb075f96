#include "sim/input/input_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "sim/core/file_kind.hpp"
#include "sim/core/input_error.hpp"

namespace rowsim {

std::string readInputFile(const std::filesystem::path& file, const std::string& expected) {
  if (const std::string problem = notARegularFile(file); !problem.empty()) {
    throw InputError(file, problem + "; expected " + expected);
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
