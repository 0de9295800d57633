# One file per command (check, quasistatic, stiffness, run, plot, spectrum, compare, calibrate,
# sweep), the progress display and the steady-state statistics' view of a run (steady_reference).
rebdyn_library(app
  SOURCES check_command.cc quasistatic_command.cc stiffness_command.cc run_command.cc
          plot_command.cc spectrum_command.cc compare_command.cc calibrate_command.cc sweep_command.cc progress.cc
          calibrate_bearing_command.cc
          steady_reference.cc
  DEPS rebdyn::io rebdyn::dynamics rebdyn::calibration rebdyn::bearing_calibration
       rebdyn::analysis rebdyn::sweep)
# The plotting scripts (FindPlotScript): beside the executable, in its ../share/rebdyn (where
# `install` puts them, so an installed rebdyn finds its own), else in the source tree.
target_compile_definitions(rebdyn_app PRIVATE REBDYN_APP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(PROGRAMS plot_run.py plot_spectrum.py plot_compare.py plot_traction_fit.py plot_sweep.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rebdyn)
