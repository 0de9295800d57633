// SUNDIALS IDA (variable-order BDF for implicit DAEs) with a KLU sparse direct solver on a
// fixed CSC pattern (symbolic factorisation once), for index-1 systems F(t, y, y') = 0, behind
// TimeIntegrator. Consistent initial values by IDACalcIC(IDA_YA_YDP_INIT): algebraic components
// of y and the derivatives of the differential ones are computed with the differential y held
// fixed. Algebraic error control stays on (IDASetSuppressAlg is not used: DESIGN.md §9).
// When the corrector fails (IDA_CONV_FAIL) because the algebraic equations lost their root (a
// fold), the system may move to another branch (DaeSystem::RejoinAlgebraic); IDA restarts there
// (IDAReInit, IDACalcIC) within the same Advance, counted in IntegratorStats::restarts and
// described by TakeNotes().
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>

#include "src/numerics/time_integrator.h"

namespace rebdyn {

class IdaIntegrator : public TimeIntegrator {
 public:
  // start.yp: first guess of y'(t0); CalcInitialConditions() makes (y0, y0') consistent.
  IdaIntegrator(DaeSystem& system, const IntegratorState& start, const IntegratorOptions& options);
  ~IdaIntegrator() override;
  IdaIntegrator(const IdaIntegrator&) = delete;
  IdaIntegrator& operator=(const IdaIntegrator&) = delete;

  // IDACalcIC(IDA_YA_YDP_INIT, t_first_output); writes the corrected y and y' into *state.
  void CalcInitialConditions(double t_first_output, IntegratorState* state);
  void Advance(double t_out, IntegratorState* state) override;
  void Reinit(const IntegratorState& state) override;
  void ReinitAfterJump(double t_next, IntegratorState* state) override;
  IntegratorStats Stats() const override;
  const char* name() const override { return "IDA + KLU"; }
  std::vector<std::string> TakeNotes() override;
  // Root functions g(t, y) (IDARootInit, `count` of them): IDA locates each sign change of a
  // g_i within its step and stops there (counted in Stats().roots); with `restart`, IDA then
  // restarts at the root (IDAReInit: order 1, a fresh history), so that no BDF history
  // straddles the event. count = 0 removes them.
  using RootFunction = std::function<void(double t, const double* y, double* g)>;
  void SetRootFunctions(int count, RootFunction g, bool restart);
  // |estimated local error| × error weight per component for the last step (IDAGetEstLocalErrors
  // × IDAGetErrWeights): entries near 1 are the ones that limit the step size.
  Eigen::VectorXd WeightedLocalErrors() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rebdyn
