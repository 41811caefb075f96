#include "sim/input/name_list.hpp"

#include <cmath>
#include <cstdlib>

namespace rowsim {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  if (text.find_first_not_of(" \t\r") == std::string::npos) return items;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string item =
        text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    const auto first = item.find_first_not_of(" \t\r");
    const auto last = item.find_last_not_of(" \t\r");
    items.push_back(first == std::string::npos ? "" : item.substr(first, last - first + 1));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return items;
}

bool parseTriple(const std::string& text, double out[3]) {
  const std::vector<std::string> items = splitList(text);
  if (items.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    const char* begin = items[static_cast<std::size_t>(i)].c_str();
    char* end = nullptr;
    out[i] = std::strtod(begin, &end);
    if (end == begin || *end != '\0' || !std::isfinite(out[i])) return false;
  }
  return true;
}

}  // namespace rowsim
