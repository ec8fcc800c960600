# The test factory: scenes, the robot, planning problems and pipelines shared by the test
# areas (one small static library, no tests of its own). Presets and the robot are built once
# per test process.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(morphplan_test_factory STATIC ${_sources})
target_link_libraries(morphplan_test_factory PUBLIC morphplan_pipeline PRIVATE morphplan_warnings)
target_include_directories(morphplan_test_factory PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(morphplan_test_factory PRIVATE MORPHPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
