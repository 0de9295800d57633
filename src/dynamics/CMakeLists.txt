# The bearing as a dynamic system: state layout, the stateless BearingSystem and the three
# formulations (full, constrained, dae) on the integrators of numerics/.
rebdyn_library(dynamics SOURCES state_layout.cc bearing_system.cc bearing_system_jacobian_20.cc
          bearing_system_jacobian_32.cc bearing_system_jacobian_42.cc observables.cc formulations.cc
          formulation_choice.cc
  DEPS rebdyn::quasistatic rebdyn::model rebdyn::numerics Ceres::ceres Eigen3::Eigen
       OpenMP::OpenMP_CXX)
