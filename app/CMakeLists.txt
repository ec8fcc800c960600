find_package(CLI11 REQUIRED)
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(morphplan_cli ${_sources})
set_target_properties(morphplan_cli PROPERTIES OUTPUT_NAME morphplan ENABLE_EXPORTS ON
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(morphplan_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(morphplan_cli PRIVATE morphplan_bench morphplan_pipeline CLI11::CLI11 morphplan_warnings)
morphplan_source_dir_define(morphplan_cli)
