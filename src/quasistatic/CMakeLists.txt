rebdyn_library(quasistatic SOURCES analysis.cc case_checks.cc fatigue_life.cc fits.cc mounting.cc
  quasistatic.cc stiffness.cc traction_uncertainty.cc
  DEPS rebdyn::model rebdyn::numerics rebdyn::contact rebdyn::analysis Ceres::ceres Eigen3::Eigen)
