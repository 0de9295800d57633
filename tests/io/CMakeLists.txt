rebdyn_test(io_test SOURCES case_reader_test.cc checkpoint_test.cc output_files_test.cc
            traction_covariance_test.cc DEPS rebdyn::io)
