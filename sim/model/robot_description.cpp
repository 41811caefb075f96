#include "sim/model/robot_description.hpp"

#include <algorithm>

#include "sim/core/input_error.hpp"
#include "sim/model/model_names.hpp"

namespace rowsim::model {
namespace {

template <typename Names>
std::string joinNames(const Names& names) {
  std::string joined;
  for (const auto& name : names) {
    if (!joined.empty()) joined += ", ";
    joined += name;
  }
  return joined;
}

template <typename Items>
std::string joinItemNames(const Items& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return joinNames(names);
}

}  // namespace

const Link& RobotDescription::link(const std::string& link_name) const {
  const auto found =
      std::find_if(links.begin(), links.end(), [&](const Link& l) { return l.name == link_name; });
  if (found == links.end()) {
    throw InputError(
        source,
        "no link '" + link_name +
            "' (rowsim's link names by default: tractor: " + joinNames(names::kTractorLinks) +
            ", or the scenario's tractor.chassis_link, wheel_links and "
            "hitch_link; implement: " +
            joinNames(names::kImplementLinks) + "; this file has: " + joinItemNames(links) + ")");
  }
  return *found;
}

const Joint& RobotDescription::joint(const std::string& joint_name) const {
  const auto found = std::find_if(joints.begin(), joints.end(),
                                  [&](const Joint& j) { return j.name == joint_name; });
  if (found == joints.end()) {
    throw InputError(source, "no joint '" + joint_name +
                                 "' (the simulator needs joints: implement: " +
                                 joinNames(names::kImplementJoints) +
                                 "; this file has: " + joinItemNames(joints) + ")");
  }
  return *found;
}

Eigen::Isometry3d RobotDescription::X_RootLink(const std::string& link_name) const {
  link(link_name);  // an unknown name fails here, with the list of names
  Eigen::Isometry3d X_RootL = Eigen::Isometry3d::Identity();
  std::string current = link_name;
  // A tree reaches the root in at most joints.size() steps; more means the
  // joints loop (possible only in a description built by hand).
  for (std::size_t steps = 0; current != root_link; ++steps) {
    const auto parent_joint = std::find_if(joints.begin(), joints.end(),
                                           [&](const Joint& j) { return j.child == current; });
    if (parent_joint == joints.end() || steps == joints.size()) {
      throw InputError(source, "link '" + link_name + "' is not connected to the root link '" +
                                   root_link + "' through joints");
    }
    // At zero joint position the child link frame is the joint frame.
    X_RootL = parent_joint->X_PJ * X_RootL;
    current = parent_joint->parent;
  }
  return X_RootL;
}

}  // namespace rowsim::model
