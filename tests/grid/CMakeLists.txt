# The registry-driven grids: plans (front-end x optimizer x scene preset x radius mode) and
# controllers (controller x reference x disturbance file). One ctest entry per suite rather than
# per case: the scenes, collision models and checkers are built once per process and shared by
# every case of a suite. Label `grid`, which scripts/test.sh's sanitizer stage does not select
# (minutes under ASan; the plugins themselves are covered there by the frontends, optimizer and
# control areas).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_grid ${_tests})
target_link_libraries(test_grid PRIVATE morphplan_test_factory morphplan_bench GTest::gtest GTest::gtest_main morphplan_warnings)
target_include_directories(test_grid PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME grid.plans COMMAND test_grid --gtest_filter=Registered/PlanGrid.*:PlanGridReferences.*
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
add_test(NAME grid.controllers COMMAND test_grid --gtest_filter=Registered/ControllerGrid.*:ControllerGridBounds.*
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(grid.plans grid.controllers PROPERTIES LABELS grid TIMEOUT 900)
