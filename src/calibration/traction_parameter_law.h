// A lubricant's lubricated traction law as a function of chosen parameters θ (the
// TractionParameterLaw of lubrication/traction_parameters.h), with the exact gradient ∂κ/∂θ by
// ceres::Jet through the identities the fits use (fitted_traction_laws.h): the kernels'
// formulas, not a second copy. The smooth cap of the Eyring and limiting-shear laws
// (max_coefficient) is applied as the kernels apply it. Value: the kernel's κ to rounding.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "src/lubrication/lubricant.h"
#include "src/lubrication/traction_parameters.h"

namespace rebdyn {

// θ = the lubricant's parameters `keys` (at most kMaxTractionParameters, each once), at their
// values in `lubricant` (copied). Throws std::invalid_argument naming a key that is not one of
// the model's parameters, or a repeated key.
std::unique_ptr<TractionParameterLaw> MakeTractionParameterLaw(const Lubricant& lubricant,
                                                               const std::vector<std::string>& keys);

}  // namespace rebdyn
