find_package(GTest REQUIRED)
include(GoogleTest)

# The tests that submit to Slurm share one local cluster (scripts/slurm_local.sh), started once
# before them and stopped after them, in a folder and on ports of their own (a developer's
# cluster on the defaults is left alone). Where it cannot start, slurm_cluster_start fails
# with the reason and ctest does not run them: the run fails, nothing is skipped.
set(HOPPERFLOW_TEST_SLURM_DIR /tmp/hopperflow-slurm-ctest)
set(HOPPERFLOW_TEST_SLURM_ENV HOPPERFLOW_SLURM_DIR=${HOPPERFLOW_TEST_SLURM_DIR} HOPPERFLOW_SLURM_PORT=16827)
add_test(NAME slurm_cluster_start COMMAND ${CMAKE_SOURCE_DIR}/scripts/slurm_local.sh start)
add_test(NAME slurm_cluster_stop COMMAND ${CMAKE_SOURCE_DIR}/scripts/slurm_local.sh stop)
set_tests_properties(slurm_cluster_start PROPERTIES FIXTURES_SETUP slurm_cluster TIMEOUT 60
  ENVIRONMENT "${HOPPERFLOW_TEST_SLURM_ENV}")
set_tests_properties(slurm_cluster_stop PROPERTIES FIXTURES_CLEANUP slurm_cluster TIMEOUT 60
  ENVIRONMENT "${HOPPERFLOW_TEST_SLURM_ENV}")

# A disk that fills up, for run_full_disk_test (loaded into hopperflow with LD_PRELOAD).
add_library(hopperflow_full_disk_preload MODULE ${CMAKE_CURRENT_SOURCE_DIR}/preload/full_disk.c)
target_link_libraries(hopperflow_full_disk_preload PRIVATE ${CMAKE_DL_LIBS})

# One executable per test file, named after the physics or contract it checks,
# so a test binary builds and runs on its own.
file(GLOB HOPPERFLOW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${HOPPERFLOW_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hopperflow_lib hopperflow_analysis GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HOPPERFLOW_BINARY="$<TARGET_FILE:hopperflow>" HOPPERFLOW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(${name} hopperflow hopperflow_frame_to_packing)
  if(name STREQUAL "run_full_disk_test")
    target_compile_definitions(${name} PRIVATE HOPPERFLOW_FULL_DISK_PRELOAD="$<TARGET_FILE:hopperflow_full_disk_preload>")
    add_dependencies(${name} hopperflow_full_disk_preload)
  endif()
  if(name STREQUAL "progress_test")  # the progress line belongs to the executable, not the library
    target_sources(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src/app/progress.cpp)
  endif()
  if(name MATCHES "^slurm_")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED slurm_cluster
      RESOURCE_LOCK slurm_cluster ENVIRONMENT "SLURM_CONF=${HOPPERFLOW_TEST_SLURM_DIR}/slurm.conf")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endforeach()

# The kill campaign's short version (docs/RELIABILITY.md has the 20-kill table): three runs of a
# small hopper killed with SIGKILL at moments drawn from seed 1, each resumed to the same bits.
add_test(NAME KillCampaign.ThreeKillsEachResumedToTheSameBits
  COMMAND ${CMAKE_COMMAND} -E env HOPPERFLOW=$<TARGET_FILE:hopperflow> ${CMAKE_SOURCE_DIR}/scripts/kill_campaign.sh 3 1)
set_tests_properties(KillCampaign.ThreeKillsEachResumedToTheSameBits PROPERTIES TIMEOUT 300)

# The study's committed summaries put back as finished points (scripts/restore_study_points.sh)
# give the committed fit again (docs/STUDY.md "Across sessions").
add_test(NAME RestoreStudyPoints.CommittedSummariesGiveTheCommittedFitAndOverwriteNothing
  COMMAND ${CMAKE_SOURCE_DIR}/tests/restore_study_points_test.sh $<TARGET_FILE:hopperflow>)

# The fuzzers of fuzz/ for 10 s each, their clang build included (docs/RELIABILITY.md "Fuzzing"):
# a fresh clone runs every reader on its seeds and some thousands of mutations of them. Not
# run_file: Debian's HDF5 itself crashes on corrupt files within seconds, a finding outside this
# code that would fail the suite at random; nor run_contents, whose sanitizer build of the whole
# analysis would take minutes of the suite's ten. scripts/fuzz.sh runs both by hand.
add_test(NAME Fuzz.TextAndMeshReadersTenSecondsEachWithoutFinding
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh 10 config grain_csv mesh_obj mesh_stl sweep_plan)
set_tests_properties(Fuzz.TextAndMeshReadersTenSecondsEachWithoutFinding PROPERTIES TIMEOUT 600)
