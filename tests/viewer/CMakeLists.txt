# Viewer tests: node drives `morphplan view` and (for the browser cases) Debian's headless
# Chromium through playwright-core from viewer/node_modules. A missing Chromium makes the
# browser cases exit 77, which ctest reports as skipped.
find_program(MORPHPLAN_NODE NAMES node nodejs)
if(NOT MORPHPLAN_NODE)
  message(STATUS "viewer tests: node not found; not added (apt-get install nodejs npm)")
  return()
endif()
# The moving-obstacle case compares the drawn shapes with the C++ motion model through this.
add_executable(viewer_obstacle_positions obstacle_positions.cpp)
target_include_directories(viewer_obstacle_positions PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(viewer_obstacle_positions PRIVATE morphplan_core morphplan_warnings)
# The bundle the pages inline is rebuilt first when viewer/src is newer (a ctest fixture).
add_test(NAME viewer_bundle COMMAND ${MORPHPLAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/bundle.mjs --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer_bundle PROPERTIES LABELS viewer FIXTURES_SETUP viewer_dist TIMEOUT 300)
foreach(_case bad_input browser geb079 fly moving)
  add_test(NAME viewer_${_case}
    COMMAND ${MORPHPLAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.mjs
      --cli $<TARGET_FILE:morphplan_cli> --repo ${PROJECT_SOURCE_DIR}
      --work ${CMAKE_CURRENT_BINARY_DIR}/${_case} --case ${_case}
      --oracle $<TARGET_FILE:viewer_obstacle_positions>
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(viewer_${_case} PROPERTIES SKIP_RETURN_CODE 77 LABELS viewer TIMEOUT 300
    FIXTURES_REQUIRED viewer_dist)
endforeach()
