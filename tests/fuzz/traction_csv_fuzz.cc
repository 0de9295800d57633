// libFuzzer harness of the traction CSV reader (src/calibration/traction_data.h), strict and with
// skip_bad_rows. It may reject an input only with InputError; any other exception, a crash, a
// leak or a sanitizer report is a bug. Seed corpus: data/traction/*.csv.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/base/errors.h"
#include "src/calibration/traction_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool skip : {false, true}) {
    rebdyn::TractionCsvOptions options;
    options.skip_bad_rows = skip;
    try {
      (void)rebdyn::ParseTractionCsv(text, "fuzz.csv", options);
    } catch (const rebdyn::InputError&) {
    }
  }
  return 0;
}
