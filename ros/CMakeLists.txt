# The ROS 1 interface (docs/ROS.md), built when MORPHPLAN_BUILD_ROS is on. Debian's ROS is not
# catkin-built: roscpp and tf2_ros ship pkg-config files (PkgConfig::MORPHPLAN_ROS, found at the
# top level) and messages are plain headers in /usr/include. rosbag is the exception: its .pc
# requires a pluginlib.pc that Debian's (ROS 2 style) pluginlib-dev does not ship, and its CMake
# config runs ament's Python, so it is put together by hand: the libraries, and the
# /usr/include/<pkg> folders its headers reach through pluginlib and class_loader.
find_library(MORPHPLAN_ROSBAG_STORAGE_LIB rosbag_storage REQUIRED)
find_library(MORPHPLAN_CLASS_LOADER_LIB class_loader REQUIRED)
set(_bag_includes "")
foreach(_header pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
    rcutils/allocator.h ament_index_cpp/get_package_prefix.hpp)
  get_filename_component(_pkg ${_header} DIRECTORY)
  find_path(MORPHPLAN_${_pkg}_INCLUDE ${_header} PATH_SUFFIXES ${_pkg} REQUIRED)
  list(APPEND _bag_includes ${MORPHPLAN_${_pkg}_INCLUDE})
endforeach()
add_library(morphplan_dep_rosbag INTERFACE)
target_include_directories(morphplan_dep_rosbag SYSTEM INTERFACE ${_bag_includes})
target_link_libraries(morphplan_dep_rosbag INTERFACE ${MORPHPLAN_ROSBAG_LIB} ${MORPHPLAN_ROSBAG_STORAGE_LIB}
  ${MORPHPLAN_CLASS_LOADER_LIB} PkgConfig::MORPHPLAN_ROS)

file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER _sources EXCLUDE REGEX "_main\\.cpp$")
add_library(morphplan_ros STATIC ${_sources})
target_include_directories(morphplan_ros PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphplan_ros PUBLIC morphplan_pipeline PkgConfig::MORPHPLAN_ROS morphplan_dep_rosbag PRIVATE morphplan_warnings)

# A ROS package in the build tree (package.xml, the node executables, launch/, rviz/, configs/)
# so that `ROS_PACKAGE_PATH=build/ros_package roslaunch morphplan <file>.launch` finds everything.
set(MORPHPLAN_ROS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/ros_package/morphplan CACHE INTERNAL "")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/package.xml.in ${MORPHPLAN_ROS_PACKAGE_DIR}/package.xml @ONLY)
foreach(_link launch rviz)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${_link} ${MORPHPLAN_ROS_PACKAGE_DIR}/${_link} SYMBOLIC)
endforeach()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/configs ${MORPHPLAN_ROS_PACKAGE_DIR}/configs SYMBOLIC)

foreach(_node planner sim)
  add_executable(morphplan_${_node}_node ${CMAKE_CURRENT_SOURCE_DIR}/${_node}_node_main.cpp)
  target_link_libraries(morphplan_${_node}_node PRIVATE morphplan_ros morphplan_warnings)
  set_target_properties(morphplan_${_node}_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${MORPHPLAN_ROS_PACKAGE_DIR})
endforeach()

# The bag writer behind `morphplan export --rosbag`, next to the morphplan binary.
add_executable(morphplan_ros_export ${CMAKE_CURRENT_SOURCE_DIR}/bag_export_main.cpp)
target_link_libraries(morphplan_ros_export PRIVATE morphplan_ros morphplan_warnings)
set_target_properties(morphplan_ros_export PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Only the export command needs to know (on every CLI source it would rebuild them all).
set_property(SOURCE ${PROJECT_SOURCE_DIR}/app/commands/export.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/app
  APPEND PROPERTY COMPILE_DEFINITIONS MORPHPLAN_WITH_ROS)

install(TARGETS morphplan_ros_export RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS morphplan_planner_node morphplan_sim_node RUNTIME DESTINATION ${CMAKE_INSTALL_DATADIR}/morphplan/ros/morphplan)
install(FILES ${MORPHPLAN_ROS_PACKAGE_DIR}/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/morphplan/ros/morphplan)
install(DIRECTORY launch rviz DESTINATION ${CMAKE_INSTALL_DATADIR}/morphplan/ros/morphplan)
