# Lubricant properties, EHL film thickness and traction laws (docs/physics.md §4–5).
# Boost.Math (header-only, Debian libboost-dev) provides the TOMS 748 root finder used by
# traction_curve.cc.
rebdyn_library(lubrication
  SOURCES lubricant.cc traction_curve.cc traction_parameters.cc
  DEPS rebdyn::base rebdyn::contact Boost::headers)
