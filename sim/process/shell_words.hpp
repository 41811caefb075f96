#pragma once
// A command line split into words as a POSIX shell would split it, without
// a shell: blanks separate words; 'single quotes' keep everything literal;
// "double quotes" keep blanks, and a backslash in them escapes only
// \ " $ ` and a newline; outside quotes a backslash escapes any character.
// Nothing is expanded: no variables, globs, ~, redirections or pipes.

#include <string>
#include <vector>

namespace rowsim {

// The words of `command`. Throws std::invalid_argument for an unterminated
// quote or a trailing backslash.
std::vector<std::string> splitShellWords(const std::string& command);

}  // namespace rowsim
