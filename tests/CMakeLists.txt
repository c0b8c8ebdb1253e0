find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, named after the physics or contract it checks,
# so a test binary builds and runs on its own.
file(GLOB HOPPERFLOW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${HOPPERFLOW_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hopperflow_lib hopperflow_analysis GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HOPPERFLOW_BINARY="$<TARGET_FILE:hopperflow>" HOPPERFLOW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(${name} hopperflow)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
