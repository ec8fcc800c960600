# Plugin API (plugins/api/): the three interfaces, PlanningProblem, the registry and the C entry
# point: everything a third-party plugin builds against, nothing else.
file(GLOB _api_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
morphplan_add_library(morphplan_plugin_api
  SOURCES ${_api_sources}
  PUBLIC_DEPS morphplan_collision ${CMAKE_DL_LIBS})

# The built-in implementations, one library per family.
add_subdirectory(frontends)
add_subdirectory(optimizers)
add_subdirectory(controllers)
