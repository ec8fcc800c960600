# test_control links Ipopt for the NMPC reference check, so it needs its own target definition
# (otherwise the same as tests/CMakeLists.txt's default).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT_PC QUIET ipopt)
find_path(MORPHPLAN_IPOPT_INC IpIpoptApplication.hpp HINTS ${IPOPT_PC_INCLUDE_DIRS} PATH_SUFFIXES coin coin-or REQUIRED)
find_library(MORPHPLAN_IPOPT_LIB ipopt HINTS ${IPOPT_PC_LIBRARY_DIRS} REQUIRED)

file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_control ${_tests})
target_link_libraries(test_control PRIVATE morphplan_bench morphplan_pipeline morphplan_test_factory ${MORPHPLAN_IPOPT_LIB}
  GTest::gtest GTest::gmock GTest::gtest_main morphplan_warnings)
target_include_directories(test_control PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(test_control SYSTEM PRIVATE ${MORPHPLAN_IPOPT_INC})
target_compile_definitions(test_control PRIVATE HAVE_CSTDDEF
  MORPHPLAN_CLI_PATH="$<TARGET_FILE:morphplan_cli>"
  MORPHPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_control morphplan_cli)
gtest_discover_tests(test_control DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS control)
