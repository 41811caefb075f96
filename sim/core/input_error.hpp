#pragma once
// Errors in what a user hands rowsim: a scenario, a model file, a mesh, a CSV.
// The message always names the file, and where it helps the key or line, and
// says what was expected, so the command line can print it as it is and exit 2.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace rowsim {

class InputError : public std::runtime_error {
 public:
  // `where` is the file (and optionally ":line"); `what` says what is wrong
  // and what is expected.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where + ": " + what) {}
  InputError(const std::filesystem::path& file, const std::string& what)
      : InputError(file.string(), what) {}
};

}  // namespace rowsim
