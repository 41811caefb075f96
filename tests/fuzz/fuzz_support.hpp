#pragma once
// What the fuzz targets share: a scratch folder of their own for the loaders
// that read files, and a check that stops the fuzzer on a broken promise.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace rowsim::fuzz {

// A fresh folder under the system's temp folder, made on first use and
// removed when the process exits normally (a crash leaves it for a look).
inline const std::filesystem::path& scratchFolder() {
  struct Folder {
    std::filesystem::path path;
    Folder() {
      std::string name = (std::filesystem::temp_directory_path() / "rowsim-fuzz-XXXXXX").string();
      if (::mkdtemp(name.data()) == nullptr) {
        std::perror("rowsim fuzz: mkdtemp");
        std::abort();
      }
      path = name;
    }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

inline void writeFile(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "rowsim fuzz: cannot write %s\n", file.string().c_str());
    std::abort();
  }
}

inline void copyFile(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::create_directories(to.parent_path());
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}

}  // namespace rowsim::fuzz

// A property the code under test promises; a violation is a finding, so it
// aborts like a crash and libFuzzer keeps the input.
#define FUZZ_REQUIRE(condition)                                                            \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      std::fprintf(stderr, "%s:%d: broken promise: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                        \
    }                                                                                      \
  } while (false)
