#include "render/reports/plot/gnuplot_run.hpp"

#include <cstdint>
#include <stdexcept>

#include "sim/process/child_process.hpp"
#include "sim/process/executable_search.hpp"

namespace rowsim::plot {
namespace {

constexpr const char* kProgram = "gnuplot";

}  // namespace

bool gnuplotAvailable() { return findExecutable(kProgram).has_value(); }

GnuplotRun runGnuplot(const std::string& script) {
  ChildProcess gnuplot({kProgram}, ChildOutputs{ChildOutputs::Stdout::kDiscard,
                                                ChildOutputs::Stderr::kKeepTail, ""});
  // kClosed means gnuplot stopped reading (it exited): its status says why.
  gnuplot.writeAll(reinterpret_cast<const std::uint8_t*>(script.data()), script.size(),
                   Deadline::max());
  const ExitStatus status = gnuplot.waitForExit();
  return GnuplotRun{status.signalled ? 128 + status.code : status.code, gnuplot.stderrTail()};
}

}  // namespace rowsim::plot
