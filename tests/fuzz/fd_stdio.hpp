#pragma once
// A fuzz input as a file descriptor: the bytes in an anonymous memory file,
// read from its start, for the co-simulation peers that read a stream.

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace rowsim::fuzz {

// A descriptor that reads `size` bytes of `data`, then end of input. The
// caller closes it.
inline int inputDescriptor(const std::uint8_t* data, std::size_t size) {
  const int fd = ::memfd_create("fuzz-input", 0);
  if (fd < 0) {
    std::perror("rowsim fuzz: memfd_create");
    std::abort();
  }
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) {
      std::perror("rowsim fuzz: write");
      std::abort();
    }
    done += static_cast<std::size_t>(n);
  }
  ::lseek(fd, 0, SEEK_SET);
  return fd;
}

}  // namespace rowsim::fuzz
