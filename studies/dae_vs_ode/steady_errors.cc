// Largest relative errors of the steady-state statistics in a `rebdyn compare` result (study
// dae_vs_ode, §13). Usage: steady_errors COMPARE.json > long_errors.csv
// One row per run after the first (the reference): its formulation, DAE constraint, rtol, cost
// (CPU time, steps, residuals, Jacobians from its summary.json), the largest |relative error|
// over the mean metrics (cage speed, skid, whirl, orbit radius, land contact, land force RMS,
// land wear, power loss, cage radial velocity RMS) with the metric that sets it, and the same
// over the event statistics (pocket force RMS, pocket and land impacts per revolution).
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

constexpr const char* kMeanMetrics[] = {
    "cage_speed_rpm",        "cage_skid",        "whirl_ratio",
    "orbit_radius_mean_m",   "land_contact_fraction", "land_force_rms_N",
    "land_wear_rate_um_per_h", "power_loss_total_W", "cage_radial_velocity_rms_m_per_s"};
constexpr const char* kEventMetrics[] = {"pocket_force_rms_N", "pocket_impacts_per_rev",
                                         "land_impacts_per_rev"};

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return nlohmann::json::parse(in);
}

// The largest |relative_to_first| of run i over the given metrics, and the metric.
template <size_t N>
std::pair<double, std::string> Largest(const nlohmann::json& compare, size_t i,
                                       const char* const (&keys)[N]) {
  std::pair<double, std::string> worst{0.0, ""};
  for (const char* key : keys) {
    bool found = false;
    for (const nlohmann::json& m : compare.at("metrics")) {
      if (m.at("key") != key) continue;
      found = true;
      const double e = std::fabs(m.at("relative_to_first").at(i).get<double>());
      if (e > worst.first) worst = {e, key};
    }
    if (!found) throw std::runtime_error(std::string("compare.json has no metric ") + key);
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: steady_errors COMPARE.json > long_errors.csv\n";
    return 2;
  }
  try {
    const nlohmann::json compare = ReadJson(argv[1]);
    std::cout << "run,formulation,constraint,rtol,cpu_s,steps,residuals,jacobians,"
                 "err_mean_max,err_mean_metric,err_event_max,err_event_metric\n";
    const nlohmann::json& runs = compare.at("runs");
    for (size_t i = 1; i < runs.size(); ++i) {
      const std::string dir = runs[i].at("dir");
      const nlohmann::json summary = ReadJson(dir + "/summary.json");
      const std::string constraint =
          summary.at("formulation") == "dae"
              ? summary.at("provenance").at("solver_options").at("dae_constraint").get<std::string>()
              : "-";
      const auto mean = Largest(compare, i, kMeanMetrics);
      const auto event = Largest(compare, i, kEventMetrics);
      std::cout << dir.substr(dir.find_last_of('/') + 1) << ',' << summary.at("formulation")
                         .get<std::string>()
                << ',' << constraint << ',' << summary.at("rtol").get<double>() << ','
                << summary.at("cpu_time_s").get<double>() << ',' << summary.at("steps") << ','
                << summary.at("rhs_evaluations") << ',' << summary.at("jacobian_evaluations")
                << ',' << mean.first << ',' << mean.second << ',' << event.first << ','
                << event.second << '\n';
    }
  } catch (const std::exception& e) {
    std::cerr << "steady_errors: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
