cmake_minimum_required(VERSION 3.16)
project(morphplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MORPHPLAN_BUILD_TESTS "Build the test suite" ON)
option(MORPHPLAN_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(MORPHPLAN_WERROR "Treat warnings as errors (on for developers; -DMORPHPLAN_WERROR=OFF for a newer compiler)" ON)
set(MORPHPLAN_SANITIZE "" CACHE STRING "Comma-separated sanitizers, e.g. address,undefined")
option(MORPHPLAN_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# The ROS 1 interface (ros/, docs/ROS.md): on by default when Debian's ROS packages are found.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(MORPHPLAN_ROS QUIET IMPORTED_TARGET roscpp tf2_ros console_bridge)
endif()
find_library(MORPHPLAN_ROSBAG_LIB rosbag)  # Debian's rosbag.pc needs a pluginlib.pc it lacks
if(NOT MORPHPLAN_ROSBAG_LIB)
  set(MORPHPLAN_ROS_FOUND OFF)
endif()
option(MORPHPLAN_BUILD_ROS "Build the ROS 1 nodes and export --rosbag (ros/)" ${MORPHPLAN_ROS_FOUND})
if(MORPHPLAN_BUILD_ROS AND NOT MORPHPLAN_ROS_FOUND)
  message(FATAL_ERROR "MORPHPLAN_BUILD_ROS is on but roscpp, rosbag or tf2_ros was not found (scripts/setup.sh installs them)")
endif()
if(MORPHPLAN_BUILD_ROS)
  message(STATUS "morphplan: ROS 1 interface on (ros/, Debian's roscpp ${MORPHPLAN_ROS_roscpp_VERSION})")
elseif(MORPHPLAN_ROS_FOUND)
  message(STATUS "morphplan: ROS 1 interface off (-DMORPHPLAN_BUILD_ROS=OFF)")
else()
  message(STATUS "morphplan: ROS 1 interface off (roscpp, tf2_ros or rosbag not found)")
endif()

find_program(MORPHPLAN_CCACHE ccache)
if(MORPHPLAN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MORPHPLAN_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(morphplanDependencies)

# Warnings apply to our own targets only; third-party headers come in as SYSTEM.
add_library(morphplan_warnings INTERFACE)
target_compile_options(morphplan_warnings INTERFACE -Wall -Wextra -Wshadow $<$<BOOL:${MORPHPLAN_WERROR}>:-Werror>)
if(MORPHPLAN_SANITIZE)
  string(REPLACE "," ";" _sanitizers "${MORPHPLAN_SANITIZE}")
  foreach(_s ${_sanitizers})
    add_compile_options(-fsanitize=${_s})
    add_link_options(-fsanitize=${_s})
  endforeach()
  add_compile_options(-fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fno-sanitize-recover=all)
endif()

if(MORPHPLAN_FUZZ)
  # Coverage instrumentation for libFuzzer in every library; the fuzz targets link the driver.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Build-tree programs find shipped configs through MORPHPLAN_SOURCE_DIR; installed ones use the
# share dir. The define goes only on the sources that use it: on every command line it would make
# each checkout's objects differ, and ccache (CCACHE_BASEDIR) could not share them between worktrees.
function(morphplan_source_dir_define target)
  get_target_property(_srcs ${target} SOURCES)
  foreach(_src ${_srcs})
    if(NOT IS_ABSOLUTE "${_src}")
      get_target_property(_dir ${target} SOURCE_DIR)
      set(_src "${_dir}/${_src}")
    endif()
    file(STRINGS "${_src}" _uses REGEX "MORPHPLAN_SOURCE_DIR" LIMIT_COUNT 1)
    if(_uses)
      set_property(SOURCE "${_src}" APPEND PROPERTY COMPILE_DEFINITIONS
        MORPHPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    endif()
  endforeach()
endfunction()

# Helper so every library folder declares itself the same way.
# Sources are globbed per folder so parallel work on one library never edits the same list.
function(morphplan_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
  endif()
  add_library(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
  add_library(morphplan::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/morphplan>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:morphplan_warnings>)
  target_compile_definitions(${name} PRIVATE MORPHPLAN_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/morphplan/configs")
  morphplan_source_dir_define(${name})
  set_property(GLOBAL APPEND PROPERTY MORPHPLAN_LIBRARIES ${name})
endfunction()

add_subdirectory(core)
add_subdirectory(collision)
add_subdirectory(state_spaces)
add_subdirectory(sim)
add_subdirectory(plugins)
add_subdirectory(pipeline)
add_subdirectory(bench)
add_subdirectory(app)
if(MORPHPLAN_BUILD_ROS)
  add_subdirectory(ros)
endif()
add_subdirectory(python)

# Every build fails on a wrong-way include (cmake/check_floors.cmake, docs/DEVELOPING.md).
add_custom_target(morphplan_check_floors ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_floors.cmake
  COMMENT "Checking that no include points up a floor" VERBATIM)

if(MORPHPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install and export, so other CMake projects can find_package(morphplan).
get_property(_libs GLOBAL PROPERTY MORPHPLAN_LIBRARIES)
add_library(morphplan_all INTERFACE)
add_library(morphplan::morphplan ALIAS morphplan_all)
set_target_properties(morphplan_all PROPERTIES EXPORT_NAME morphplan)
target_link_libraries(morphplan_all INTERFACE ${_libs})
install(TARGETS ${_libs} morphplan_all EXPORT morphplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS morphplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(_dir core collision state_spaces sim plugins pipeline)
  install(DIRECTORY ${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/morphplan/${_dir} FILES_MATCHING PATTERN "*.h")
endforeach()
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/morphplan/configs)
install(DIRECTORY viewer/dist/ DESTINATION ${CMAKE_INSTALL_DATADIR}/morphplan/viewer OPTIONAL)
install(EXPORT morphplanTargets NAMESPACE morphplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/morphplan)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/morphplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/morphplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/morphplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/morphplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/morphplanConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/morphplanConfigVersion.cmake
  cmake/morphplanDependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/morphplan)
