#include "sim/process/executable_search.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace rowsim {
namespace {

bool isExecutableFile(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         ::access(path.c_str(), X_OK) == 0;
}

// $PATH, or the default that execvp uses when it is unset.
std::string searchPath() {
  if (const char* path = std::getenv("PATH")) {
    return path;
  }
  const std::size_t length = ::confstr(_CS_PATH, nullptr, 0);
  std::vector<char> buffer(length + 1, '\0');
  ::confstr(_CS_PATH, buffer.data(), buffer.size());
  return buffer.data();
}

}  // namespace

std::optional<std::string> findExecutable(const std::string& name) {
  if (name.empty()) {
    throw std::invalid_argument("findExecutable: the program name is empty");
  }
  if (name.find('/') != std::string::npos) {
    return isExecutableFile(name) ? std::optional<std::string>(name) : std::nullopt;
  }
  const std::string path = searchPath();
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find(':', begin), path.size());
    const std::string directory = path.substr(begin, end - begin);
    const std::string candidate = (directory.empty() ? "." : directory) + "/" + name;
    if (isExecutableFile(candidate)) {
      return candidate;
    }
    begin = end + 1;
  }
  return std::nullopt;
}

}  // namespace rowsim
