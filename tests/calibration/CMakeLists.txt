rebdyn_test(calibration_test
  SOURCES traction_data_test.cc fitted_traction_laws_test.cc traction_residuals_test.cc
          traction_fit_test.cc traction_parameter_law_test.cc
  DEPS rebdyn::calibration)
rebdyn_test(bearing_fit_test SOURCES bearing_fit_test.cc DEPS rebdyn::bearing_calibration)
