// `rebdyn calibrate-bearing MEAS.csv --case CASE --params NAME... [--start V...] [--out LUB.yaml]
//  [--json F]`: fits the case lubricant's traction parameters NAME... (keys of its traction
// section, lubrication/traction_parameters.h) to bearing measurements (io/bearing_measurements.h)
// by the quasi-static traction balance (calibration/bearing_fit.h); prints the parameters with
// their standard errors and correlations, χ²/dof and every residual; writes the fitted lubricant
// file with traction.covariance (which `quasistatic --traction-uncertainty` reads) and checks
// that it reads back to the fitted values.
//
// `rebdyn calibrate-bearing OUT.csv --case CASE --synthetic --speeds RPM,... --axial-loads N,...
//  --radial-loads N,... --sigma-cage-rpm S [--sigma-power-w S] [--sigma-torque-nm S] [--seed N]`:
// writes SYNTHETIC measurements (labelled so in the header, with the command, the truth, the noise
// σ and the seed): the case solved at every combination of the speeds and loads, plus Gaussian
// noise (std::mt19937_64 seeded with N, std::normal_distribution) of the given σ.
// Exit codes (DESIGN.md §6): 0 ok, 1 bad input, 2 solver or fit failure.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace rebdyn {

struct CalibrateBearingOptions {
  std::string measurements_path;        // MEAS.csv (read), or OUT.csv with --synthetic (written)
  std::string case_path;                // --case
  std::vector<std::string> parameters;  // --params
  std::vector<double> start;            // --start, one per --params [their units]
  std::string out_path;                 // --out: fitted lubricant file
  std::string json_path;                // --json: the fit as JSON
  int max_iterations{50};               // --max-iterations
  // --synthetic and its grid and noise.
  bool synthetic{false};
  std::vector<double> speeds_rpm;        // --speeds [rpm]
  std::vector<double> axial_loads;       // --axial-loads [N]
  std::vector<double> radial_loads;      // --radial-loads [N]
  double sigma_cage_rpm{0.0};            // --sigma-cage-rpm [rpm] > 0
  double sigma_power_w{0.0};             // --sigma-power-w [W]; 0 = power loss not written
  double sigma_torque_nm{0.0};           // --sigma-torque-nm [N m]; 0 = torque not written
  std::uint64_t seed{1};                 // --seed
  std::string command_line;              // for the provenance (set by the CLI)

  std::string IsValid() const;  // empty when valid; names every bad option
};

int RunCalibrateBearingCommand(const CalibrateBearingOptions& options, std::ostream& out,
                               std::ostream& err);

}  // namespace rebdyn
