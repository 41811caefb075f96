// Locale-independent, shortest round-trip text of a number for messages.
#ifndef ROWGUIDE_NUMBER_TEXT_H
#define ROWGUIDE_NUMBER_TEXT_H

#include <string>

namespace rowguide {

// "0.4", "1e-05", "nan": std::to_chars, so a host's locale cannot turn the
// decimal point into a comma.
std::string number_text(double value);

}  // namespace rowguide

#endif  // ROWGUIDE_NUMBER_TEXT_H
