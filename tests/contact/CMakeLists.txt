# Tests of contact/ (rebdyn_test from cmake/RebdynTargets.cmake)
rebdyn_test(contact_test SOURCES hertz_test.cc elliptic_test.cc local_jet_test.cc DEPS rebdyn::contact Ceres::ceres)
