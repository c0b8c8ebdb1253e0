# libFuzzer targets of the readers of outside input (docs/RELIABILITY.md "Fuzzing"); scripts/fuzz.sh
# configures this with clang in build-fuzz/ and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HOPPERFLOW_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang, as scripts/fuzz.sh does")
endif()

# Only the sources the readers need, not hopperflow_lib: the sanitizer build of the whole
# simulator would take most of the fuzz test's minutes on two cores. A static library, so a
# target pulls in just the objects it references.
set(HOPPERFLOW_FUZZ_CODE
  ${CMAKE_SOURCE_DIR}/src/core/config.cpp ${CMAKE_SOURCE_DIR}/src/core/config_schema.cpp
  ${CMAKE_SOURCE_DIR}/src/core/log.cpp ${CMAKE_SOURCE_DIR}/src/core/particles.cpp
  ${CMAKE_SOURCE_DIR}/src/io/grain_csv.cpp
  ${CMAKE_SOURCE_DIR}/src/walls/mesh_loader.cpp
  ${CMAKE_SOURCE_DIR}/src/sweep/sweep_plan.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/run_file.cpp ${CMAKE_SOURCE_DIR}/analysis/src/hdf5_util.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/eulerian_record.cpp ${CMAKE_SOURCE_DIR}/analysis/src/eulerian_points.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/eulerian_pass.cpp ${CMAKE_SOURCE_DIR}/analysis/src/sampling_settings.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/sampling_grid.cpp ${CMAKE_SOURCE_DIR}/analysis/src/hopper_geometry.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/eulerian_sampler.cpp ${CMAKE_SOURCE_DIR}/analysis/src/neighbour_search.cpp
  ${CMAKE_SOURCE_DIR}/analysis/src/solid_fraction_kernel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_input.cpp)

# UB stops the run like a crash (-fno-sanitize-recover), so the fuzzer keeps the input.
set(HOPPERFLOW_FUZZ_SANITIZE address,undefined)
add_library(hopperflow_fuzz_code STATIC ${HOPPERFLOW_FUZZ_CODE})
target_include_directories(hopperflow_fuzz_code PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/analysis/src
  ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(hopperflow_fuzz_code PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES}
  Boost::program_options)
target_compile_definitions(hopperflow_fuzz_code PUBLIC ${HDF5_DEFINITIONS} HOPPERFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(hopperflow_fuzz_code PUBLIC -g -fsanitize=fuzzer-no-link,${HOPPERFLOW_FUZZ_SANITIZE}
  -fno-sanitize-recover=undefined -Wno-pass-failed)  # clang keeps eulerian_sampler's omp simd loops scalar under ASan: speed only
target_link_options(hopperflow_fuzz_code PUBLIC -fsanitize=fuzzer,${HOPPERFLOW_FUZZ_SANITIZE})

add_custom_target(hopperflow_fuzz)
function(hopperflow_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hopperflow_fuzz_code)
  add_dependencies(hopperflow_fuzz ${name})
endfunction()
hopperflow_fuzz_target(config_fuzz config_fuzz.cpp)
hopperflow_fuzz_target(grain_csv_fuzz grain_csv_fuzz.cpp)
hopperflow_fuzz_target(mesh_obj_fuzz mesh_fuzz.cpp)
target_compile_definitions(mesh_obj_fuzz PRIVATE HOPPERFLOW_FUZZ_MESH_EXT=".obj")
hopperflow_fuzz_target(mesh_stl_fuzz mesh_fuzz.cpp)
target_compile_definitions(mesh_stl_fuzz PRIVATE HOPPERFLOW_FUZZ_MESH_EXT=".stl")
hopperflow_fuzz_target(sweep_plan_fuzz sweep_plan_fuzz.cpp)
hopperflow_fuzz_target(run_file_fuzz run_file_fuzz.cpp)
