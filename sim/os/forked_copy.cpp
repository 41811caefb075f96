#include "sim/os/forked_copy.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

namespace rowsim {
namespace {

// The numbers of the entries of a /proc folder that are numbers.
std::vector<int> numberedEntries(const char* folder) {
  std::vector<int> numbers;
  DIR* dir = ::opendir(folder);
  if (dir == nullptr) return numbers;
  while (const dirent* entry = ::readdir(dir)) {
    char* end = nullptr;
    const long n = std::strtol(entry->d_name, &end, 10);
    if (end != entry->d_name && *end == '\0') numbers.push_back(static_cast<int>(n));
  }
  ::closedir(dir);
  return numbers;
}

}  // namespace

bool isSingleThreaded() { return numberedEntries("/proc/self/task").size() == 1; }

void closeCloseOnExecDescriptors() {
  // Listed first, closed after: the listing's own descriptor is gone by then.
  for (const int fd : numberedEntries("/proc/self/fd")) {
    if (fd <= STDERR_FILENO) continue;
    const int flags = ::fcntl(fd, F_GETFD);
    if (flags >= 0 && (flags & FD_CLOEXEC) != 0) ::close(fd);
  }
}

}  // namespace rowsim
