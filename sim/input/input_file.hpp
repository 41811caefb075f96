#pragma once
// Reading a file a user names (a scenario, a sweep, a CSV table). Only a
// regular file of at most kMaxInputFileBytes is read: a directory, a device
// (/dev/zero) or a FIFO is refused at once, before any endless or
// memory-filling read.

#include <cstddef>
#include <filesystem>
#include <string>

namespace rowsim {

inline constexpr std::size_t kMaxInputFileBytes = 16u << 20;  // 16 MiB

// The file's whole content. `expected` says what the file should be, for the
// messages ("a scenario file (YAML)"). Throws InputError naming the file.
std::string readInputFile(const std::filesystem::path& file, const std::string& expected);

}  // namespace rowsim
