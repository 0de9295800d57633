#include "src/app/quasistatic_command.h"

#include <iostream>
#include <sstream>

#include "src/base/errors.h"
#include "src/calibration/traction_parameter_law.h"
#include "src/io/atomic_write.h"
#include "src/io/case_reader.h"
#include "src/io/quasistatic_report.h"
#include "src/quasistatic/analysis.h"
#include "src/quasistatic/traction_uncertainty.h"

namespace rebdyn {

int RunQuasiStaticCommand(const QuasiStaticCommandOptions& options) {
  const BearingCase c = ReadCaseFile(options.case_path);
  if (options.traction_uncertainty) {
    const std::string file =
        c.lubricant.source_file.empty() ? c.source_file + " (lubricant:)" : c.lubricant.source_file;
    if (!c.lubricant.traction_covariance) {
      throw InputError({file + ": --traction-uncertainty needs traction.covariance (the "
                               "covariance of the fitted traction parameters, which rebdyn "
                               "calibrate --out and rebdyn calibrate-bearing --out write); this "
                               "lubricant has none"});
    }
    if (options.hypothesis != SpeedHypothesis::kTraction) {
      std::ostringstream msg;
      msg << "--traction-uncertainty needs --speeds traction (race control does not depend on "
             "the traction law), got --speeds "
          << SpeedHypothesisName(options.hypothesis);
      throw InputError({msg.str()});
    }
  }
  QuasiStaticOptions qo;
  qo.speed_hypothesis = options.hypothesis;
  const QuasiStaticAnalysis a = AnalyzeQuasiStatic(c, qo);
  std::cout << QuasiStaticReport(c, a);
  nlohmann::json json = QuasiStaticJson(c, a);
  if (options.traction_uncertainty) {
    const TractionCovariance& covariance = *c.lubricant.traction_covariance;
    const BearingModel model(c, QuasiStaticModelOptions(c));
    const std::unique_ptr<TractionParameterLaw> law =
        MakeTractionParameterLaw(c.lubricant, covariance.parameters);
    TractionUncertainty u = PropagateTractionUncertainty(model, qo, a.solution, *law, covariance);
    if (u.lubricant_file.empty()) u.lubricant_file = c.source_file + " (lubricant:)";
    std::cout << TractionUncertaintyReport(u);
    json["traction_uncertainty"] = TractionUncertaintyJson(u);
  }
  if (!options.json_path.empty()) WriteFileAtomically(options.json_path, json.dump(2) + "\n");
  return 0;
}

}  // namespace rebdyn
