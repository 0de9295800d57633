cmake_minimum_required(VERSION 3.22)
project(rebdyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REBDYN_WERROR "Treat warnings as errors (CI builds)" OFF)
option(REBDYN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REBDYN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(REBDYN_BUILD_PYTHON "Build the Python module rebdyn (pybind11, python/)" ON)
# scripts/sanitize-and-fuzz.sh (CI, after the README's test command): one clang build with both.
option(REBDYN_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(REBDYN_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; implies REBDYN_SANITIZE)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Dependencies: Debian packages only (README lists them).
find_package(SUNDIALS 6 REQUIRED COMPONENTS ida idas kinsol cvode arkode nvecserial
             sunmatrixsparse sunmatrixdense sunlinsolklu sunlinsoldense)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(Boost 1.74 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# Open MPI (Debian): `mpirun -n N rebdyn sweep`; only src/sweep links it.
find_package(MPI REQUIRED COMPONENTS C)

include(RebdynTargets)

# Every UBSan report aborts (-fno-sanitize-recover), so that a report fails the test or the fuzz
# run like a crash; ASan's leak check is on by default. With REBDYN_FUZZ every object gets
# libFuzzer's coverage instrumentation (fuzzer-no-link; harmless in the unit tests, whose
# sanitizer runtime provides the callbacks), so that one build serves the tests and the harnesses.
if(REBDYN_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "REBDYN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14 "
                      "-DCMAKE_C_COMPILER=clang-14")
endif()
if(REBDYN_SANITIZE OR REBDYN_FUZZ)
  set(REBDYN_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                             -fno-omit-frame-pointer)
  add_compile_options(${REBDYN_SANITIZER_FLAGS})
  add_link_options(${REBDYN_SANITIZER_FLAGS})
endif()
if(REBDYN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The Python module links the static libraries into a shared object: position-independent code.
if(REBDYN_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(src)

# find_package(rebdyn): the exported library targets (cmake/RebdynTargets.cmake installs each)
# and the package's config and version files (README "Install and use as a library").
include(CMakePackageConfigHelpers)
set(REBDYN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rebdyn)
set(REBDYN_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/rebdyn)
install(EXPORT rebdynTargets NAMESPACE rebdyn:: DESTINATION ${REBDYN_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/rebdynConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rebdynConfig.cmake
  INSTALL_DESTINATION ${REBDYN_INSTALL_CMAKEDIR}
  PATH_VARS REBDYN_INSTALL_DATA_DIR CMAKE_INSTALL_BINDIR)
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rebdynConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rebdynConfig.cmake ${PROJECT_BINARY_DIR}/rebdynConfigVersion.cmake
        DESTINATION ${REBDYN_INSTALL_CMAKEDIR})

if(REBDYN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

add_subdirectory(studies/dae_vs_ode)

if(REBDYN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(studies/benchmarks)
endif()

if(REBDYN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
