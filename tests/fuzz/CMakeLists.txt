# libFuzzer harnesses (clang, -DREBDYN_FUZZ=ON): one per reader of user files. Run by
# scripts/sanitize-and-fuzz.sh for a fixed time each with seeds from data/ (README "CI").
function(rebdyn_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE REBDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rebdyn_warnings(${name})
endfunction()

rebdyn_fuzzer(case_reader_fuzz DEPS rebdyn::io)
rebdyn_fuzzer(traction_csv_fuzz DEPS rebdyn::calibration)
rebdyn_fuzzer(checkpoint_fuzz DEPS rebdyn::io)
