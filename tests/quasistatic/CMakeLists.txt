rebdyn_test(quasistatic_formulas_test SOURCES life_test.cc fits_test.cc DEPS rebdyn::quasistatic)
rebdyn_test(quasistatic_test SOURCES quasistatic_test.cc closed_forms_test.cc DEPS rebdyn::quasistatic rebdyn::io Boost::headers)
rebdyn_test(stiffness_test SOURCES stiffness_test.cc DEPS rebdyn::quasistatic rebdyn::io)
rebdyn_test(traction_uncertainty_test SOURCES traction_uncertainty_test.cc
            DEPS rebdyn::quasistatic rebdyn::io rebdyn::calibration)
