// Text made safe to place in HTML, both between tags and inside a quoted
// attribute value.
#pragma once

#include <string>

namespace rowsim::report {

// Replaces & < > " ' by their character references; leaves the rest
// (UTF-8 included) as it is.
std::string htmlEscape(const std::string& text);

}  // namespace rowsim::report
