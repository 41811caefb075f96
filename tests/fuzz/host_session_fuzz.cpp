// Fuzz target: rowguide-host's session (controller/cosim/host/), what it
// makes of the byte stream a simulator sends it: the handshake, the scans,
// the goodbye, with the built-in rowguide behind it. The input is that
// stream; the host's replies go to /dev/null. Any exit status is fine (0 or
// 1, with an ERROR sent); a crash, a sanitizer report or an escaped
// exception is a finding.

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>

#include "controller/cosim/host/controller_library.h"
#include "controller/cosim/host/fd_channel.h"
#include "controller/cosim/host/host_session.h"
#include "tests/fuzz/fd_stdio.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rowguide::host::ControllerLibrary library("");
  static const int replies = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  FUZZ_REQUIRE(replies >= 0);
  const int input = rowsim::fuzz::inputDescriptor(data, size);
  rowguide::host::FdChannel channel(input, replies);
  const int status = rowguide::host::serve_session(channel, library, "rowguide-host fuzz");
  FUZZ_REQUIRE(status == 0 || status == 1);
  ::close(input);
  return 0;
}
