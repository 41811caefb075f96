#pragma once
// Running the rowsim command line from tests and reading what it wrote.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace rowsim::test {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs `rowsim <arguments>` (arguments already shell-quoted where needed).
CommandResult runRowsim(const std::string& arguments);
std::string readFile(const std::filesystem::path& file);
nlohmann::json readJson(const std::filesystem::path& file);
// A fresh folder under the tests' output folder.
std::filesystem::path freshDir(const std::string& name);

}  // namespace rowsim::test
