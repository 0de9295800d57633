// Flat state vector of a formulation and the map between its scaled entries and the bodies'
// physical states (DESIGN.md §3–5; MuJoCo-style named slices).
//
// Integrators see nondimensional states and the time τ = t/T* (seed scales: L* = D/2 unless
// given, F* = load scale, T* = sqrt(m_b L*/F*), V* = L*/T*). Offsets are integrated, not
// absolute coordinates (DESIGN.md §9): the ball's radius from the pitch radius, its orbit angle
// from the reference orbit ψ_j + ω_ref t, its orbital rate from ω_ref, with ω_ref the
// quasi-static cage speed — so no tolerance is absolute on an unbounded angle.
//
// Slices (entries per body):
//   ball j, full:        [x, r, θ, ẋ, ṙ, θ̇, ω_1, ω_2, ω_3]                  (9)
//   ball j, constrained: [θ, θ̇, ω_1, ω_2, ω_3]; (x, r) solved per evaluation  (5)
//   ball j, dae:         [θ, θ̇, ω_1, ω_2, ω_3 | x, r] (last two algebraic)    (7)
//   cage:                [p (3), v (3), q (4), ω_body (3)]                      (13)
//   inner ring:          [p (3), v (3)] + [β (2), β̇ (2)] when the tilt is free (6 or 10);
//                        none when its motion is prescribed (RingMotion::kPrescribed)
//   outer ring:          [p (3), v (3), β (2), β̇ (2)] when it is free (10); none when fixed
// Balls come first and the cage and rings (the dense border of the Jacobian) last.
#pragma once

#include <string>
#include <vector>

namespace rebdyn {

enum class FormulationKind { kFull, kConstrained, kDae };

struct Scales {
  double length{};    // L* [m]
  double force{};     // F* [N]
  double time{};      // T* [s]
  double velocity{};  // V* = L*/T* [m/s]
};

// Entries within the cage slice: [p (3), v (3), q (4), ω_body (3)].
struct CageSlice {
  static constexpr int kPosition = 0;    // p_c / L* (3)
  static constexpr int kVelocity = 3;    // v_c / V* (3)
  static constexpr int kQuaternion = 6;  // q = (w, x, y, z), body → I (4)
  static constexpr int kBodyRate = 10;   // ω in the cage body frame × T* (3)
  static constexpr int kSize = 13;
};

// Entries within a ring slice: [p (3), v (3)] and, with a free tilt, [β (2), β̇ (2)] (the inner
// ring's; a free outer ring always has all ten).
struct RingSlice {
  static constexpr int kPosition = 0;  // p / L* (3)
  static constexpr int kVelocity = 3;  // v / V* (3)
  static constexpr int kTilt = 6;      // (β_y, β_z) [rad] (2)
  static constexpr int kTiltRate = 8;  // β̇ × T* (2)
  static constexpr int kMaxSize = 10;
};

class StateLayout {
 public:
  // ring_dofs: the inner ring's degrees of freedom (0: prescribed, 3: translation, 5: and tilt);
  // outer_ring_dofs: the outer ring's (0: fixed, 5: free).
  StateLayout(FormulationKind kind, int balls, int ring_dofs, int outer_ring_dofs = 0);

  FormulationKind kind() const { return kind_; }
  int balls() const { return balls_; }
  int per_ball() const { return per_ball_; }
  int Ball(int j) const { return j * per_ball_; }
  int Cage() const { return balls_ * per_ball_; }
  static constexpr int kCageSize = CageSlice::kSize;
  int Ring() const { return Cage() + kCageSize; }
  int ring_size() const { return 2 * ring_dofs_; }
  bool free_ring() const { return ring_dofs_ > 0; }
  bool free_tilt() const { return ring_dofs_ == 5; }
  int OuterRing() const { return Ring() + ring_size(); }
  int outer_ring_size() const { return 2 * outer_ring_dofs_; }
  bool free_outer_ring() const { return outer_ring_dofs_ > 0; }
  int size() const { return OuterRing() + outer_ring_size(); }
  // Within a ball slice: where the differential (θ, θ̇, ω) and the positional (x, r, ẋ, ṙ)
  // entries sit (−1 if the formulation has none).
  int OrbitAngle() const { return kind_ == FormulationKind::kFull ? 2 : 0; }
  int OrbitRate() const { return kind_ == FormulationKind::kFull ? 5 : 1; }
  int Spin() const { return kind_ == FormulationKind::kFull ? 6 : 2; }
  int Axial() const;   // x
  int Radial() const;  // r
  // "18 balls x 7, cage 13, inner ring 0" (", outer ring 10" when it is free): the slices, as
  // checkpoints record them (Checkpoint::state_layout).
  std::string Describe() const;
  int AxialRate() const { return kind_ == FormulationKind::kFull ? 3 : -1; }
  int RadialRate() const { return kind_ == FormulationKind::kFull ? 4 : -1; }
  // Entries of the cage and rings (the border of the Jacobian) [-].
  int border_size() const { return size() - Cage(); }
  // 1 for differential entries, 0 for algebraic ones (IDASetId).
  std::vector<double> DifferentialIds() const;
  std::string Name(int index) const;

 private:
  FormulationKind kind_;
  int balls_;
  int ring_dofs_;
  int outer_ring_dofs_;
  int per_ball_;
};

}  // namespace rebdyn
