#include "src/app/stiffness_command.h"

#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "src/base/errors.h"
#include "src/base/units.h"
#include "src/io/atomic_write.h"
#include "src/io/case_reader.h"
#include "src/io/quasistatic_report.h"

namespace rebdyn {

std::vector<StiffnessAtSpeed> StiffnessAtSpeedsRpm(const BearingCase& c,
                                                   const std::vector<double>& speeds_rpm,
                                                   SpeedHypothesis hypothesis,
                                                   const std::string& field) {
  std::vector<double> speeds;
  std::vector<std::string> problems;
  for (const double rpm : speeds_rpm) {
    if (!std::isfinite(rpm)) {
      problems.push_back(field + " = " + std::to_string(rpm) +
                         " rpm: an inner-ring speed must be a finite number of rpm");
    }
    speeds.push_back(RadPerS(rpm));
  }
  if (!problems.empty()) throw InputError(problems);
  QuasiStaticOptions options;
  options.speed_hypothesis = hypothesis;
  return BearingStiffnessOverSpeeds(c, options, speeds);
}

int RunStiffnessCommand(const StiffnessCommandOptions& options) {
  const BearingCase c = ReadCaseFile(options.case_path);
  const std::vector<StiffnessAtSpeed> points =
      StiffnessAtSpeedsRpm(c, options.speeds_rpm, options.hypothesis, "--speeds");
  std::cout << StiffnessReport(c, points);
  if (!options.json_path.empty()) {
    WriteFileAtomically(options.json_path, StiffnessJson(c, points).dump(2) + "\n");
  }
  if (!options.ross_table_path.empty()) {
    WriteFileAtomically(options.ross_table_path, StiffnessRossTableCsv(points));
  }
  return 0;
}

}  // namespace rebdyn
