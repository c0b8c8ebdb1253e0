cmake_minimum_required(VERSION 3.20)
project(hopperflow VERSION 0.1.0 LANGUAGES C CXX)

# Release unless the caller asks otherwise: DEM runs are useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Off by default: GCC 12.2 with -march=native (znver3 here) miscompiles a plain
# struct copy of four doubles in the SLP vectoriser (a contact law copied into
# the wall law came out as {1e5, 1e5, 1e5, 1e5}; tests/validate_settings_copy_test
# catches it), and a generic build runs on any x86-64 machine.
option(HOPPERFLOW_NATIVE "Tune for this machine's CPU (-march=native; see the GCC 12 note above)" OFF)
option(HOPPERFLOW_TESTS "Build the GoogleTest suite" ON)
option(HOPPERFLOW_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh)" OFF)

find_package(PkgConfig REQUIRED)
# Debian ships a float and a double Bullet behind the same headers; only the
# pkg-config module bullet-float64 pairs BT_USE_DOUBLE_PRECISION with the
# -float64 libraries (the shipped BulletConfig-float64.cmake names a library
# Debian does not have).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

# Version for provenance: every output records hf::version(), so it must name the
# code that was built, not the commit of the last configure. The target below runs
# git describe at every build; the script rewrites version.cpp only when the
# version changes, so an unchanged version rebuilds nothing. Also run once now so
# the file exists for the compile database before the first build.
set(HOPPERFLOW_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/version.cpp)
set(HOPPERFLOW_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION}
  -DTEMPLATE=${CMAKE_SOURCE_DIR}/src/core/version.cpp.in -DOUTPUT=${HOPPERFLOW_VERSION_CPP}
  -P ${CMAKE_SOURCE_DIR}/cmake/GenerateVersion.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${HOPPERFLOW_VERSION_ARGS} COMMAND_ERROR_IS_FATAL ANY)
add_custom_target(hopperflow_version ALL
  COMMAND ${CMAKE_COMMAND} ${HOPPERFLOW_VERSION_ARGS}
  BYPRODUCTS ${HOPPERFLOW_VERSION_CPP}
  COMMENT "git describe for hf::version()"
  VERBATIM)

add_library(hopperflow_warnings INTERFACE)
# -Wno-psabi: the law's four-lane template passes 32-byte vectors by value; it is
# always inlined into the AVX2 pair loop, so the ABI note GCC gives for it does not apply.
target_compile_options(hopperflow_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter
  -Wno-psabi)
if(HOPPERFLOW_NATIVE)
  target_compile_options(hopperflow_warnings INTERFACE -march=native)
endif()

# Library: every stage under src/ except the command line, so tests link the same code.
file(GLOB_RECURSE HOPPERFLOW_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/core/*.cpp ${CMAKE_SOURCE_DIR}/src/broadphase/*.cpp
  ${CMAKE_SOURCE_DIR}/src/contact/*.cpp ${CMAKE_SOURCE_DIR}/src/walls/*.cpp
  ${CMAKE_SOURCE_DIR}/src/integrate/*.cpp ${CMAKE_SOURCE_DIR}/src/sim/*.cpp
  ${CMAKE_SOURCE_DIR}/src/io/*.cpp ${CMAKE_SOURCE_DIR}/src/validate/*.cpp
  ${CMAKE_SOURCE_DIR}/src/sweep/*.cpp
  ${CMAKE_SOURCE_DIR}/src/bench/*.cpp)
add_library(hopperflow_lib STATIC ${HOPPERFLOW_LIB_SOURCES} ${HOPPERFLOW_VERSION_CPP})
add_dependencies(hopperflow_lib hopperflow_version)
target_include_directories(hopperflow_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${HDF5_INCLUDE_DIRS})
target_link_libraries(hopperflow_lib PUBLIC PkgConfig::BULLET Eigen3::Eigen OpenMP::OpenMP_CXX
  ${HDF5_C_LIBRARIES} Boost::program_options hopperflow_warnings)
# sqrt without errno: a pure instruction, which the lanes of the law need to stay in one register.
# No fused multiply-adds, whatever -march says: the one-lane law must round as the four lanes do (lanes.hpp).
target_compile_options(hopperflow_lib PRIVATE -fno-math-errno -ffp-contract=off)
target_compile_definitions(hopperflow_lib PUBLIC ${HDF5_DEFINITIONS}
  HOPPERFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(analysis)

file(GLOB HOPPERFLOW_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
add_executable(hopperflow ${HOPPERFLOW_APP_SOURCES})
target_link_libraries(hopperflow PRIVATE hopperflow_lib hopperflow_analysis)

if(HOPPERFLOW_FUZZ)
  add_subdirectory(fuzz)
endif()

if(HOPPERFLOW_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
