// BearingSystem's Jacobians from Jet<20> and Jet<22> blocks (the dae and full layouts with a
// prescribed inner and a fixed outer ring; bearing_system_terms.h), in their own translation
// unit so that they compile in parallel with bearing_system.cc and the wide ones.
#include "src/dynamics/bearing_system_terms.h"

namespace rebdyn {

template void BearingSystem::JacobianWithJets<20>(double, const double*, double*) const;
template void BearingSystem::JacobianWithJets<22>(double, const double*, double*) const;

}  // namespace rebdyn
