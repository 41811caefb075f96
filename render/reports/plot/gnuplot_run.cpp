#include "render/reports/plot/gnuplot_run.hpp"

#include <cstdint>
#include <stdexcept>

#include "sim/process/child_process.hpp"
#include "sim/process/executable_search.hpp"

namespace rowsim::plot {
namespace {

constexpr const char* kProgram = "gnuplot";
// gnuplot reads a script on its standard input a byte at a time (a
// system call each: 0.2 s for a figure's 150 kB), but a script file it
// names through stdio's buffer: so it is given its standard input as one.
constexpr const char* kScriptFromStandardInput = "/dev/stdin";

}  // namespace

bool gnuplotAvailable() { return findExecutable(kProgram).has_value(); }

GnuplotRun runGnuplot(const std::string& script) {
  ChildProcess gnuplot(
      {kProgram, kScriptFromStandardInput},
      ChildOutputs{ChildOutputs::Stdout::kDiscard, ChildOutputs::Stderr::kKeepTail, ""});
  // kClosed means gnuplot stopped reading (it exited): its status says why.
  gnuplot.writeAll(reinterpret_cast<const std::uint8_t*>(script.data()), script.size(),
                   Deadline::max());
  const ExitStatus status = gnuplot.waitForExit();
  return GnuplotRun{status.signalled ? 128 + status.code : status.code, gnuplot.stderrTail()};
}

}  // namespace rowsim::plot
