#include "src/analysis/steady_state.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "src/base/units.h"

namespace rebdyn {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Revolution of the interval that ends at shaft angle φ: ⌈φ/2π⌉ − 1, the row at φ = 0 in the
// first (rows on a revolution's end belong to it, to 1e-9 of a revolution).
long RevolutionOf(double shaft_angle) {
  return std::max(0L, static_cast<long>(std::ceil(shaft_angle / kTwoPi - 1e-9)) - 1);
}

double Wrap(double a) {  // to (−π, π]
  a = std::remainder(a, kTwoPi);
  return a <= -std::numbers::pi ? a + kTwoPi : a;
}

double Ratio(double a, double b) { return b != 0.0 ? a / b : 0.0; }

}  // namespace

void SteadyStateAccumulator::Add(const SteadyStateSample& s) {
  if (has_previous_ &&
      (s.land_forces.size() != lands_ || s.land_min_films.size() != lands_ ||
       s.pocket_forces.size() != pockets_ || s.pocket_approaches.size() != pockets_)) {
    throw std::invalid_argument("steady-state statistics: the number of lands or pockets changed");
  }
  if (s.land_min_films.size() != s.land_forces.size() ||
      s.land_wear_powers.size() != s.land_forces.size() ||
      s.land_pv.size() != s.land_forces.size() ||
      s.pocket_approaches.size() != s.pocket_forces.size() ||
      s.pocket_wear_powers.size() != s.pocket_forces.size()) {
    throw std::invalid_argument("steady-state statistics: lands or pockets of unequal sizes");
  }
  if ((!s.land_peaks.empty() && s.land_peaks.size() != s.land_forces.size()) ||
      (!s.pocket_peaks.empty() && s.pocket_peaks.size() != s.pocket_forces.size())) {
    throw std::invalid_argument("steady-state statistics: peaks of another size than the forces");
  }
  const std::span<const double> land_peaks = s.land_peaks.empty() ? s.land_forces : s.land_peaks;
  const std::span<const double> pocket_peaks =
      s.pocket_peaks.empty() ? s.pocket_forces : s.pocket_peaks;
  const long k = RevolutionOf(s.shaft_angle);
  if (bins_.size() <= static_cast<size_t>(k)) {
    const double start = has_previous_ ? previous_time_ : s.time;
    bins_.resize(k + 1);
    bins_[k].start_time = start;
  }
  RevolutionBin& b = bins_[k];
  b.land_wear_work.resize(s.land_forces.size(), 0.0);
  const double dt = has_previous_ ? s.time - previous_time_ : 0.0;
  const double theta = std::atan2(s.cage_z, s.cage_y);
  const double radius = std::hypot(s.cage_y, s.cage_z);
  ++b.rows;
  b.duration += dt;
  b.cage_speed += s.cage_speed * dt;
  if (has_previous_) b.whirl_angle += Wrap(theta - previous_orbit_angle_);
  b.orbit_radius += radius * dt;
  b.orbit_radius_max = std::max(b.orbit_radius_max, radius);
  const double radial_velocity = Ratio(s.cage_y * s.cage_vy + s.cage_z * s.cage_vz, radius);
  b.radial_velocity_squared += radial_velocity * radial_velocity * dt;
  bool land_contact = false;
  for (size_t l = 0; l < s.land_forces.size(); ++l) {
    const double f = s.land_forces[l];
    b.land_force_squared += f * f * dt;
    b.land_force_sum += f * dt;
    if (has_previous_ && previous_films_[l] >= reference_.critical_film &&
        s.land_min_films[l] < reference_.critical_film) {
      ++b.land_impacts;
    }
    b.land_force_max = std::max(b.land_force_max, std::fabs(land_peaks[l]));
    land_contact = land_contact || s.land_min_films[l] < reference_.critical_film;
    b.land_wear_work[l] += s.land_wear_powers[l] * dt;
    b.land_pv += s.land_pv[l] * dt;
    b.land_pv_max = std::max(b.land_pv_max, s.land_pv[l]);
  }
  if (land_contact) b.land_contact_time += dt;
  for (size_t j = 0; j < s.pocket_forces.size(); ++j) {
    const double f = s.pocket_forces[j];
    b.pocket_force_squared += f * f * dt;
    b.pocket_force_max = std::max(b.pocket_force_max, std::fabs(pocket_peaks[j]));
    b.pocket_wear_work += s.pocket_wear_powers[j] * dt;
    if (has_previous_ && previous_approaches_[j] < 1.0 && s.pocket_approaches[j] >= 1.0) {
      ++b.pocket_impacts;
    }
  }
  for (size_t i = 0; i < s.power.size(); ++i) b.energy[i] += s.power[i] * dt;
  previous_approaches_.assign(s.pocket_approaches.begin(), s.pocket_approaches.end());
  previous_films_.assign(s.land_min_films.begin(), s.land_min_films.end());
  lands_ = s.land_forces.size();
  pockets_ = s.pocket_forces.size();
  previous_time_ = s.time;
  previous_orbit_angle_ = theta;
  last_shaft_angle_ = s.shaft_angle;
  has_previous_ = true;
}

SteadyStateStatistics SteadyStateAccumulator::Statistics(
    std::optional<double> settle_revolutions) const {
  SteadyStateStatistics st;
  st.epicyclic_cage_speed = reference_.epicyclic_cage_speed;
  st.land_clearance = reference_.land_clearance;
  // Complete revolutions: those the last row has passed.
  const long complete =
      std::min<long>(static_cast<long>(bins_.size()),
                     static_cast<long>(std::floor(last_shaft_angle_ / kTwoPi + 1e-9)));
  st.schedule_end_revolutions = reference_.steady_from_revolution;
  const long steady_from = static_cast<long>(std::ceil(reference_.steady_from_revolution - 1e-9));
  if (steady_from >= static_cast<long>(bins_.size())) {
    std::ostringstream m;
    m << "the run ends at revolution " << last_shaft_angle_ / kTwoPi
      << ", before the schedule's last point (revolution " << reference_.steady_from_revolution
      << "): no revolution at a steady operating point";
    throw std::invalid_argument(m.str());
  }
  const std::string after_schedule = steady_from > 0 ? ", after the schedule's last point" : "";
  long first = steady_from;
  if (settle_revolutions) {
    first = std::max(steady_from, static_cast<long>(std::ceil(*settle_revolutions - 1e-9)));
    if (!(*settle_revolutions >= 0) || first >= static_cast<long>(bins_.size())) {
      std::ostringstream m;
      m << "--settle = " << *settle_revolutions << " rev: must be in [0, "
        << last_shaft_angle_ / kTwoPi << ") rev, the revolutions of the run";
      throw std::invalid_argument(m.str());
    }
    st.settle_source = "given (--settle)" + after_schedule;
  } else if (complete - steady_from < 4) {
    st.settle_source = steady_from > 0
                           ? "not detected (fewer than 4 complete revolutions after the "
                             "schedule's last point): over all of them"
                           : "not detected (fewer than 4 complete revolutions): over the whole run";
  } else {
    // The first revolution from which every revolution's mean of `x` stays in its late band.
    struct Settled {
      long first;
      double reference, band;
    };
    auto settled = [&](auto mean_of) {
      std::vector<double> c;
      for (long k = 0; k < complete; ++k) c.push_back(mean_of(bins_[k]));
      const long half = (complete - steady_from) / 2;
      double reference = 0.0;
      for (long k = complete - half; k < complete; ++k) reference += c[k];
      reference /= half;
      double scatter = 0.0;
      for (long k = complete - half; k < complete; ++k) {
        scatter = std::max(scatter, std::fabs(c[k] - reference));
      }
      const double band = std::max(0.01 * std::fabs(reference), 1.5 * scatter);
      long f = complete;
      while (f > steady_from && std::fabs(c[f - 1] - reference) <= band) --f;
      return Settled{f, reference, band};
    };
    const Settled speed =
        settled([](const RevolutionBin& b) { return Ratio(b.cage_speed, b.duration); });
    const Settled orbit =
        settled([](const RevolutionBin& b) { return Ratio(b.orbit_radius, b.duration); });
    first = std::max(speed.first, orbit.first);
    st.settle_detected = true;
    std::ostringstream m;
    m << "detected: from revolution " << first << " every revolution's mean cage speed within "
      << Rpm(speed.band) << " rpm of " << Rpm(speed.reference) << " rpm (from " << speed.first
      << ") and mean orbit radius within " << orbit.band * 1e6 << " µm of " << orbit.reference * 1e6
      << " µm (from " << orbit.first << ")";
    m << after_schedule;
    st.settle_source = m.str();
  }
  st.settle_revolutions = static_cast<double>(first);
  st.settle_time = bins_.empty() ? 0.0 : bins_[first].start_time;
  RevolutionBin sum;
  for (size_t k = first; k < bins_.size(); ++k) {
    const RevolutionBin& b = bins_[k];
    sum.rows += b.rows;
    sum.duration += b.duration;
    sum.cage_speed += b.cage_speed;
    sum.whirl_angle += b.whirl_angle;
    sum.orbit_radius += b.orbit_radius;
    sum.orbit_radius_max = std::max(sum.orbit_radius_max, b.orbit_radius_max);
    sum.radial_velocity_squared += b.radial_velocity_squared;
    sum.land_contact_time += b.land_contact_time;
    sum.land_impacts += b.land_impacts;
    sum.land_force_squared += b.land_force_squared;
    sum.land_force_sum += b.land_force_sum;
    sum.land_force_max = std::max(sum.land_force_max, b.land_force_max);
    sum.pocket_force_squared += b.pocket_force_squared;
    sum.pocket_force_max = std::max(sum.pocket_force_max, b.pocket_force_max);
    sum.pocket_impacts += b.pocket_impacts;
    for (size_t i = 0; i < sum.energy.size(); ++i) sum.energy[i] += b.energy[i];
    sum.land_wear_work.resize(b.land_wear_work.size(), 0.0);
    for (size_t l = 0; l < b.land_wear_work.size(); ++l) {
      sum.land_wear_work[l] += b.land_wear_work[l];
    }
    sum.pocket_wear_work += b.pocket_wear_work;
    sum.land_pv += b.land_pv;
    sum.land_pv_max = std::max(sum.land_pv_max, b.land_pv_max);
  }
  // Archard: worn volume = k/H × ∫ W v dt.
  const double k_over_h = Ratio(reference_.wear_coefficient, reference_.hardness);
  for (const RevolutionBin& b : bins_) {
    for (const double work : b.land_wear_work) st.land_wear_volume_total += k_over_h * work;
    st.pocket_wear_volume_total += k_over_h * b.pocket_wear_work;
  }
  for (const double work : sum.land_wear_work) {
    st.land_wear_rate = std::max(
        st.land_wear_rate, Ratio(k_over_h * Ratio(work, sum.duration), reference_.land_wear_area));
  }
  st.pocket_wear_rate =
      Ratio(k_over_h * Ratio(sum.pocket_wear_work, sum.duration * static_cast<double>(pockets_)),
            reference_.pocket_wear_area);
  st.land_pv_mean = Ratio(sum.land_pv, sum.duration * static_cast<double>(lands_));
  st.land_pv_peak = sum.land_pv_max;
  st.rows = sum.rows;
  st.duration = sum.duration;
  st.revolutions = last_shaft_angle_ / kTwoPi - st.settle_revolutions;
  st.cage_speed = Ratio(sum.cage_speed, sum.duration);
  st.skid = st.epicyclic_cage_speed != 0.0 ? 1.0 - st.cage_speed / st.epicyclic_cage_speed : 0.0;
  st.whirl_speed = Ratio(sum.whirl_angle, sum.duration);
  st.whirl_ratio = Ratio(st.whirl_speed, st.cage_speed);
  st.orbit_radius_mean = Ratio(sum.orbit_radius, sum.duration);
  st.orbit_radius_max = sum.orbit_radius_max;
  st.radial_velocity_rms = std::sqrt(Ratio(sum.radial_velocity_squared, sum.duration));
  st.whirl_centrifugal_force =
      reference_.cage_mass * st.whirl_speed * st.whirl_speed * st.orbit_radius_mean;
  st.land_contact_fraction = Ratio(sum.land_contact_time, sum.duration);
  st.land_impacts_per_revolution = Ratio(static_cast<double>(sum.land_impacts), st.revolutions);
  st.land_force_sum_mean = Ratio(sum.land_force_sum, sum.duration);
  st.land_force_rms =
      std::sqrt(Ratio(sum.land_force_squared, sum.duration * static_cast<double>(lands_)));
  st.land_force_peak = sum.land_force_max;
  st.pocket_force_rms =
      std::sqrt(Ratio(sum.pocket_force_squared, sum.duration * static_cast<double>(pockets_)));
  st.pocket_force_peak = sum.pocket_force_max;
  st.pocket_impacts_per_revolution = Ratio(static_cast<double>(sum.pocket_impacts), st.revolutions);
  for (size_t i = 0; i < st.power_loss.size(); ++i) {
    st.power_loss[i] = Ratio(sum.energy[i], sum.duration);
  }
  return st;
}

double SteadyStateAccumulator::WhirlRatio(long k) const {
  return Ratio(bins_.at(k).whirl_angle, bins_.at(k).cage_speed);
}

std::optional<long> SteadyStateAccumulator::WhirlOnset(double threshold) const {
  constexpr long kLasting = 3;  // revolutions
  const long complete =
      std::min<long>(static_cast<long>(bins_.size()),
                     static_cast<long>(std::floor(last_shaft_angle_ / kTwoPi + 1e-9)));
  for (long k = 1; k + kLasting <= complete; ++k) {
    bool above = true;
    for (long i = k; i < k + kLasting && above; ++i) above = WhirlRatio(i) > threshold;
    if (above) return k;
  }
  return std::nullopt;
}

nlohmann::json SteadyStateStatistics::Json() const {
  nlohmann::json j = {
      {"settle_detected", settle_detected},
      {"settle_source", settle_source},
      {"settle_revolutions", settle_revolutions},
      {"settle_time_s", settle_time},
      {"schedule_end_revolutions", schedule_end_revolutions},
      {"revolutions", revolutions},
      {"duration_s", duration},
      {"rows", rows},
      {"cage_speed_rpm", Rpm(cage_speed)},
      {"epicyclic_cage_speed_rpm", Rpm(epicyclic_cage_speed)},
      {"cage_skid", skid},
      {"whirl_speed_rpm", Rpm(whirl_speed)},
      {"whirl_ratio", whirl_ratio},
      {"orbit_radius_mean_m", orbit_radius_mean},
      {"orbit_radius_max_m", orbit_radius_max},
      {"land_clearance_m", land_clearance},
      {"orbit_radius_mean_to_land_clearance", Ratio(orbit_radius_mean, land_clearance)},
      {"orbit_radius_max_to_land_clearance", Ratio(orbit_radius_max, land_clearance)},
      {"cage_radial_velocity_rms_m_per_s", radial_velocity_rms},
      {"whirl_centrifugal_force_N", whirl_centrifugal_force},
      {"land_contact_fraction", land_contact_fraction},
      {"land_impacts_per_rev", land_impacts_per_revolution},
      {"land_force_sum_mean_N", land_force_sum_mean},
      {"land_force_rms_N", land_force_rms},
      {"land_force_peak_N", land_force_peak},
      {"pocket_force_rms_N", pocket_force_rms},
      {"pocket_force_peak_N", pocket_force_peak},
      {"pocket_impacts_per_rev", pocket_impacts_per_revolution}};
  double total = 0.0;
  for (size_t i = 0; i < power_loss.size(); ++i) {
    j[std::string("power_loss_") + kPowerLossInteractions[i] + "_W"] = power_loss[i];
    total += power_loss[i];
  }
  j["power_loss_total_W"] = total;
  constexpr double kMicrometresPerHour = 1e6 * 3600.0;  // per m/s
  j["land_wear_rate_um_per_h"] = land_wear_rate * kMicrometresPerHour;
  j["pocket_wear_rate_um_per_h"] = pocket_wear_rate * kMicrometresPerHour;
  j["land_wear_volume_total_m3"] = land_wear_volume_total;
  j["pocket_wear_volume_total_m3"] = pocket_wear_volume_total;
  j["land_pv_mean_Pa_m_per_s"] = land_pv_mean;
  j["land_pv_peak_Pa_m_per_s"] = land_pv_peak;
  return j;
}

std::string SteadyStateStatistics::Text() const {
  std::ostringstream o;
  o.precision(4);
  o << "steady state over " << revolutions << " revolutions from revolution " << settle_revolutions
    << " (" << settle_source << "):\n"
    << "  cage speed " << Rpm(cage_speed) << " rpm (epicyclic " << Rpm(epicyclic_cage_speed)
    << " rpm), skid " << skid << "\n"
    << "  whirl " << Rpm(whirl_speed) << " rpm, whirl ratio " << whirl_ratio
    << "; orbit radius mean " << orbit_radius_mean * 1e6 << " µm, max " << orbit_radius_max * 1e6
    << " µm (" << Ratio(orbit_radius_max, land_clearance)
    << " of the land clearance), radial chatter " << radial_velocity_rms << " m/s RMS\n"
    << "  land: contact " << 100.0 * land_contact_fraction << " % of the time, "
    << land_impacts_per_revolution << " impacts/rev, force RMS " << land_force_rms << " N, peak "
    << land_force_peak << " N, lands' sum " << land_force_sum_mean
    << " N mean (whirl centrifugal force m Ω² r " << whirl_centrifugal_force << " N)\n"
    << "  pockets: force RMS " << pocket_force_rms << " N, peak " << pocket_force_peak << " N, "
    << pocket_impacts_per_revolution << " impacts/rev\n"
    << "  power loss:";
  for (size_t i = 0; i < power_loss.size(); ++i) {
    o << " " << kPowerLossInteractions[i] << " " << power_loss[i] << " W";
  }
  o << "\n  cage wear (Archard): land " << land_wear_rate * 1e6 * 3600.0 << " µm/h, pockets "
    << pocket_wear_rate * 1e6 * 3600.0 << " µm/h; land PV mean " << land_pv_mean * 1e-6
    << " MPa m/s, peak " << land_pv_peak * 1e-6 << " MPa m/s\n";
  return o.str();
}

}  // namespace rebdyn
