#include "controller.h"

#include <stdexcept>
#include <string>

#include "valve_command.h"

namespace rowguide {
namespace {

const Config& checked(const Config& config) {
  const std::vector<std::string> problems = validate(config);
  if (!problems.empty()) {
    std::string message = problems.front();
    for (std::size_t i = 1; i < problems.size(); ++i) message += "; " + problems[i];
    throw std::invalid_argument(message);
  }
  return config;
}

}  // namespace

Controller::Controller(const Config& config)
    : config_(checked(config)), average_(static_cast<std::size_t>(config.moving_average)) {}

Command Controller::step(const Sample* samples, std::size_t count) {
  build_profile(samples, count, config_.mount_height_m, &profile_);
  last_detection_ = detect_target(profile_, config_);

  Command command;
  if (last_detection_.found()) {
    command.target_found = true;
    command.target_y_m = last_detection_.target.centre_y_m;
    average_.push(command.target_y_m);
    command.voltage_v = valve_voltage_v(average_.mean(), config_);
  } else {
    // The history is kept either way: a lost face is no evidence that the
    // target moved.
    command.voltage_v = config_.lost_target == LostTargetPolicy::kHold ? last_voltage_v_ : 0.0;
  }
  last_voltage_v_ = command.voltage_v;
  return command;
}

}  // namespace rowguide
