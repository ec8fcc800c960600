# The floor check on the real tree, and on scratch trees that prove it can fail.
add_test(NAME floors.repository
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_floors.cmake)
add_test(NAME floors.check_catches_wrong_way_includes
  COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/cmake/check_floors.cmake
  -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch -P ${CMAKE_CURRENT_SOURCE_DIR}/test_check_floors.cmake)
set_tests_properties(floors.repository floors.check_catches_wrong_way_includes PROPERTIES LABELS floors)
