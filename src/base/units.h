// Shaft and cage speed conversions between rad/s (the code's unit) and rpm (the files' and
// reports' unit), one rounding for every reader and writer, so that a speed printed by two
// outputs (the run summary, the quasi-static JSON) is the same double.
#pragma once

#include <numbers>

namespace rebdyn {

inline constexpr double kRadPerSPerRpm = 2.0 * std::numbers::pi / 60.0;  // [rad/s per rpm]

// ω [rad/s] → [rpm].
constexpr double Rpm(double rad_per_s) { return rad_per_s * 60.0 / (2.0 * std::numbers::pi); }

// n [rpm] → [rad/s].
constexpr double RadPerS(double rpm) { return rpm * kRadPerSPerRpm; }

}  // namespace rebdyn
