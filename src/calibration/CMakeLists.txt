# Traction calibration (DESIGN.md §7): traction data, residuals, Ceres fits, statistics and
# validation. Links neither SUNDIALS nor HDF5.
rebdyn_library(calibration
  SOURCES traction_rig.cc traction_data.cc fitted_traction_laws.cc traction_fit.cc fit_report.cc
          traction_parameter_law.cc
  DEPS rebdyn::base rebdyn::lubrication rebdyn::contact Ceres::ceres Eigen3::Eigen)

# The generator of the synthetic sets in data/traction/ (data/traction/generate.sh).
add_executable(make_synthetic_traction tools/make_synthetic_traction.cc)
target_link_libraries(make_synthetic_traction PRIVATE rebdyn_calibration)
rebdyn_warnings(make_synthetic_traction)

# Fits of traction parameters to bearing measurements (quasi-static, implicit-function-theorem
# derivatives): links the quasi-static solver, so apart from the rig calibration above.
rebdyn_library(bearing_calibration SOURCES bearing_fit.cc
  DEPS rebdyn::calibration rebdyn::quasistatic rebdyn::io Ceres::ceres Eigen3::Eigen)
