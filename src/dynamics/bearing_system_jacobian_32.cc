// BearingSystem's Jacobian from Jet<32> blocks (a free inner ring; bearing_system_terms.h), in its
// own translation unit so that it compiles in parallel with the others.
#include "src/dynamics/bearing_system_terms.h"

namespace rebdyn {

template void BearingSystem::JacobianWithJets<32>(double, const double*, double*) const;

}  // namespace rebdyn
