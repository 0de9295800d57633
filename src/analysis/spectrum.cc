#include "src/analysis/spectrum.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "src/base/errors.h"

namespace rebdyn {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Densities below this fraction of the largest are the FFT's rounding noise, not peaks.
constexpr double kRoundingFloor = 1e-12;

struct FftwFree {
  void operator()(fftw_complex* p) const { fftw_free(p); }
};
struct FftwPlanDestroy {
  void operator()(fftw_plan p) const { fftw_destroy_plan(p); }
};
using FftwBuffer = std::unique_ptr<fftw_complex[], FftwFree>;
using FftwPlan = std::unique_ptr<std::remove_pointer_t<fftw_plan>, FftwPlanDestroy>;

void RequireSegments(std::size_t samples, double sample_rate, int segment_length) {
  RequirePositive("WelchSpectrum", "sample_rate", sample_rate, "Hz");
  const auto m = static_cast<double>(samples);
  if (segment_length < 8 || segment_length % 2 != 0 || segment_length > m) {
    ThrowInvalidField("WelchSpectrum", "segment_length", segment_length, "-",
                      "an even number in [8, " + FormatValue(m) + "] (the samples)");
  }
}

// The periodic Hann window w_n = ½ (1 − cos 2πn/N), n = 0..N−1.
std::vector<double> HannWindow(int n) {
  std::vector<double> w(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) w[i] = 0.5 * (1.0 - std::cos(kTwoPi * i / n));
  return w;
}

// The modified periodogram |X_m|²/(f_s U), m = 0..N−1 (FFTW order), of every half-overlapping
// segment, each passed to `use` with the segment's index.
void ForEachPeriodogram(std::span<const std::complex<double>> x, double sample_rate, int n,
                        const std::function<void(int, const std::vector<double>&)>& use) {
  const std::vector<double> w = HannWindow(n);
  double u = 0.0;
  for (double v : w) u += v * v;
  FftwBuffer in(fftw_alloc_complex(static_cast<size_t>(n)));
  FftwBuffer out(fftw_alloc_complex(static_cast<size_t>(n)));
  if (!in || !out) throw std::bad_alloc();
  FftwPlan plan(fftw_plan_dft_1d(n, in.get(), out.get(), FFTW_FORWARD, FFTW_ESTIMATE));
  if (!plan) throw std::runtime_error("fftw_plan_dft_1d failed for N = " + std::to_string(n));
  const int hop = n / 2;
  const int segments = static_cast<int>((x.size() - n) / hop) + 1;
  std::complex<double> mean{0.0, 0.0};
  for (const std::complex<double>& v : x) mean += v;
  mean /= static_cast<double>(x.size());
  std::vector<double> periodogram(static_cast<size_t>(n));
  for (int k = 0; k < segments; ++k) {
    const std::span<const std::complex<double>> s = x.subspan(static_cast<size_t>(k) * hop, n);
    for (int i = 0; i < n; ++i) {
      const std::complex<double> y = w[i] * (s[i] - mean);
      in[i][0] = y.real();
      in[i][1] = y.imag();
    }
    fftw_execute(plan.get());
    for (int m = 0; m < n; ++m) {
      periodogram[m] = (out[m][0] * out[m][0] + out[m][1] * out[m][1]) / (sample_rate * u);
    }
    use(k, periodogram);
  }
}

// The one-sided density of a real signal from its two-sided periodogram (FFTW order).
std::vector<double> OneSided(const std::vector<double>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<double> one(static_cast<size_t>(n / 2 + 1));
  for (int m = 0; m <= n / 2; ++m) one[m] = (m == 0 || m == n / 2) ? p[m] : p[m] + p[n - m];
  return one;
}

std::vector<std::complex<double>> ToComplex(std::span<const double> x) {
  return {x.begin(), x.end()};
}

PowerSpectrum Welch(std::span<const std::complex<double>> x, double sample_rate, int n,
                    bool two_sided) {
  RequireSegments(x.size(), sample_rate, n);
  PowerSpectrum s;
  s.sample_rate = sample_rate;
  s.segment_length = n;
  s.two_sided = two_sided;
  std::vector<double> sum(static_cast<size_t>(n), 0.0);
  ForEachPeriodogram(x, sample_rate, n, [&](int k, const std::vector<double>& p) {
    s.segments = k + 1;
    for (int m = 0; m < n; ++m) sum[m] += p[m];
  });
  for (double& v : sum) v /= s.segments;
  const double df = s.resolution();
  if (two_sided) {  // FFTW order 0..N/2−1, −N/2..−1 → ascending −N/2..N/2−1
    for (int m = -n / 2; m < n / 2; ++m) {
      s.frequency.push_back(m * df);
      s.density.push_back(sum[(m + n) % n]);
    }
  } else {
    s.density = OneSided(sum);
    for (int m = 0; m <= n / 2; ++m) s.frequency.push_back(m * df);
  }
  return s;
}

}  // namespace

double PowerSpectrum::Integral() const {
  double sum = 0.0;
  for (double p : density) sum += p;
  return sum * resolution();
}

double PowerSpectrum::MeanFrequency() const {
  double moment = 0.0, sum = 0.0;
  for (size_t m = 0; m < density.size(); ++m) {
    moment += frequency[m] * density[m];
    sum += density[m];
  }
  return sum > 0.0 ? moment / sum : 0.0;
}

int PowerSpectrum::Bin(double f) const {
  if (frequency.empty()) return 0;
  const long m = std::lround((f - frequency.front()) / resolution());
  return static_cast<int>(std::clamp<long>(m, 0, static_cast<long>(frequency.size()) - 1));
}

PowerSpectrum WelchSpectrum(std::span<const double> signal, double sample_rate,
                            int segment_length) {
  return Welch(ToComplex(signal), sample_rate, segment_length, false);
}

PowerSpectrum WelchSpectrum(std::span<const std::complex<double>> signal, double sample_rate,
                            int segment_length) {
  return Welch(signal, sample_rate, segment_length, true);
}

Spectrogram ShortTimeSpectra(std::span<const double> signal, double sample_rate, int segment_length,
                             double start_time) {
  RequireSegments(signal.size(), sample_rate, segment_length);
  Spectrogram g;
  const int n = segment_length;
  for (int m = 0; m <= n / 2; ++m) g.frequency.push_back(m * sample_rate / n);
  ForEachPeriodogram(ToComplex(signal), sample_rate, n, [&](int k, const std::vector<double>& p) {
    g.time.push_back(start_time + (k * (n / 2) + 0.5 * n) / sample_rate);
    const std::vector<double> one = OneSided(p);
    g.density.insert(g.density.end(), one.begin(), one.end());
  });
  return g;
}

std::string PeakOptions::IsValid() const {
  std::string p;
  if (max_peaks < 1) p += FieldProblem("max_peaks", max_peaks, "-", "[1, inf)") + "\n";
  if (!(min_ratio_to_median > 0.0)) {
    p += FieldProblem("min_ratio_to_median", min_ratio_to_median, "-", "(0, inf)") + "\n";
  }
  return p;
}

std::vector<SpectralPeak> FindPeaks(const PowerSpectrum& s, const PeakOptions& options) {
  if (const std::string p = options.IsValid(); !p.empty()) {
    throw std::invalid_argument("PeakOptions: " + p);
  }
  const int bins = static_cast<int>(s.density.size());
  std::vector<double> sorted = s.density;
  std::nth_element(sorted.begin(), sorted.begin() + bins / 2, sorted.end());
  const double largest = *std::max_element(s.density.begin(), s.density.end());
  const double threshold =
      std::max(options.min_ratio_to_median * sorted[bins / 2], kRoundingFloor * largest);
  const double df = s.resolution();
  std::vector<SpectralPeak> peaks;
  for (int m = 1; m + 1 < bins; ++m) {
    const double p = s.density[m];
    if (!(p > s.density[m - 1] && p >= s.density[m + 1] && p >= threshold && p > 0.0)) continue;
    SpectralPeak peak;
    peak.bin_frequency = s.frequency[m];
    peak.density = p;
    const double a = std::log(std::max(s.density[m - 1], p * 1e-300));
    const double b = std::log(p);
    const double c = std::log(std::max(s.density[m + 1], p * 1e-300));
    const double curvature = a - 2.0 * b + c;
    const double offset = curvature < 0.0 ? 0.5 * (a - c) / curvature : 0.0;
    peak.frequency = peak.bin_frequency + std::clamp(offset, -0.5, 0.5) * df;
    for (int j = std::max(0, m - 2); j <= std::min(bins - 1, m + 2); ++j) {
      peak.power += s.density[j] * df;
    }
    peak.amplitude = std::sqrt((s.two_sided ? 1.0 : 2.0) * peak.power);
    peaks.push_back(peak);
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const SpectralPeak& x, const SpectralPeak& y) { return x.density > y.density; });
  if (static_cast<int>(peaks.size()) > options.max_peaks) peaks.resize(options.max_peaks);
  return peaks;
}

KinematicFrequencies BearingKinematicFrequencies(const BearingKinematics& k) {
  constexpr char kOwner[] = "BearingKinematics";
  RequirePositive(kOwner, "ball_diameter", k.ball_diameter, "m");
  RequireInRange(kOwner, "pitch_diameter", k.pitch_diameter, "m",
                 Range{k.ball_diameter, std::numeric_limits<double>::infinity(), true, true});
  if (k.ball_count < 1) ThrowInvalidField(kOwner, "ball_count", k.ball_count, "-", "[1, inf)");
  const Range angles{0.0, 0.5 * std::numbers::pi, false, true};
  RequireInRange(kOwner, "inner_contact_angle", k.inner_contact_angle, "rad", angles);
  RequireInRange(kOwner, "outer_contact_angle", k.outer_contact_angle, "rad", angles);
  RequireFinite(kOwner, "inner_speed", k.inner_speed, "rad/s");
  RequireFinite(kOwner, "outer_speed", k.outer_speed, "rad/s");
  const double g = k.ball_diameter / k.pitch_diameter;  // γ'
  const double ai = k.inner_contact_angle;
  const double ao = k.outer_contact_angle;
  const double fi = k.inner_speed / kTwoPi;
  const double fo = k.outer_speed / kTwoPi;
  KinematicFrequencies f;
  f.shaft = std::fabs(fi - fo);
  f.cage_signed = EpicyclicCageRate(g, ai, ao, fi, fo);
  f.cage = std::fabs(f.cage_signed);
  f.ball_pass_outer = k.ball_count * std::fabs(f.cage_signed - fo);
  f.ball_pass_inner = k.ball_count * std::fabs(fi - f.cage_signed);
  const double tan_beta = std::sin(ao) / (std::cos(ao) + g);
  const double cos_beta = 1.0 / std::sqrt(1.0 + tan_beta * tan_beta);
  const double outer = (std::cos(ao) + tan_beta * std::sin(ao)) / (1.0 + g * std::cos(ao));
  const double inner = (std::cos(ai) + tan_beta * std::sin(ai)) / (1.0 - g * std::cos(ai));
  f.ball_spin = f.shaft / (g * cos_beta * (outer + inner));
  return f;
}

PeakLabel NearestLabel(double f, const std::vector<FrequencyLabel>& labels, int max_harmonic) {
  PeakLabel best;
  double distance = std::numeric_limits<double>::infinity();
  for (const FrequencyLabel& l : labels) {
    for (int h = 1; h <= max_harmonic; ++h) {
      const double fh = h * l.frequency;
      if (std::fabs(std::fabs(f) - fh) < distance) {
        distance = std::fabs(std::fabs(f) - fh);
        best = {h == 1 ? l.name : std::to_string(h) + "×" + l.name, h, fh, std::fabs(f) / fh};
      }
    }
  }
  return best;
}

double OrbitAngularRate(std::span<const double> time, std::span<const double> y,
                        std::span<const double> z) {
  if (time.size() < 2 || y.size() != time.size() || z.size() != time.size()) {
    throw std::invalid_argument(
        "OrbitAngularRate: time, y and z must hold the same number (≥ 2) "
        "of samples; got " +
        std::to_string(time.size()) + ", " + std::to_string(y.size()) + ", " +
        std::to_string(z.size()));
  }
  const size_t n = time.size();
  double theta = std::atan2(z[0], y[0]);
  double st = 0.0, sth = 0.0, stt = 0.0, stth = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const double step = std::remainder(std::atan2(z[i], y[i]) - theta, kTwoPi);
      theta += step;
    }
    const double t = time[i] - time[0];
    st += t;
    sth += theta;
    stt += t * t;
    stth += t * theta;
  }
  const double dn = static_cast<double>(n);
  return (dn * stth - st * sth) / (dn * stt - st * st);
}

}  // namespace rebdyn
