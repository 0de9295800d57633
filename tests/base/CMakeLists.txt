# Tests of base/ (rebdyn_test from cmake/RebdynTargets.cmake)
rebdyn_test(base_test SOURCES errors_test.cc stored_rounding_test.cc DEPS rebdyn::base)
