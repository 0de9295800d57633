rebdyn_test(run_output_test SOURCES run_output_test.cc DEPS rebdyn::app)
rebdyn_test(spectrum_command_test SOURCES spectrum_command_test.cc DEPS rebdyn::app)
rebdyn_test(calibrate_command_test SOURCES calibrate_command_test.cc DEPS rebdyn::cli)
rebdyn_test(quasistatic_command_test SOURCES quasistatic_command_test.cc DEPS rebdyn::app)
