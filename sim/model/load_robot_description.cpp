// loadRobotDescription(): file -> XML check -> urdfdom -> RobotDescription,
// kept while its files hold what they held.

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/model/console_log_capture.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/model/urdf_conversion.hpp"

namespace rowsim::model {
namespace {

std::string readUrdfText(const std::filesystem::path& file) {
  std::error_code lookup;  // set for a name the system cannot look up, e.g. one too long
  if (!std::filesystem::exists(file, lookup)) {
    throw InputError(file, "no such file (expected a URDF robot model)" +
                               (lookup ? ": " + lookup.message() : std::string()));
  }
  if (!std::filesystem::is_regular_file(file, lookup)) {
    throw InputError(file, "is not a regular file (expected a URDF robot model)");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(file, "cannot be read");
  return text.str();
}

// urdfdom reports malformed XML without a line number; TinyXML (the parser
// urdfdom itself uses) gives one.
void requireWellFormedXml(const std::string& xml, const std::filesystem::path& file) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) {
    throw InputError(file.string() + ":" + std::to_string(document.ErrorRow()),
                     "malformed XML at column " + std::to_string(document.ErrorCol()) + ": " +
                         document.ErrorDesc());
  }
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string joined;
  for (const std::string& line : lines) joined += (joined.empty() ? "" : "; ") + line;
  return joined;
}

// The model in `xml`, the text of the URDF file `source`.
RobotDescription parseRobotDescription(const std::string& xml, const std::filesystem::path& source,
                                       const PackagePath& package_path) {
  requireWellFormedXml(xml, source);

  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;
  {
    ConsoleLogCapture capture;
    model = urdf::parseURDF(xml);
    errors = capture.errors();
  }
  // urdfdom drops some faulty elements with only an error in its log, so a
  // logged error fails the load even when a model came back.
  if (!model || !errors.empty()) {
    throw InputError(
        source, "not a valid URDF robot model: " +
                    (errors.empty() ? std::string("urdfdom gave no reason") : joinLines(errors)));
  }
  return toRobotDescription(*model, source, package_path);
}

// Every mesh file's content, in the order the model names them; none where
// a file cannot be read.
std::optional<std::vector<std::string>> meshContents(const RobotDescription& robot) {
  std::vector<std::string> contents;
  const auto add = [&contents](const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) return false;
    contents.push_back(text.str());
    return true;
  };
  for (const Link& link : robot.links) {
    for (const auto* shapes : {&link.visuals, &link.collisions}) {
      for (const Shape& shape : *shapes) {
        if (shape.kind == Shape::Kind::Mesh && !add(shape.mesh_file)) return std::nullopt;
      }
    }
  }
  return contents;
}

// The models this process has read, each with what it was read from: a
// study reads its cases' models before it forks them (readCaseInputs), and
// each forked case takes a copy where its URDF and meshes hold the same
// bytes, instead of parsing the URDF and loading its meshes again.
struct ReadModel {
  std::filesystem::path source;  // absolute
  PackagePath package_path;
  std::string urdf_text;
  std::vector<std::string> mesh_contents;  // meshContents
  RobotDescription robot;
};

std::mutex read_models_guard;
std::vector<ReadModel>& readModels() {
  static std::vector<ReadModel> read;
  return read;
}

}  // namespace

RobotDescription loadRobotDescription(const std::filesystem::path& urdf_file,
                                      const PackagePath& package_path) {
  if (urdf_file.empty()) {
    throw InputError(std::string("<empty file name>"), "expected the path of a URDF robot model");
  }
  const std::filesystem::path source = std::filesystem::absolute(urdf_file).lexically_normal();
  std::string xml = readUrdfText(source);
  {
    const std::lock_guard<std::mutex> lock(read_models_guard);
    for (const ReadModel& read : readModels()) {
      if (read.source == source && read.package_path == package_path && read.urdf_text == xml &&
          meshContents(read.robot) == read.mesh_contents) {
        return read.robot;
      }
    }
  }
  RobotDescription robot = parseRobotDescription(xml, source, package_path);
  std::optional<std::vector<std::string>> meshes = meshContents(robot);
  if (!meshes) return robot;  // a mesh went while it was read: nothing to keep
  const std::lock_guard<std::mutex> lock(read_models_guard);
  readModels().push_back({source, package_path, std::move(xml), std::move(*meshes), robot});
  return robot;
}

}  // namespace rowsim::model
