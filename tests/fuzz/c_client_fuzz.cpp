// Fuzz target: the plain-C client's reader (controller/clients/c/), what it
// makes of the byte stream a simulator sends it on stdin. Its main() is
// built as rowguide_c_client_main (tests/fuzz/CMakeLists.txt) and runs with
// the input as its stdin and /dev/null as its stdout. Any exit status is
// fine; a crash, a sanitizer report or a leak is a finding.

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fd_stdio.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int rowguide_c_client_main(void);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const int replies = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  FUZZ_REQUIRE(replies >= 0);
  const int saved_in = ::dup(STDIN_FILENO);
  const int saved_out = ::dup(STDOUT_FILENO);
  const int input = rowsim::fuzz::inputDescriptor(data, size);
  ::dup2(input, STDIN_FILENO);
  ::dup2(replies, STDOUT_FILENO);
  rowguide_c_client_main();
  ::dup2(saved_in, STDIN_FILENO);
  ::dup2(saved_out, STDOUT_FILENO);
  ::close(saved_in);
  ::close(saved_out);
  ::close(input);
  return 0;
}
