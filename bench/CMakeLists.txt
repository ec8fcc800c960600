# Whole-job benchmark runners behind `morphplan bench ...` (one file per benchmark).
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
morphplan_add_library(morphplan_bench SOURCES ${_sources}
  PUBLIC_DEPS morphplan_pipeline)

# Google Benchmark kernels: one executable, one file per concept.
if(MORPHPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB _kernels CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp)
  if(_kernels)
    add_executable(morphplan_kernels ${_kernels})
    morphplan_source_dir_define(morphplan_kernels)
    target_link_libraries(morphplan_kernels PRIVATE morphplan_pipeline morphplan_bench
      benchmark::benchmark benchmark::benchmark_main morphplan_warnings)
  endif()
endif()
