# libFuzzer targets of the readers of outside input (docs/RELIABILITY.md "Fuzzing"); scripts/fuzz.sh
# configures this with clang in build-fuzz/ and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HOPPERFLOW_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang, as scripts/fuzz.sh does")
endif()

# UB stops the run like a crash (-fno-sanitize-recover), so the fuzzer keeps the input.
set(HOPPERFLOW_FUZZ_SANITIZE address,undefined)
add_library(hopperflow_fuzz_flags INTERFACE)
target_compile_options(hopperflow_fuzz_flags INTERFACE -g -fsanitize=fuzzer-no-link,${HOPPERFLOW_FUZZ_SANITIZE}
  -fno-sanitize-recover=undefined)
target_link_options(hopperflow_fuzz_flags INTERFACE -fsanitize=fuzzer,${HOPPERFLOW_FUZZ_SANITIZE})
target_compile_definitions(hopperflow_fuzz_flags INTERFACE HOPPERFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Only the sources the readers need, not hopperflow_lib: the sanitizer build of the whole
# simulator would take most of the fuzz test's minutes on two cores. The text and mesh readers
# apart from the analysis, which the suite's short fuzz run does not build (tests/CMakeLists.txt).
# Static libraries, so a target pulls in just the objects it references.
add_library(hopperflow_fuzz_text STATIC
  ${CMAKE_SOURCE_DIR}/src/core/config.cpp ${CMAKE_SOURCE_DIR}/src/core/config_schema.cpp
  ${CMAKE_SOURCE_DIR}/src/core/ini_lines.cpp
  ${CMAKE_SOURCE_DIR}/src/core/log.cpp ${CMAKE_SOURCE_DIR}/src/core/particles.cpp
  ${CMAKE_SOURCE_DIR}/src/io/grain_csv.cpp ${CMAKE_SOURCE_DIR}/src/walls/mesh_loader.cpp
  ${CMAKE_SOURCE_DIR}/src/sweep/sweep_plan.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_input.cpp)
target_include_directories(hopperflow_fuzz_text PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hopperflow_fuzz_text PUBLIC hopperflow_fuzz_flags Eigen3::Eigen Boost::program_options)

add_library(hopperflow_fuzz_analysis STATIC
  ${CMAKE_SOURCE_DIR}/analysis/src/run_file.cpp ${CMAKE_SOURCE_DIR}/analysis/src/hdf5_util.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/eulerian_record.cpp ${CMAKE_SOURCE_DIR}/analysis/src/eulerian_points.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/eulerian_pass.cpp ${CMAKE_SOURCE_DIR}/analysis/src/sampling_settings.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/sampling_grid.cpp ${CMAKE_SOURCE_DIR}/analysis/src/hopper_geometry.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/eulerian_sampler.cpp ${CMAKE_SOURCE_DIR}/analysis/src/neighbour_search.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/solid_fraction_kernel.cpp ${CMAKE_SOURCE_DIR}/src/io/h5.cpp)
target_include_directories(hopperflow_fuzz_analysis PUBLIC ${CMAKE_SOURCE_DIR}/analysis/src ${HDF5_INCLUDE_DIRS})
target_link_libraries(hopperflow_fuzz_analysis PUBLIC hopperflow_fuzz_text OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES})
target_compile_definitions(hopperflow_fuzz_analysis PUBLIC ${HDF5_DEFINITIONS})
# clang keeps eulerian_sampler's omp simd loops scalar under the sanitizers and says so: speed only.
target_compile_options(hopperflow_fuzz_analysis PRIVATE -Wno-pass-failed)

# The rest of the analysis, for run_contents (the whole analyze on well-formed files): every
# source but the command line, the simulator's in-situ sampler and the sweep tables.
file(GLOB HOPPERFLOW_FUZZ_ANALYZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/analysis/src/*.cpp)
get_target_property(HOPPERFLOW_FUZZ_ANALYSIS_SOURCES hopperflow_fuzz_analysis SOURCES)
list(REMOVE_ITEM HOPPERFLOW_FUZZ_ANALYZE_SOURCES ${HOPPERFLOW_FUZZ_ANALYSIS_SOURCES}
  ${CMAKE_SOURCE_DIR}/analysis/src/analyze_command.cpp ${CMAKE_SOURCE_DIR}/analysis/src/in_situ_sampler.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/json_read.cpp ${CMAKE_SOURCE_DIR}/analysis/src/sweep_results.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/study_table.cpp)
# The run's own writer of /eulerian, so that the target's records are the run's.
add_library(hopperflow_fuzz_analyze STATIC ${HOPPERFLOW_FUZZ_ANALYZE_SOURCES} ${HOPPERFLOW_VERSION_CPP}
  ${CMAKE_SOURCE_DIR}/src/io/series_group.cpp ${CMAKE_SOURCE_DIR}/src/io/config_attributes.cpp)
add_dependencies(hopperflow_fuzz_analyze hopperflow_version)
target_link_libraries(hopperflow_fuzz_analyze PUBLIC hopperflow_fuzz_analysis)
target_compile_options(hopperflow_fuzz_analyze PRIVATE -Wno-pass-failed)

add_custom_target(hopperflow_fuzz)
function(hopperflow_fuzz_target name source code)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${code})
  add_dependencies(hopperflow_fuzz ${name})
endfunction()
hopperflow_fuzz_target(config_fuzz config_fuzz.cpp hopperflow_fuzz_text)
hopperflow_fuzz_target(grain_csv_fuzz grain_csv_fuzz.cpp hopperflow_fuzz_text)
hopperflow_fuzz_target(mesh_obj_fuzz mesh_fuzz.cpp hopperflow_fuzz_text)
target_compile_definitions(mesh_obj_fuzz PRIVATE HOPPERFLOW_FUZZ_MESH_EXT=".obj")
hopperflow_fuzz_target(mesh_stl_fuzz mesh_fuzz.cpp hopperflow_fuzz_text)
target_compile_definitions(mesh_stl_fuzz PRIVATE HOPPERFLOW_FUZZ_MESH_EXT=".stl")
hopperflow_fuzz_target(sweep_plan_fuzz sweep_plan_fuzz.cpp hopperflow_fuzz_text)
hopperflow_fuzz_target(run_file_fuzz run_file_fuzz.cpp hopperflow_fuzz_analysis)
hopperflow_fuzz_target(run_contents_fuzz run_contents_fuzz.cpp hopperflow_fuzz_analyze)
