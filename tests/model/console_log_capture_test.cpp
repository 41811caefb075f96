// ConsoleLogCapture: collects urdfdom's console_bridge errors during a parse
// and leaves console_bridge as it found it.

#include "sim/model/console_log_capture.hpp"

#include <console_bridge/console.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rowsim::model {
namespace {

using ::testing::ElementsAre;

class RecordingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    texts.push_back(text);
    levels.push_back(level);
  }
  std::vector<std::string> texts;
  std::vector<console_bridge::LogLevel> levels;
};

// Installs a recording handler at a chosen level for one test.
class ConsoleLogCaptureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    outer_handler_ = console_bridge::getOutputHandler();
    outer_level_ = console_bridge::getLogLevel();
    console_bridge::useOutputHandler(&recorder_);
  }
  void TearDown() override {
    console_bridge::useOutputHandler(outer_handler_);
    console_bridge::setLogLevel(outer_level_);
  }
  RecordingHandler recorder_;

 private:
  console_bridge::OutputHandler* outer_handler_ = nullptr;
  console_bridge::LogLevel outer_level_ = console_bridge::CONSOLE_BRIDGE_LOG_WARN;
};

TEST_F(ConsoleLogCaptureTest, CollectsErrorsAndPassesWarningsOn) {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
  {
    ConsoleLogCapture capture;
    CONSOLE_BRIDGE_logError("link [a] has no geometry");
    CONSOLE_BRIDGE_logWarn("material undefined");
    EXPECT_THAT(capture.errors(), ElementsAre("link [a] has no geometry"));
    EXPECT_TRUE(recorder_.texts.empty());  // nothing reaches it during the capture
  }
  EXPECT_THAT(recorder_.texts, ElementsAre("material undefined"));
  EXPECT_EQ(console_bridge::getOutputHandler(), &recorder_);
}

TEST_F(ConsoleLogCaptureTest, SeesErrorsEvenWhereLoggingIsOff) {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  {
    ConsoleLogCapture capture;
    CONSOLE_BRIDGE_logError("joint [j] has no parent");
    CONSOLE_BRIDGE_logWarn("material undefined");
    EXPECT_THAT(capture.errors(), ElementsAre("joint [j] has no parent"));
  }
  EXPECT_TRUE(recorder_.texts.empty());  // the process had asked for silence
  EXPECT_EQ(console_bridge::getLogLevel(), console_bridge::CONSOLE_BRIDGE_LOG_NONE);
}

}  // namespace
}  // namespace rowsim::model
