// The invalid-argument message of the quasi-static helpers (fits, fatigue life):
//   "<function>: <field> = <value> <unit> is invalid; allowed <range>".
#pragma once

#include <sstream>
#include <stdexcept>
#include <string_view>

namespace rebdyn::quasistatic_internal {

[[noreturn]] inline void ThrowBadInput(std::string_view function, std::string_view field,
                                       double value, std::string_view unit,
                                       std::string_view allowed) {
  std::ostringstream msg;
  msg << function << ": " << field << " = " << value << " " << unit << " is invalid; allowed "
      << allowed;
  throw std::invalid_argument(msg.str());
}

}  // namespace rebdyn::quasistatic_internal
