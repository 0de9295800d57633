# File formats only: case and lubricant files, the quasi-static report, time series (HDF5,
# CSV), run summary, checkpoint, atomic writes and the run folder's lock. Not linked to the
# dynamics library: the checkpoint's RunStatistics is a header of plain numbers
# (src/dynamics/run_statistics.h), so the readers' tests and fuzzers build without it.
rebdyn_library(io SOURCES yaml_fields.cc case_reader.cc quasistatic_report.cc lubricant_writer.cc
  bearing_measurements.cc
  time_series.cc run_summary.cc checkpoint.cc atomic_write.cc run_folder.cc
  DEPS rebdyn::quasistatic rebdyn::model rebdyn::contact rebdyn::base
       yaml-cpp nlohmann_json::nlohmann_json HDF5::HDF5 hdf5::hdf5_hl)
# Where FindLubricantFile looks after the case's folder and the environment: the installed
# share/rebdyn (data/ is installed there) and the source tree's data/.
include(GNUInstallDirs)
# REBDYN_VERSION and REBDYN_GIT_COMMIT (the commit the build was configured at): what
# checkpoints and run provenance record and `rebdyn --version` prints (RebdynVersion(),
# RebdynGitCommit()).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE REBDYN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT REBDYN_GIT_COMMIT)
  set(REBDYN_GIT_COMMIT "unknown")
endif()
target_compile_definitions(rebdyn_io PRIVATE
  REBDYN_VERSION="${PROJECT_VERSION}"
  REBDYN_GIT_COMMIT="${REBDYN_GIT_COMMIT}"
  REBDYN_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rebdyn"
  REBDYN_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/lubricants ${PROJECT_SOURCE_DIR}/data/cases
                  ${PROJECT_SOURCE_DIR}/data/sweeps
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rebdyn)
