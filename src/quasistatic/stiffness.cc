#include "src/quasistatic/stiffness.h"

#include "src/quasistatic/analysis.h"

namespace rebdyn {

RingStiffnessMatrix BearingStiffness(const BearingModel& model, const QuasiStaticOptions& options,
                                     const QuasiStaticSolution& solution) {
  const EquilibriumJacobian j = QuasiStaticEquilibriumJacobian(model, options, solution);
  // db/dq = −G_b⁻¹ G_q: K = −(f_q + f_b db/dq).
  const Eigen::MatrixXd ball_motion =
      ImplicitFunctionDerivative(j.internal_internal, j.internal_ring, "bearing stiffness");
  return -(j.load_ring + j.load_internal * ball_motion);
}

std::vector<StiffnessAtSpeed> BearingStiffnessOverSpeeds(const BearingCase& c,
                                                         const QuasiStaticOptions& options,
                                                         const std::vector<double>& inner_speeds) {
  const std::vector<double> speeds =
      inner_speeds.empty() ? std::vector<double>{c.operating.inner_speed} : inner_speeds;
  std::vector<StiffnessAtSpeed> points;
  for (const double speed : speeds) {
    BearingCase at = c;
    at.operating.inner_speed = speed;
    const ModelOptions mo = QuasiStaticModelOptions(at);
    const BearingModel model(at, mo);
    StiffnessAtSpeed p;
    p.inner_speed = speed;
    p.contact_diametral_play = mo.diametral_play;
    p.solution = SolveQuasiStatic(model, options);
    p.stiffness = BearingStiffness(model, options, p.solution);
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace rebdyn
