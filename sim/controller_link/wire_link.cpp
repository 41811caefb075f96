#include "sim/controller_link/wire_link.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "sim/controller_link/controller_fault.hpp"
#include "sim/os/interrupt.hpp"

namespace rowsim::controller_link {
namespace cosim = rowguide::cosim;
namespace {

// How long a peer has to end by itself after the goodbye before it is
// terminated [ms].
constexpr std::chrono::milliseconds kEndGrace{1000};

Deadline after(double seconds) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
             std::chrono::duration<double>(seconds));
}

std::string seconds(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

WireLink::WireLink(LinkSettings settings, std::unique_ptr<ByteStream> stream,
                   const cosim::Hello& hello, nlohmann::json transport)
    : ControllerLink(std::move(settings)),
      stream_(std::move(stream)),
      transport_(std::move(transport)) {
  cosim::append_hello(hello, &out_);
  send("the hello");
  const cosim::FrameView frame = receive();
  try {
    welcome_ = cosim::decode_welcome(frame);
  } catch (const cosim::ProtocolError& e) {
    fail(std::string("sent a malformed message: ") + e.what());
  }
}

rg_command WireLink::exchange(const rg_scan& scan, std::uint64_t face) {
  phase_ = Phase::kFace;
  face_ = face;
  face_t_s_ = scan.t_s;
  out_.clear();
  cosim::append_scan(face, scan, &out_);
  send("the scan");
  cosim::Command reply;
  try {
    reply = cosim::decode_command(receive());
  } catch (const cosim::ProtocolError& e) {
    fail(std::string("sent a malformed message: ") + e.what());
  }
  if (reply.sequence != face) {
    fail("sent a reply out of order: the command for face " + std::to_string(reply.sequence) +
         " where face " + std::to_string(face) + "'s was due");
  }
  for (const auto& [field, value] : {std::pair{"voltage_v", reply.command.voltage_v},
                                     std::pair{"target_y_m", reply.command.target_y_m}}) {
    if (!std::isfinite(value)) {
      fail(std::string("sent a non-finite value: ") + field + " = " + seconds(value));
    }
  }
  return reply.command;
}

void WireLink::goodbye(std::uint64_t faces) {
  phase_ = Phase::kGoodbye;
  out_.clear();
  cosim::append_goodbye({faces}, &out_);
  send("the goodbye");
  cosim::Goodbye answer;
  try {
    answer = cosim::decode_goodbye(receive());
  } catch (const cosim::ProtocolError& e) {
    fail(std::string("sent a malformed message: ") + e.what());
  }
  if (answer.faces != faces) {
    fail("answered " + std::to_string(answer.faces) + " faces by its count, but " +
         std::to_string(faces) + " were sent");
  }
  stream_->close(kEndGrace);
}

nlohmann::json WireLink::identity() const {
  nlohmann::json out = transport_;
  out["protocol_version"] = welcome_.protocol_version;
  out["name"] = welcome_.name;
  return out;
}

double WireLink::timeout_s() const {
  return phase_ == Phase::kHandshake ? settings().startup_timeout_s : settings().reply_timeout_s;
}

std::string WireLink::timeoutKey() const {
  return phase_ == Phase::kHandshake ? "controller.startup_timeout_s"
                                     : "controller.reply_timeout_s";
}

void WireLink::send(const char* what) {
  switch (stream_->writeAll(out_.data(), out_.size(), after(timeout_s()))) {
    case StreamStatus::kOk:
      return;
    case StreamStatus::kClosed:
      fail(std::string("ended the stream before ") + what +
           " could be sent: " + stream_->describeEnd());
    case StreamStatus::kTimedOut:
      fail("did not take " + std::string(what) + " within " + seconds(timeout_s()) + " s (" +
           timeoutKey() + "): it does not read its input");
  }
}

cosim::FrameView WireLink::receive() {
  const Deadline deadline = after(timeout_s());
  cosim::FrameView frame;
  for (;;) {
    try {
      if (reader_.next(&frame)) break;
    } catch (const cosim::ProtocolError& e) {
      fail(std::string("sent a malformed message: ") + e.what());
    }
    const ReadResult read = stream_->readSome(in_.data(), in_.size(), deadline);
    if (read.status == StreamStatus::kOk) {
      reader_.feed(in_.data(), read.bytes);
    } else if (read.status == StreamStatus::kClosed) {
      fail(std::string("ended the stream ") +
           (reader_.mid_frame() ? "in the middle of a message: " : "before it replied: ") +
           stream_->describeEnd());
    } else {
      fail("no reply within " + seconds(timeout_s()) + " s (" + timeoutKey() + ")" +
           (reader_.mid_frame() ? ", only part of a message came" : ""));
    }
  }
  if (frame.type == cosim::MessageType::kError) {
    std::string text;
    try {
      text = cosim::decode_error(frame).text;
    } catch (const cosim::ProtocolError& e) {
      fail(std::string("sent a malformed message: ") + e.what());
    }
    fail("reported an error: " + text);
  }
  return frame;
}

void WireLink::fail(const std::string& what) const {
  // A child that died of the Ctrl-C that reached its whole process group is
  // no controller fault: the interrupt is what happened.
  throwIfInterrupted();
  std::ostringstream when;
  switch (phase_) {
    case Phase::kHandshake:
      when << "during the handshake";
      break;
    case Phase::kFace:
      when << "at face " << face_ << " (t = " << face_t_s_ << " s)";
      break;
    case Phase::kGoodbye:
      when << "at the goodbye, after the last face";
      break;
  }
  throw ControllerFault(name(), when.str(), what);
}

}  // namespace rowsim::controller_link
