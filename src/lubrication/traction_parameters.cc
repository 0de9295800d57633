#include "src/lubrication/traction_parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "src/base/errors.h"

namespace rebdyn {
namespace {

// The field of `lubricant` that holds parameter `index` of its model (L: Lubricant or const).
template <typename L>
auto* ParameterField(L* lub, int index) {
  using Field = std::conditional_t<std::is_const_v<L>, const double, double>;
  switch (lub->traction_model) {
    case TractionModel::kGuptaCurve: {
      auto& g = lub->gupta_curve;
      Field* fields[] = {&g.a, &g.b, &g.c, &g.d};
      return fields[index];
    }
    case TractionModel::kCode3Candidate: {
      auto& c = lub->code3;
      Field* fields[] = {&c.traction_viscosity, &c.pressure_coefficient,
                          &c.temperature_coefficient, &c.speed_exponent};
      return fields[index];
    }
    case TractionModel::kEyring: {
      Field* field = &lub->eyring.eyring_stress;
      return field;
    }
    case TractionModel::kLimitingShear: {
      auto& e = lub->eyring;
      Field* fields[] = {&e.limiting_shear_stress, &e.limiting_shear_pressure_slope};
      return fields[index];
    }
    case TractionModel::kThermalEyring: {
      auto& t = lub->thermal_eyring;
      Field* fields[] = {&t.eyring_stress,           &t.limiting_shear_stress,
                          &t.limiting_shear_pressure_slope, &t.temperature_coefficient,
                          &t.pressure_index,          &t.temperature_index};
      return fields[index];
    }
  }
  return static_cast<Field*>(nullptr);
}

}  // namespace

const std::vector<TractionParameterInfo>& TractionParameterTable(TractionModel model) {
  static const std::vector<TractionParameterInfo> gupta = {
      {"a", "-", "A"}, {"b", "s/m", "B"}, {"c", "s/m", "C"}, {"d", "-", "D"}};
  static const std::vector<TractionParameterInfo> code3 = {
      {"viscosity", "Pa s", "eta*"},
      {"pressure_coefficient", "m2/N", "alpha*"},
      {"temperature_coefficient", "1/K", "beta*"},
      {"speed_exponent", "-", "V_N"}};
  static const std::vector<TractionParameterInfo> eyring = {{"eyring_stress", "Pa", "tau0"}};
  static const std::vector<TractionParameterInfo> limiting = {
      {"limiting_shear_stress", "Pa", "tau_L0"}, {"pressure_slope", "-", "Lambda"}};
  static const std::vector<TractionParameterInfo> thermal = {
      {"eyring_stress", "Pa", "tau0"},
      {"limiting_shear_stress", "Pa", "tau_L0"},
      {"pressure_slope", "-", "Lambda"},
      {"temperature_coefficient", "1/K", "gamma_L"},
      {"roelands_pressure_index", "-", "Z"},
      {"roelands_temperature_index", "-", "S0"}};
  switch (model) {
    case TractionModel::kGuptaCurve:
      return gupta;
    case TractionModel::kCode3Candidate:
      return code3;
    case TractionModel::kEyring:
      return eyring;
    case TractionModel::kLimitingShear:
      return limiting;
    case TractionModel::kThermalEyring:
      break;
  }
  return thermal;
}

std::string_view TractionSectionName(TractionModel model) {
  switch (model) {
    case TractionModel::kGuptaCurve:
      return "gupta_curve";
    case TractionModel::kCode3Candidate:
      return "code3";
    case TractionModel::kEyring:
      return "eyring";
    case TractionModel::kLimitingShear:
      return "limiting_shear";
    case TractionModel::kThermalEyring:
      break;
  }
  return "thermal_eyring";
}

std::string_view TractionModelKey(TractionModel model) {
  return model == TractionModel::kCode3Candidate ? "code3_candidate" : TractionSectionName(model);
}

int TractionParameterIndex(TractionModel model, std::string_view key) {
  const std::vector<TractionParameterInfo>& table = TractionParameterTable(model);
  for (size_t i = 0; i < table.size(); ++i) {
    if (table[i].key == key) return static_cast<int>(i);
  }
  return -1;
}

const TractionParameterInfo& TractionParameter(TractionModel model, std::string_view key) {
  const int i = TractionParameterIndex(model, key);
  if (i < 0) {
    std::ostringstream msg;
    msg << "traction parameter '" << key << "' is not a parameter of the "
        << TractionModelKey(model) << " model; its parameters are:";
    for (const TractionParameterInfo& p : TractionParameterTable(model)) {
      msg << " " << p.key << " [" << p.unit << "]";
    }
    throw std::invalid_argument(msg.str());
  }
  return TractionParameterTable(model)[i];
}

double TractionParameterValue(const Lubricant& lubricant, std::string_view key) {
  TractionParameter(lubricant.traction_model, key);
  return *ParameterField(&lubricant, TractionParameterIndex(lubricant.traction_model, key));
}

void SetTractionParameter(Lubricant* lubricant, std::string_view key, double value) {
  TractionParameter(lubricant->traction_model, key);
  *ParameterField(lubricant, TractionParameterIndex(lubricant->traction_model, key)) = value;
}

void TractionCovariance::Validate(TractionModel model, std::string_view prefix) const {
  const std::string owner(prefix);
  for (const std::string& key : parameters) {
    try {
      TractionParameter(model, key);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(owner + ".parameters: " + e.what());
    }
  }
  for (size_t i = 0; i < parameters.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (parameters[i] == parameters[j]) {
        throw std::invalid_argument(owner + ".parameters: '" + parameters[i] +
                                    "' is listed twice");
      }
    }
  }
  const auto k = static_cast<Eigen::Index>(parameters.size());
  if (matrix.rows() != k || matrix.cols() != k) {
    std::ostringstream msg;
    msg << owner << ".matrix: " << matrix.rows() << " x " << matrix.cols() << " for " << k
        << " parameters (must be " << k << " x " << k << ")";
    throw std::invalid_argument(msg.str());
  }
  for (Eigen::Index i = 0; i < k; ++i) {
    RequireNonNegative(owner, "matrix[" + std::to_string(i) + "][" + std::to_string(i) + "]",
                       matrix(i, i), "unit^2");
    for (Eigen::Index j = 0; j < k; ++j) {
      const double a = matrix(i, j), b = matrix(j, i);
      RequireFinite(owner, "matrix[" + std::to_string(i) + "][" + std::to_string(j) + "]", a,
                    "unit^2");
      if (std::abs(a - b) > 1e-9 * std::sqrt(matrix(i, i) * matrix(j, j)) + 1e-300) {
        ThrowInvalidField(owner, "matrix[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                          a, "unit^2",
                          "= matrix[" + std::to_string(j) + "][" + std::to_string(i) +
                              "] = " + FormatValue(b) + " (symmetric to 1e-9)");
      }
    }
  }
}

}  // namespace rebdyn
