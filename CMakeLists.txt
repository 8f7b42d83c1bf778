cmake_minimum_required(VERSION 3.18)
project(knotspan VERSION 0.13.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries are also linked into the Python extension (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(KNOTSPAN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(KNOTSPAN_BUILD_TESTS "Build the test suite" ON)
option(KNOTSPAN_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; instruments everything)" OFF)
# Off under the sanitizers: an ASan-instrumented extension cannot be loaded into an uninstrumented python3.
if(KNOTSPAN_SANITIZE OR KNOTSPAN_FUZZ)
  set(_py_default OFF)
else()
  set(_py_default ON)
endif()
option(KNOTSPAN_PYTHON "Build the Python module (python/, needs pybind11-dev and python3-dev)" ${_py_default})

add_compile_options(-Wall -Wextra)
if(KNOTSPAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(KNOTSPAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KNOTSPAN_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation everywhere, libFuzzer's main() only in the fuzz executables (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian ships the C and C++ builds side by side; the C++ API (nlopt.hpp) needs nlopt_cxx.
find_package(NLopt REQUIRED CONFIG NAMES NLopt PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)  # mesh obstacles (libassimp-dev)
find_package(octomap REQUIRED)  # occupancy-map obstacles (liboctomap-dev; Debian's FCL is built with it)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(mujoco 2.2 REQUIRED)
# IPOPT (coinor-libipopt-dev ships a pkg-config file only): the sqp's restoration, planner/solve/ipopt_feasibility.hpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Debian's mujocoConfig lists the qhull include folder; drop it so a machine without libqhull-dev still configures.
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _mj_inc EXCLUDE REGEX "libqhull")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc}")
find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

include(GNUInstallDirs)  # before the subdirectories: apps/ installs into CMAKE_INSTALL_BINDIR
include(cmake/report_pages.cmake)  # before sim/: the report pages' scripts it compiles in
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(apps)
add_subdirectory(tools)
if(KNOTSPAN_FUZZ)
  add_subdirectory(fuzz)
endif()

# Install: libraries, headers (include/knotspan/*.hpp and what they include), the CMake package, the programs,
# and the shipped robots and scenes under share/knotspan, where the installed programs look for them.
include(CMakePackageConfigHelpers)
set(KNOTSPAN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/knotspan)
set(KNOTSPAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/knotspan)
# Include paths of an installed target: <prefix>/include for "knotspan/plan.hpp", <prefix>/include/knotspan for
# the internal headers those include ("planner/solve/planner.hpp").
install(TARGETS knotspan_planner knotspan_sim EXPORT knotspanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${CMAKE_INSTALL_INCLUDEDIR}/knotspan)
# Headers: the public include/knotspan/*.hpp (one per concept a user touches) and only the internal headers
# they need (cmake/install_public_headers.cmake computes that closure when installing).
install(CODE "
  set(KNOTSPAN_CXX \"${CMAKE_CXX_COMPILER}\")
  set(KNOTSPAN_SOURCE_DIR \"${PROJECT_SOURCE_DIR}\")
  set(KNOTSPAN_HEADER_DESTINATION \"${CMAKE_INSTALL_INCLUDEDIR}/knotspan\")
  include(\"${PROJECT_SOURCE_DIR}/cmake/install_public_headers.cmake\")")
install(EXPORT knotspanTargets NAMESPACE knotspan:: DESTINATION ${KNOTSPAN_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/knotspanConfig.cmake.in ${PROJECT_BINARY_DIR}/knotspanConfig.cmake
  INSTALL_DESTINATION ${KNOTSPAN_INSTALL_CMAKEDIR} PATH_VARS KNOTSPAN_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/knotspanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/knotspanConfig.cmake ${PROJECT_BINARY_DIR}/knotspanConfigVersion.cmake
  DESTINATION ${KNOTSPAN_INSTALL_CMAKEDIR})
install(DIRECTORY models scenes DESTINATION ${KNOTSPAN_INSTALL_DATADIR})

if(KNOTSPAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# After enable_testing(): python/ registers its pytest suite with ctest.
if(KNOTSPAN_PYTHON)
  add_subdirectory(python)
endif()
