// Finding a program the way a shell does, to fail early and clearly when a
// tool the run needs (ffmpeg) is not installed.
#pragma once

#include <optional>
#include <string>

namespace rowsim {

// The path of the executable file `name` would run: `name` itself if it
// contains a '/', else the first match in the directories of $PATH (an empty
// entry is the current directory; with no $PATH, the system's default
// path). std::nullopt if there is none. Throws std::invalid_argument for an
// empty name.
std::optional<std::string> findExecutable(const std::string& name);

}  // namespace rowsim
