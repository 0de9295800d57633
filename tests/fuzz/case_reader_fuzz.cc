// libFuzzer harness of the case and lubricant readers (src/io/case_reader.h): every input is read
// as a case file and as a lubricant file. A reader may reject it only with InputError (exit 1,
// the problems listed); any other exception, a crash, a leak or a sanitizer report is a bug.
// Seed corpus: data/cases/*.yaml and data/lubricants/*.yaml (scripts/sanitize-and-fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/base/errors.h"
#include "src/io/case_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A case's lubricant name is looked up from the folder of `path`: the source tree's data/cases,
  // so that the seeds' `lubricant: mil_l_7808` is found and the fuzzer goes past it.
  const std::string folder = std::string(REBDYN_SOURCE_DIR) + "/data/cases/";
  try {
    (void)rebdyn::ReadCaseText(text, folder + "fuzz.yaml");
  } catch (const rebdyn::InputError&) {
  }
  try {
    (void)rebdyn::ReadLubricantText(text, folder + "fuzz_lubricant.yaml");
  } catch (const rebdyn::InputError&) {
  }
  return 0;
}
