file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
morphplan_add_library(morphplan_state_spaces SOURCES ${_sources}
  PUBLIC_DEPS morphplan_collision morphplan_dep::ompl)
