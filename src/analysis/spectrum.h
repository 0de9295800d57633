// Spectra of sampled signals (`rebdyn spectrum`, DESIGN.md §6): Welch-averaged power spectral
// densities with FFTW, their peaks, the kinematic frequencies of a ball bearing that label them,
// and the time-domain whirl rate of an orbit.
//
// Welch PSD (Welch 1967, IEEE Trans. Audio Electroacoust. 15:70–73). A signal x_n, n = 0..M−1,
// sampled at f_s, is cut into K segments of N samples (N even) overlapping by N/2: segment k
// starts at k N/2, K = ⌊(M − N)/(N/2)⌋ + 1 (samples after the last full segment are unused).
// The record's mean is removed, y_n = x_n − x̄ (not each segment's: that would also remove most
// of a component slower than a segment, e.g. a cage whirl slower than 1/(N Δt): on 40
// revolutions of the engine case, with an irregular whirl of 62 Hz mean, the orbit's mean
// frequency at N = 64 rose from 77 to 120 Hz). Each segment of y is multiplied by the periodic
// Hann window
//   w_n = ½ (1 − cos 2πn/N) = sin²(πn/N),  U = Σ_n w_n² = 3N/8,  Σ_n w_n = N/2,
// and transformed by FFTW, X_m = Σ_n w_n y_n e^{−2πi mn/N}. The two-sided density at
// f_m = m Δf, Δf = f_s/N, is the average of the K modified periodograms
//   P_m = (1/K) Σ_k |X_m^(k)|² / (f_s U)                                          [unit²/Hz]
// (bins m = −N/2 .. N/2−1 for a complex signal, e.g. y + i z of an orbit, where the sign of f
// tells the direction of rotation). A real signal gets the one-sided density on m = 0 .. N/2:
// 2 P_m for 0 < m < N/2, P_0 and P_{N/2} once.
//
// Normalisation. Dividing by U (not (Σw)²) makes the level of white noise of variance σ²
// σ²/f_s two-sided, 2σ²/f_s one-sided, whatever the window. By Parseval's theorem for the DFT
// (Σ_m |X_m|² = N Σ_n |w_n y_n|²) the integral of the density is
//   Σ_m P_m Δf = (1/K) Σ_k Σ_n w_n² |y_n^(k)|² / U,
// the window-weighted mean square of the segments about the record's mean: the variance of a
// stationary signal, and exactly the variance Σ A_j²/2 of a sum of tones
// A_j cos(2π m_j n/N + φ_j) on bins 2 ≤ m_j ≤ N/2 − 2 that are at least 3 bins apart (w_n²
// holds only the harmonics 0, 1, 2 of 2π/N, so the tones' squares and cross terms sum to zero
// against it; likewise Σ|A_j|² for complex tones A_j e^{2πi m_j n/N}, m_j ≠ 0, 3 bins apart).
// A tone's power falls in the Hann main lobe, m_0 ± 2 bins; at a bin centre the density there is
// the tone's power divided by the window's equivalent noise bandwidth
//   ENBW = f_s U/(Σ w_n)² = 1.5 Δf.
//
// Kinematic frequencies of a ball bearing with outer-race control (Jones 1960; Harris 2001,
// ch. 8; Harris & Kotzalas 2006, vol. 1; docs/physics.md §12), for ring rotation frequencies
// f_i, f_o, ball count Z, ball diameter D, pitch diameter d_m, γ' = D/d_m and the inner and
// outer contact angles α_i, α_o:
//   shaft               f_s  = |f_i − f_o|
//   cage rotation       f_c  = f_o + (f_i − f_o)(1 − γ' cos α_i)/(1 + cos(α_i − α_o))
//   ball pass, outer    BPFO = Z |f_c − f_o|
//   ball pass, inner    BPFI = Z |f_i − f_c|
//   ball spin           BSF  = |f_i − f_o| / (γ' cos β (C_o + C_i)),
//                       C_o = (cos α_o + tan β sin α_o)/(1 + γ' cos α_o),
//                       C_i = (cos α_i + tan β sin α_i)/(1 − γ' cos α_i),
//                       tan β = sin α_o/(cos α_o + γ')  (β: the ball's spin axis),
// the ball's rotation rate relative to the cage. For α_i = α_o = α, with γ = γ' cos α, f_c is
// the epicyclic ½[f_i (1 − γ) + f_o (1 + γ)], BPFO and BPFI the textbook (Z/2) f_s (1 ∓ γ), and
// BSF is within 0.2 % of the textbook (d_m/2D)(1 − γ²) f_s (engine case at 25°: 1207.8 against
// 1206.2 Hz), which assumes the spin axis along the contact line (β = α). At unequal angles
// f_c and BSF match rebdyn's quasi-static race-control solution ball by ball to 1e-4 and 1e-3
// (tests/analysis/spectrum_test.cc; the solution has the displaced ring's exact contacts).
#pragma once

#include <cmath>
#include <complex>
#include <span>
#include <string>
#include <vector>

namespace rebdyn {

// A Welch power spectral density (the equations above).
struct PowerSpectrum {
  double sample_rate{};           // f_s [Hz]
  int segment_length{};           // N [-]
  int segments{};                 // K [-]
  bool two_sided{};               // complex signal: bins −N/2 .. N/2−1; else one-sided 0 .. N/2
  std::vector<double> frequency;  // f_m [Hz], ascending
  std::vector<double> density;    // P_m [unit²/Hz], one per frequency

  double resolution() const { return sample_rate / segment_length; }  // Δf [Hz]
  // Equivalent noise bandwidth of the Hann window, 1.5 Δf [Hz].
  double noise_bandwidth() const { return 1.5 * resolution(); }
  // Σ_m P_m Δf [unit²]: the variance, by Parseval (see above).
  double Integral() const;
  // The power-weighted mean frequency Σ_m f_m P_m / Σ_m P_m [Hz]. For an orbit
  // y + i z = R e^{iθ(t)} it is the mean whirl rate ⟨R² θ̇⟩/(2π⟨R²⟩) over the (windowed)
  // segments (∫ f |Z(f)|² df = (1/2π) ∫ Im(z̄ ż) dt), however irregular the whirl.
  double MeanFrequency() const;
  // Index of the bin nearest to `f` [Hz] (clamped to the grid).
  int Bin(double f) const;
};

// Welch PSD of a real signal (one-sided) or a complex one (two-sided). Throws
// std::invalid_argument naming `segment_length` (even, in [8, samples]) or `sample_rate` (> 0).
PowerSpectrum WelchSpectrum(std::span<const double> signal, double sample_rate, int segment_length);
PowerSpectrum WelchSpectrum(std::span<const std::complex<double>> signal, double sample_rate,
                            int segment_length);

// Short-time spectra of a real signal: one Hann periodogram per half-overlapping segment (the
// record's mean removed), the K-segment average of which is WelchSpectrum. For spectrograms of runs
// whose speed changes.
struct Spectrogram {
  std::vector<double> time;       // [s] centre of each segment, t_0 + (k N/2 + N/2)/f_s
  std::vector<double> frequency;  // [Hz] one-sided, 0 .. f_s/2
  std::vector<double> density;    // [unit²/Hz], [segments × frequencies] row-major
};
Spectrogram ShortTimeSpectra(std::span<const double> signal, double sample_rate, int segment_length,
                             double start_time);

// A peak of a density: a bin above both neighbours.
struct SpectralPeak {
  double frequency{};      // [Hz], interpolated: vertex of the parabola through ln P at the
                           // peak bin and its neighbours (exact for a Gaussian lobe)
  double bin_frequency{};  // [Hz], f_m of the peak bin
  double density{};        // P_m at the peak bin [unit²/Hz]
  double power{};          // Σ P Δf over the main lobe, bins m − 2 .. m + 2 [unit²]
  double amplitude{};      // amplitude of the tone of that power: √(2 power) of A cos for a
                           // one-sided density, √power of A e^{iωt} for a two-sided one [unit]
};

struct PeakOptions {
  int max_peaks{8};                  // the strongest this many [-], ≥ 1
  double min_ratio_to_median{10.0};  // a peak's density ≥ this × the median density [-], > 0
  std::string IsValid() const;       // empty, or "<field> = <value> ..." per bad field
};

// The strongest local maxima (ordered by density, strongest first) that stand
// min_ratio_to_median above the median density and above 1e-12 of the largest (below that is
// the FFT's rounding noise). Throws std::invalid_argument for bad options.
std::vector<SpectralPeak> FindPeaks(const PowerSpectrum& spectrum, const PeakOptions& options);

// Inputs of the kinematic frequencies (the equations above). SI, angles in rad.
struct BearingKinematics {
  double ball_diameter{};        // D [m]
  double pitch_diameter{};       // d_m [m]
  int ball_count{};              // Z [-]
  double inner_contact_angle{};  // α_i [rad]
  double outer_contact_angle{};  // α_o [rad]
  double inner_speed{};          // ω_i [rad/s]
  double outer_speed{};          // ω_o [rad/s]
};

struct KinematicFrequencies {
  double shaft{};            // f_s [Hz]
  double cage{};             // |f_c| [Hz]
  double cage_signed{};      // f_c [Hz], signed like the ring speeds
  double ball_pass_outer{};  // BPFO [Hz]
  double ball_pass_inner{};  // BPFI [Hz]
  double ball_spin{};        // BSF [Hz]
};

// Throws std::invalid_argument naming the field (diameters > 0, D < d_m, Z ≥ 1, angles in
// [0, 90°)).
KinematicFrequencies BearingKinematicFrequencies(const BearingKinematics& k);

// The cage's epicyclic (outer-race control) rate of the equations above, for any scalar T
// (a Jet differentiates it in the contact angles), in the unit of the ring rates ω_i, ω_o:
//   ω_c = ω_o + (ω_i − ω_o) (1 − γ' cos α_i)/(1 + cos(α_i − α_o)),  γ' = D/d_m.
template <typename T>
T EpicyclicCageRate(double diameter_ratio, const T& inner_contact_angle,
                    const T& outer_contact_angle, double inner_rate, double outer_rate) {
  using std::cos;
  return outer_rate + (inner_rate - outer_rate) * (1.0 - diameter_ratio * cos(inner_contact_angle)) /
                          (1.0 + cos(inner_contact_angle - outer_contact_angle));
}

// A named frequency a peak can be labelled with, e.g. {"BPFO", 2638.1}.
struct FrequencyLabel {
  std::string name;
  double frequency{};  // [Hz], > 0
};

// The label nearest to |f| among the labels' harmonics h·f_l, h = 1..max_harmonic, and
// ratio = |f|/(h f_l); name is "2×BPFO" for h = 2. Empty name if there are no labels.
struct PeakLabel {
  std::string name;
  int harmonic{};
  double frequency{};  // h f_l [Hz]
  double ratio{};      // |f| / (h f_l) [-]
};
PeakLabel NearestLabel(double f, const std::vector<FrequencyLabel>& labels, int max_harmonic = 3);

// Whirl rate of an orbit (y(t), z(t)) in the time domain: the least-squares slope of the
// unwrapped angle θ = atan2(z, y) against t, unwrapped so that successive samples differ by
// less than π [rad/s]; positive for rotation from y to z. Throws std::invalid_argument for fewer
// than 2 samples or spans of different lengths.
double OrbitAngularRate(std::span<const double> time, std::span<const double> y,
                        std::span<const double> z);

}  // namespace rebdyn
