#pragma once
// Lists written as one text value, as scenario keys and CSV lines hold
// them: items separated by ',', blanks (and a line's '\r') around each
// ignored ("a, b,c" is a, b, c).

#include <string>
#include <vector>

namespace rowsim {

// The items of `text`, trimmed; an empty text is no items, an empty item
// (",," or a trailing ',') is kept as "" for the caller to refuse.
std::vector<std::string> splitList(const std::string& text);

// Three numbers "x, y, z"; false unless `text` holds exactly three finite
// numbers.
bool parseTriple(const std::string& text, double out[3]);

}  // namespace rowsim
