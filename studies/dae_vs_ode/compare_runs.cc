// Low-frequency metrics of rebdyn runs against a reference run (study dae_vs_ode).
// Usage: compare_runs REFERENCE_DIR RUN_DIR... > results.csv
// Metrics over the second half of each run (after the start-up transient of the seed's
// Fig. 7): mean cage speed, cage whirl (orbital) speed, cage orbit radius, RMS and peak
// ball/cage force, RMS cage/land force, mean skid ratio; cost from summary.json.
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/io/time_series.h"

namespace {

struct Metrics {
  double cage_speed{}, whirl{}, orbit_radius{}, pocket_rms{}, pocket_peak{}, land_rms{}, skid{};
};

Metrics Compute(const rebdyn::TimeSeriesData& d) {
  Metrics m;
  const std::int64_t n = d.rows();
  const std::int64_t first = n / 2;
  const auto& w = d.Channel("cage/angular_velocity_x");
  const auto& orbit = d.Channel("cage/orbital_speed");
  const auto& py = d.Channel("cage/position_y");
  const auto& pz = d.Channel("cage/position_z");
  const auto& pocket = d.Channel("ball_cage/normal_force");
  const auto& land = d.Channel("cage_land/normal_force");
  const auto& skid = d.Channel("cage/skid_ratio");
  double count = 0, pocket_count = 0, land_count = 0;
  for (std::int64_t r = first; r < n; ++r) {
    m.cage_speed += w.at(r);
    m.whirl += orbit.at(r);
    m.orbit_radius += std::hypot(py.at(r), pz.at(r));
    m.skid += skid.at(r);
    count += 1;
    for (int j = 0; j < pocket.channel.width(); ++j) {
      const double f = pocket.at(r, j);
      m.pocket_rms += f * f;
      m.pocket_peak = std::max(m.pocket_peak, std::fabs(f));
      pocket_count += 1;
    }
    for (int j = 0; j < land.channel.width(); ++j) {
      m.land_rms += land.at(r, j) * land.at(r, j);
      land_count += 1;
    }
  }
  m.cage_speed /= count;
  m.whirl /= count;
  m.orbit_radius /= count;
  m.skid /= count;
  m.pocket_rms = std::sqrt(m.pocket_rms / pocket_count);
  m.land_rms = std::sqrt(m.land_rms / land_count);
  return m;
}

double Rel(double a, double ref) { return std::fabs(a - ref) / std::max(std::fabs(ref), 1e-300); }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: compare_runs REFERENCE_DIR RUN_DIR...\n";
    return 1;
  }
  const Metrics ref = Compute(rebdyn::ReadTimeSeries(std::string(argv[1]) + "/timeseries.h5"));
  std::cout << "run,formulation,integrator,rtol,wall_s,steps,rhs,jacobians,nonlinear_iterations,"
               "cage_speed_rad_s,whirl_rad_s,orbit_radius_m,pocket_rms_N,pocket_peak_N,"
               "land_rms_N,skid,err_cage_speed,err_whirl,err_orbit,err_pocket_rms,"
               "err_land_rms,err_max\n";
  for (int i = 2; i < argc; ++i) {
    const std::string dir = argv[i];
    std::ifstream summary(dir + "/summary.json");
    if (!summary) {
      std::cerr << "skipped " << dir << ": no summary.json\n";
      continue;
    }
    nlohmann::json s;
    summary >> s;
    if (s.value("exit_status", "") != "ok") {  // a failed run has no metrics over 7 revs
      std::cerr << "skipped " << dir << ": " << s.value("message", std::string("no summary"))
                << "\n";
      continue;
    }
    const Metrics m = Compute(rebdyn::ReadTimeSeries(dir + "/timeseries.h5"));
    const double e[5] = {Rel(m.cage_speed, ref.cage_speed), Rel(m.whirl, ref.whirl),
                         Rel(m.orbit_radius, ref.orbit_radius), Rel(m.pocket_rms, ref.pocket_rms),
                         Rel(m.land_rms, ref.land_rms)};
    double emax = 0;
    for (double x : e) emax = std::max(emax, x);
    std::cout << dir << "," << s["formulation"].get<std::string>() << ","
              << s["integrator"].get<std::string>() << "," << s["rtol"].get<double>() << ","
              << s["wall_time_s"].get<double>() << "," << s["steps"].get<long>() << ","
              << s["rhs_evaluations"].get<long>() << "," << s["jacobian_evaluations"].get<long>()
              << "," << s["nonlinear_iterations"].get<long>() << "," << m.cage_speed << ","
              << m.whirl << "," << m.orbit_radius << "," << m.pocket_rms << "," << m.pocket_peak
              << "," << m.land_rms << "," << m.skid << "," << e[0] << "," << e[1] << "," << e[2]
              << "," << e[3] << "," << e[4] << "," << emax << "\n";
  }
  return 0;
}
