# The ROS tests (docs/ROS.md "Tests"): each script starts its own roscore on a free localhost
# port and stops it at the end. Clients use Debian's rospy, so they run under /usr/bin/python3,
# not whichever python3 is first on PATH.
if(NOT MORPHPLAN_BUILD_ROS)
  return()
endif()
find_program(MORPHPLAN_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(MORPHPLAN_ROSCORE roscore REQUIRED)
file(GLOB _scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_script ${_scripts})
  get_filename_component(_name ${_script} NAME_WE)
  add_test(NAME ros_${_name} COMMAND ${MORPHPLAN_DEBIAN_PYTHON} ${_script}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(ros_${_name} PROPERTIES LABELS ros TIMEOUT 240
    ENVIRONMENT "MORPHPLAN_CLI=$<TARGET_FILE:morphplan_cli>;MORPHPLAN_ROS_PACKAGE_DIR=${MORPHPLAN_ROS_PACKAGE_DIR};MORPHPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()

# The conversions themselves, without a roscore.
add_executable(test_ros ${CMAKE_CURRENT_SOURCE_DIR}/test_ros_messages.cpp)
target_link_libraries(test_ros PRIVATE morphplan_ros GTest::gtest GTest::gtest_main morphplan_warnings)
gtest_discover_tests(test_ros DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros)
