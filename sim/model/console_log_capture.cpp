#include "sim/model/console_log_capture.hpp"

#include <console_bridge/console.h>

#include <algorithm>
#include <mutex>

namespace rowsim::model {
namespace {

// console_bridge has one handler for the whole process.
std::mutex& captureMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

class ConsoleLogCapture::Handler : public console_bridge::OutputHandler {
 public:
  struct Message {
    std::string text;
    console_bridge::LogLevel level;
    const char* file;  // urdfdom passes __FILE__, a string literal
    int line;
  };

  Handler()
      : lock_(captureMutex()),
        previous_handler_(console_bridge::getOutputHandler()),
        previous_level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(this);
    // Errors must reach the capture even where the process silenced them;
    // a lower level the process chose stays, so nothing it wanted is lost.
    console_bridge::setLogLevel(std::min(previous_level_, console_bridge::CONSOLE_BRIDGE_LOG_WARN));
  }

  ~Handler() override {
    console_bridge::useOutputHandler(previous_handler_);
    console_bridge::setLogLevel(previous_level_);
    if (previous_handler_ == nullptr) return;
    for (const Message& m : messages_) {
      if (m.level != console_bridge::CONSOLE_BRIDGE_LOG_ERROR && m.level >= previous_level_) {
        previous_handler_->log(m.text, m.level, m.file, m.line);
      }
    }
  }

  void log(const std::string& text, console_bridge::LogLevel level, const char* file,
           int line) override {
    messages_.push_back({text, level, file, line});
  }

  std::vector<std::string> errors() const {
    std::vector<std::string> texts;
    for (const Message& m : messages_) {
      if (m.level == console_bridge::CONSOLE_BRIDGE_LOG_ERROR) texts.push_back(m.text);
    }
    return texts;
  }

 private:
  std::lock_guard<std::mutex> lock_;
  console_bridge::OutputHandler* previous_handler_;
  console_bridge::LogLevel previous_level_;
  std::vector<Message> messages_;
};

ConsoleLogCapture::ConsoleLogCapture() : handler_(std::make_unique<Handler>()) {}

ConsoleLogCapture::~ConsoleLogCapture() = default;

std::vector<std::string> ConsoleLogCapture::errors() const { return handler_->errors(); }

}  // namespace rowsim::model
