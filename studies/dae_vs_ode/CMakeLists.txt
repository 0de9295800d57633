# Metrics of the dae_vs_ode study (studies/dae_vs_ode/run.sh).
add_executable(compare_runs compare_runs.cc)
target_link_libraries(compare_runs PRIVATE rebdyn_io nlohmann_json::nlohmann_json)
rebdyn_warnings(compare_runs)
add_executable(steady_errors steady_errors.cc)
target_link_libraries(steady_errors PRIVATE nlohmann_json::nlohmann_json)
rebdyn_warnings(steady_errors)
