// BearingSystem's Jacobian from Jet<42> blocks (a free outer ring; bearing_system_terms.h), in its
// own translation unit so that it compiles in parallel with the others.
#include "src/dynamics/bearing_system_terms.h"

namespace rebdyn {

template void BearingSystem::JacobianWithJets<42>(double, const double*, double*) const;

}  // namespace rebdyn
