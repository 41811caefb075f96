#include "host_session.h"

#include <cstdint>
#include <vector>

namespace rowguide::host {
namespace {

int send_error(FdChannel& channel, const std::string& text) {
  std::vector<std::uint8_t> bytes;
  cosim::append_error({text}, &bytes);
  channel.write(bytes);
  return 1;
}

// Destroys the controller however the session ends.
class ControllerInstance {
 public:
  ControllerInstance(const ControllerLibrary& library, rg_controller* controller)
      : library_(library), controller_(controller) {}
  ~ControllerInstance() { library_.destroy(controller_); }
  ControllerInstance(const ControllerInstance&) = delete;
  ControllerInstance& operator=(const ControllerInstance&) = delete;
  rg_controller* get() const { return controller_; }

 private:
  const ControllerLibrary& library_;
  rg_controller* controller_;
};

// After the handshake: a command for every scan until the goodbye.
int serve_scans(FdChannel& channel, const ControllerLibrary& library, rg_controller* controller) {
  cosim::FrameView frame;
  cosim::Scan scan;
  std::vector<std::uint8_t> bytes;
  std::uint64_t answered = 0;
  while (channel.read(&frame)) {
    bytes.clear();
    if (frame.type == cosim::MessageType::kGoodbye) {
      cosim::decode_goodbye(frame);
      cosim::append_goodbye({answered}, &bytes);
      channel.write(bytes);
      return 0;
    }
    cosim::decode_scan(frame, &scan);
    const rg_scan view = scan.view();
    cosim::Command command{scan.sequence, {}};
    const int result = library.step(controller, &view, &command.command);
    if (result != RG_OK) {
      return send_error(channel, "rg_step failed with status " + std::to_string(result));
    }
    cosim::append_command(command, &bytes);
    if (!channel.write(bytes)) return 0;
    ++answered;
  }
  return 0;
}

}  // namespace

int serve_session(FdChannel& channel, const ControllerLibrary& library,
                  const std::string& host_name) {
  try {
    cosim::FrameView frame;
    if (!channel.read(&frame)) return 0;
    const cosim::Hello hello = cosim::decode_hello(frame);
    if (!library.error().empty()) return send_error(channel, library.error());
    char error[1024] = {0};
    rg_controller* created = library.create(hello.config.c_str(), error, sizeof error);
    if (created == nullptr) {
      return send_error(
          channel, "the controller refused its configuration '" + hello.config + "': " + error);
    }
    const ControllerInstance controller(library, created);
    std::vector<std::uint8_t> bytes;
    cosim::append_welcome({cosim::kProtocolVersion, host_name + ": " + library.name()}, &bytes);
    if (!channel.write(bytes)) return 0;
    return serve_scans(channel, library, controller.get());
  } catch (const std::exception& failure) {
    return send_error(channel, failure.what());
  }
}

}  // namespace rowguide::host
