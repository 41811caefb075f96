#pragma once
// Internal to rowsim_model. urdfdom reports what it dislikes through
// console_bridge, and for some faults (a <visual> without <geometry>, say) it
// only logs an error and drops the element. A capture collects those reports
// while urdfdom parses, so the loader can fail with one self-contained
// message instead of a model that silently lacks parts.

#include <memory>
#include <string>
#include <vector>

namespace rowsim::model {

class ConsoleLogCapture {
 public:
  // Installs the capture as console_bridge's process-wide handler, with at
  // least warnings and errors let through. Captures are serialised: a second one
  // waits until the first has ended.
  ConsoleLogCapture();
  // Restores the previous handler and log level, and hands it the captured
  // messages other than errors that its level lets through, so they are not
  // lost; the errors are the loader's to report.
  ~ConsoleLogCapture();
  ConsoleLogCapture(const ConsoleLogCapture&) = delete;
  ConsoleLogCapture& operator=(const ConsoleLogCapture&) = delete;

  // The error messages logged so far, oldest first.
  std::vector<std::string> errors() const;

 private:
  class Handler;
  std::unique_ptr<Handler> handler_;
};

}  // namespace rowsim::model
