file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
morphplan_add_library(morphplan_core SOURCES ${_sources}
  PUBLIC_DEPS Eigen3::Eigen yaml-cpp morphplan_dep::octomap nlohmann_json::nlohmann_json
  PRIVATE_DEPS morphplan_dep::urdfdom morphplan_dep::xxhash)
