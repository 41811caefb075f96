// Base64 (RFC 4648, standard alphabet, padded), for images embedded in a
// page as data: URIs.
#pragma once

#include <string>

namespace rowsim::report {

std::string base64Encode(const std::string& bytes);

}  // namespace rowsim::report
