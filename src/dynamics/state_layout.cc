#include "src/dynamics/state_layout.h"

#include <stdexcept>

namespace rebdyn {

StateLayout::StateLayout(FormulationKind kind, int balls, int ring_dofs, int outer_ring_dofs)
    : kind_(kind), balls_(balls), ring_dofs_(ring_dofs), outer_ring_dofs_(outer_ring_dofs) {
  if (ring_dofs != 0 && ring_dofs != 3 && ring_dofs != 5) {
    throw std::invalid_argument("StateLayout: the inner ring has 0, 3 or 5 degrees of freedom");
  }
  if (outer_ring_dofs != 0 && outer_ring_dofs != 5) {
    throw std::invalid_argument("StateLayout: the outer ring has 0 or 5 degrees of freedom");
  }
  per_ball_ = kind == FormulationKind::kFull ? 9 : kind == FormulationKind::kDae ? 7 : 5;
}

int StateLayout::Axial() const {
  switch (kind_) {
    case FormulationKind::kFull:
      return 0;
    case FormulationKind::kDae:
      return 5;
    case FormulationKind::kConstrained:
      break;
  }
  return -1;
}

int StateLayout::Radial() const {
  const int x = Axial();
  return x < 0 ? -1 : x + 1;
}

std::vector<double> StateLayout::DifferentialIds() const {
  std::vector<double> id(size(), 1.0);
  if (kind_ == FormulationKind::kDae) {
    for (int j = 0; j < balls_; ++j) id[Ball(j) + Axial()] = id[Ball(j) + Radial()] = 0.0;
  }
  return id;
}

std::string StateLayout::Name(int index) const {
  static const char* kFull[] = {"x",          "r",      "theta",  "x_rate", "r_rate",
                                "theta_rate", "omega1", "omega2", "omega3"};
  static const char* kReduced[] = {"theta", "theta_rate", "omega1", "omega2", "omega3", "x", "r"};
  static const char* kCage[] = {"px", "py", "pz", "vx", "vy", "vz", "qw",
                                "qx", "qy", "qz", "wx", "wy", "wz"};
  static const char* kRing[] = {"px", "py",     "pz",     "vx",          "vy",
                                "vz", "tilt_y", "tilt_z", "tilt_rate_y", "tilt_rate_z"};
  if (index < Cage()) {
    const int j = index / per_ball_;
    const int k = index % per_ball_;
    return "ball" + std::to_string(j) + "." +
           (kind_ == FormulationKind::kFull ? kFull[k] : kReduced[k]);
  }
  if (index < Ring()) return std::string("cage.") + kCage[index - Cage()];
  if (index < OuterRing()) return std::string("inner_ring.") + kRing[index - Ring()];
  return std::string("outer_ring.") + kRing[index - OuterRing()];
}

std::string StateLayout::Describe() const {
  return std::to_string(balls()) + " balls x " + std::to_string(per_ball()) + ", cage " +
         std::to_string(kCageSize) + ", inner ring " + std::to_string(ring_size()) +
         (free_outer_ring() ? ", outer ring " + std::to_string(outer_ring_size()) : std::string());
}

}  // namespace rebdyn
