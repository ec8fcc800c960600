# libFuzzer targets for every loader of outside files (built with clang and -DMORPHPLAN_FUZZ=ON,
# see scripts/fuzz.sh), plus a regular test that replays every kept crash input.
set(_targets scene_yaml pipeline_yaml robot_model octree_file plan_json)

if(MORPHPLAN_FUZZ)
  foreach(_t ${_targets})
    add_executable(fuzz_${_t} fuzz_${_t}.cpp fuzz_support.cpp)
    # Only the pipeline loader lives outside core; the rest link core alone (faster to build).
    if(_t STREQUAL "pipeline_yaml")
      target_link_libraries(fuzz_${_t} PRIVATE morphplan_pipeline morphplan_warnings)
    else()
      target_link_libraries(fuzz_${_t} PRIVATE morphplan_core morphplan_warnings)
    endif()
    target_include_directories(fuzz_${_t} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The replay test links the same entry points into a plain driver, so kept crash inputs stay
# regression tests in every build.
add_executable(test_fuzz_regressions replay_main.cpp fuzz_support.cpp
  fuzz_scene_yaml.cpp fuzz_pipeline_yaml.cpp fuzz_robot_model.cpp fuzz_octree_file.cpp fuzz_plan_json.cpp)
target_compile_definitions(test_fuzz_regressions PRIVATE MORPHPLAN_FUZZ_REPLAY=1)
target_link_libraries(test_fuzz_regressions PRIVATE morphplan_pipeline GTest::gtest morphplan_warnings)
target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(test_fuzz_regressions DISCOVERY_MODE PRE_TEST PROPERTIES LABELS fuzz)
