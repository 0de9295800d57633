// Output of `rebdyn quasistatic`: an Appendix-A-style text report and the JSON of DESIGN.md §6.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/quasistatic/analysis.h"
#include "src/quasistatic/stiffness.h"
#include "src/quasistatic/traction_uncertainty.h"

namespace rebdyn {

std::string QuasiStaticReport(const BearingCase& c, const QuasiStaticAnalysis& a);

// Top-level keys (DESIGN.md §6): cage_speed_rpm, inner_ring_displacement {axial, radial, y, z
// [m], tilt_deg}, reaction_moment_Nm, operating_clearance [m], life_L10_h, life_L10r_h (ISO/TS
// 16281), life_Lnmr_h (ISO 281 a_ISO; null when not evaluated, iso_life.note says why), iso_life
// {ratings, equivalent loads, viscosities, kappa, a_iso, ...}, power_loss_W, balls
// [{azimuth_deg, inner/outer {load_N, contact_angle_deg, max_pressure_Pa, film_thickness_m,
// ...}}], plus losses, fits, stresses and solver statistics.
nlohmann::json QuasiStaticJson(const BearingCase& c, const QuasiStaticAnalysis& a);

const char* SpeedHypothesisName(SpeedHypothesis h);

// `quasistatic --traction-uncertainty`: the parameters with their standard errors and
// correlations, then "value ± 1σ" of cage speed, skid, power loss and torque with the
// parameters that dominate each (share of the variance), and per ball spin and roll ± 1σ.
std::string TractionUncertaintyReport(const TractionUncertainty& u);

// The `traction_uncertainty` object of the quasi-static JSON (docs/contracts.md): lubricant_file,
// covariance_source, method, parameters [{key, unit, value, standard_error}], covariance (k × k),
// correlation (k × k), outputs {cage_speed_rpm, cage_skid, power_loss_W, torque_Nm: {value,
// sigma, unit, gradient {key: d/dθ}, variance_share {key: s_i}}}, balls [{inner, outer:
// {spin_rad_s, roll_rad_s, spin_to_roll: {value, sigma}}}].
nlohmann::json TractionUncertaintyJson(const TractionUncertainty& u);

// Output of `rebdyn stiffness`: per speed the 5 × 5 matrix with its units, and a ROSS table.
std::string StiffnessReport(const BearingCase& c, const std::vector<StiffnessAtSpeed>& points);

// The JSON of `rebdyn stiffness --json` (README "Bearing stiffness"): case, speed_hypothesis
// (the first speed's), frame, dofs, units (5 × 5 strings); stiffness: [{inner_speed_rpm,
// speed_hypothesis (at rest: race control), cage_speed_rpm, inner_ring_displacement {axial, y,
// z [m], tilt_deg}, contact_diametral_play_m, matrix (5 × 5, SI)}] per speed; the first speed's main terms at the top level, so that a sweep collects them:
// inner_speed_rpm, stiffness_axial_N_m (K_xx), stiffness_radial_yy_N_m, stiffness_radial_zz_N_m,
// stiffness_radial_yz_N_m, stiffness_radial_zy_N_m, stiffness_tilt_yy_Nm_rad,
// stiffness_tilt_zz_Nm_rad; and ross_bearing_element: the keyword arguments of ROSS's
// BearingElement (frequency [rad/s] = the inner-ring speed; kxx, kxy, kyx, kyy, kzz [N/m]; cxx,
// cxy, cyx, cyy, czz [N s/m], 0: the quasi-static model has no damping), lists over the speeds,
// with ROSS's x, y, z = rebdyn's y, z, x (ROSS's z is the rotor axis).
nlohmann::json StiffnessJson(const BearingCase& c, const std::vector<StiffnessAtSpeed>& points);

// The same ROSS coefficients as a table, one row per speed: a header `frequency,kxx,kxy,kyx,kyy,
// kzz,cxx,cxy,cyx,cyy,czz` (the column names ROSS's BearingElement.from_table looks for;
// frequency in rad/s, k in N/m, c in N s/m; no "rpm" anywhere, which would make ROSS convert the
// frequencies), numbers with 17 significant digits.
std::string StiffnessRossTableCsv(const std::vector<StiffnessAtSpeed>& points);

}  // namespace rebdyn
