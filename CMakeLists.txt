cmake_minimum_required(VERSION 3.25)
project(crashsweep VERSION 0.1.0 LANGUAGES C CXX)

# one build for the libraries, the services and the tests; every dependency from the system
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CRASHSWEEP_WERROR "Treat compiler warnings as errors" OFF)
option(CRASHSWEEP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CRASHSWEEP_FUZZ "Build the libFuzzer targets (clang; with CRASHSWEEP_SANITIZE)" OFF)
option(CRASHSWEEP_BUILD_TESTS "Build unit and integration tests" ON)
option(CRASHSWEEP_BUILD_BENCH "Build benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CrashsweepWarnings)

# the build tree has the installed layout: every program in bin/, the data in share/crashsweep/
# (staged from the source tree at build time), so a program finds its files from its own
# location the same way in a build and in an install, and never in the source tree
include(GNUInstallDirs)
set(CRASHSWEEP_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/crashsweep)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
find_package(CycloneDDS 0.10 REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# header-only: Sobol sequences and normal quantiles for the designs of experiments
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(SQLite3 REQUIRED)
# HMAC-SHA256 of the samples of a pool with a secret (libcrypto)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)

# the libraries that compute a case: their sources are part of the model version
set(CRASHSWEEP_MODEL_SOURCE_DIRS common/runner common/sim common/planar common/criteria common/datafile)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)
# the data staged into the build tree, and what `cmake --install` and the Debian package hold
include(CrashsweepInstall)

if(CRASHSWEEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
