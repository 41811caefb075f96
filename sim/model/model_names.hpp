#pragma once
// The link and joint names the simulator relies on, in one place: the URDFs
// under models/ must use them (docs/models.md says how each is used), and a
// failed lookup lists them so the user knows what a model must contain.

#include <array>

namespace rowsim::model::names {

// Tractor (models/tractor/): root link at the rear axle centre, four wheels,
// and the lower-link hitch point.
inline constexpr const char* kChassis = "chassis";
inline constexpr const char* kWheelFrontLeft = "wheel_front_left";
inline constexpr const char* kWheelFrontRight = "wheel_front_right";
inline constexpr const char* kWheelRearLeft = "wheel_rear_left";
inline constexpr const char* kWheelRearRight = "wheel_rear_right";
inline constexpr const char* kHitch = "hitch";

// Implement (models/implement/): root link at the hitch point, the side-shift
// slide, the frame it moves and the crop-row sensor on that frame.
inline constexpr const char* kHitchFrame = "hitch_frame";
inline constexpr const char* kSideShift = "side_shift";
inline constexpr const char* kImplementFrame = "implement_frame";
inline constexpr const char* kSensorMount = "sensor_mount";
inline constexpr const char* kLaserSensor = "laser_sensor";

inline constexpr std::array<const char*, 6> kTractorLinks = {
    kChassis, kWheelFrontLeft, kWheelFrontRight, kWheelRearLeft, kWheelRearRight, kHitch};
inline constexpr std::array<const char*, 3> kImplementLinks = {kHitchFrame, kImplementFrame,
                                                               kLaserSensor};
inline constexpr std::array<const char*, 2> kImplementJoints = {kSideShift, kSensorMount};

}  // namespace rowsim::model::names
