# One test executable per folder under tests/ (one folder per area, one file per concept).
# A folder with its own CMakeLists.txt (e.g. the install-consumer test) is added as is.
find_package(GTest REQUIRED)
# Tests read shipped configs and fixtures from the source tree.
add_compile_definitions(MORPHPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)

file(GLOB _children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_area ${_children})
  set(_dir ${CMAKE_CURRENT_SOURCE_DIR}/${_area})
  if(NOT IS_DIRECTORY ${_dir})
    continue()
  endif()
  if(EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_area})
    continue()
  endif()
  file(GLOB _tests CONFIGURE_DEPENDS ${_dir}/*.cpp)
  if(NOT _tests)
    continue()
  endif()
  # An area may name the libraries it needs in libraries.txt (one target per line), so it can
  # link before unrelated parts of the tree are complete; by default it links everything.
  set(_libs morphplan_bench morphplan_pipeline morphplan_test_factory)
  set(_needs_cli ON)
  if(EXISTS ${_dir}/libraries.txt)
    file(STRINGS ${_dir}/libraries.txt _libs)
    set(_needs_cli OFF)
  endif()
  add_executable(test_${_area} ${_tests})
  target_link_libraries(test_${_area} PRIVATE ${_libs} GTest::gtest GTest::gmock GTest::gtest_main morphplan_warnings)
  target_include_directories(test_${_area} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_${_area} PRIVATE
    MORPHPLAN_CLI_PATH="$<TARGET_FILE:morphplan_cli>"
    MORPHPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(_needs_cli)
    add_dependencies(test_${_area} morphplan_cli)
  endif()
  gtest_discover_tests(test_${_area} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS ${_area})
endforeach()
