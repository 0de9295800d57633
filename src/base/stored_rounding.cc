#include "src/base/stored_rounding.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace rebdyn {

double RoundToStored(double value, int significand_bits) {
  if (significand_bits >= 52 || !std::isfinite(value)) return value;
  if (significand_bits <= 23) {
    const auto f = static_cast<float>(value);  // to nearest
    if (!std::isfinite(f) || significand_bits == 23) return f;
    const int drop = 23 - significand_bits;
    const auto bits = std::bit_cast<std::uint32_t>(f);
    const std::uint32_t rounded =
        (bits + (std::uint32_t{1} << (drop - 1))) & ~((std::uint32_t{1} << drop) - 1);
    return std::bit_cast<float>(rounded);  // a carry into the exponent is the next binade
  }
  const int drop = 52 - significand_bits;
  const auto bits = std::bit_cast<std::uint64_t>(value);
  const std::uint64_t rounded =
      (bits + (std::uint64_t{1} << (drop - 1))) & ~((std::uint64_t{1} << drop) - 1);
  return std::bit_cast<double>(rounded);
}

}  // namespace rebdyn
