# The instationarity analysis: reads run.h5 only (DESIGN.md's output contract).
file(GLOB_RECURSE HOPPERFLOW_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hopperflow_analysis STATIC ${HOPPERFLOW_ANALYSIS_SOURCES})
target_include_directories(hopperflow_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hopperflow_analysis PUBLIC hopperflow_lib)

# Synthetic run.h5 writer for the analysis benchmark (docs/ANALYSIS.md "Speed") and figure trials.
add_executable(hopperflow_synthetic_run ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_synthetic_run.cpp)
target_link_libraries(hopperflow_synthetic_run PRIVATE hopperflow_analysis)

# One frame of a run.h5 as a packing file (sample.source), e.g. the demo's flowing start.
add_executable(hopperflow_frame_to_packing ${CMAKE_CURRENT_SOURCE_DIR}/tools/frame_to_packing.cpp)
target_link_libraries(hopperflow_frame_to_packing PRIVATE hopperflow_analysis)
