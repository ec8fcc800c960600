# The pipeline floor: pipeline loading, planning queries, the plan pipeline (front-end ->
# optimizer -> verification -> metrics), built-in registration and the closed-loop driver.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
morphplan_add_library(morphplan_pipeline SOURCES ${_sources}
  PUBLIC_DEPS morphplan_frontends morphplan_optimizers morphplan_controllers morphplan_sim)
