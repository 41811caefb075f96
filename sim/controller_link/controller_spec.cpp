#include "sim/controller_link/controller_spec.hpp"

#include <filesystem>

#include "sim/core/input_error.hpp"

namespace rowsim::controller_link {
namespace {

constexpr const char* kIsolate = "isolate:";
constexpr const char* kExec = "exec:";
constexpr const char* kConnect = "connect:";

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

std::string absolute(const std::string& path) {
  return path.empty() ? path : std::filesystem::absolute(path).string();
}

}  // namespace

void applyControllerSpec(scenario::ControllerParams& controller, const std::string& spec) {
  const auto needs = [&](const std::string& rest, const std::string& example) {
    if (rest.empty()) {
      throw InputError(std::string("--controller"),
                       "'" + spec + "' names nothing after the colon; e.g. " + example);
    }
  };
  if (startsWith(spec, kIsolate)) {
    controller.transport = "isolate";
    controller.library = absolute(spec.substr(std::string(kIsolate).size()));
  } else if (startsWith(spec, kExec)) {
    const std::string command = spec.substr(std::string(kExec).size());
    needs(command, "exec:python3 controller/clients/python/rowguide_client.py");
    controller.transport = "exec";
    controller.command = command;
    controller.library.clear();
  } else if (startsWith(spec, kConnect)) {
    const std::string address = spec.substr(std::string(kConnect).size());
    needs(address, "connect:127.0.0.1:5555");
    controller.transport = "connect";
    controller.address = address;
    controller.library.clear();
  } else {
    controller.transport = "in-process";
    controller.library = absolute(spec);
  }
}

std::string controllerName(const scenario::ControllerParams& controller) {
  const std::string library = controller.library.empty() ? "built-in rowguide" : controller.library;
  if (controller.transport == "isolate") return kIsolate + library;
  if (controller.transport == "exec") return kExec + controller.command;
  if (controller.transport == "connect") return kConnect + controller.address;
  return library;
}

}  // namespace rowsim::controller_link
