// Rounding of output values to fewer significand bits (timeseries.h5, --output-digits).
#pragma once

namespace rebdyn {

// `value` rounded to `significand_bits` bits of significand (1..52; the leading 1 not counted),
// to nearest, ties away from zero, as a float32 when significand_bits <= 23: the value a file
// of that setting stores. Idempotent, odd, and monotone in |value| (so the largest stored
// magnitude is the stored largest magnitude); NaN and infinities pass unchanged, a magnitude
// beyond float32's range becomes infinite, and 52 returns `value` itself. Relative error at
// most 2^-(significand_bits + 1), plus 2^-24 (the float32 conversion) when stored as float32.
// (Bit rounding, as in netCDF's quantize: Klöwer et al., Nature Computational Science 1,
// 713–724, 2021.)
double RoundToStored(double value, int significand_bits);

}  // namespace rebdyn
