# Finds every third-party package and gives each one an imported target, because several
# Debian packages (OMPL, OctoMap, dynamicEDT3D, urdfdom) only export variables.
# Shipped with the install so find_package(morphplan) sees the same targets.
include_guard(GLOBAL)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fcl REQUIRED)
find_package(ccd QUIET)
find_package(octomap REQUIRED)
find_package(dynamicEDT3D REQUIRED)
find_package(urdfdom REQUIRED)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LBFGS_PC QUIET liblbfgs)

function(_morphplan_imported name incs libs)
  if(NOT TARGET morphplan_dep::${name})
    add_library(morphplan_dep::${name} INTERFACE IMPORTED GLOBAL)
    set_target_properties(morphplan_dep::${name} PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${incs}" INTERFACE_LINK_LIBRARIES "${libs}")
  endif()
endfunction()

find_library(MORPHPLAN_OCTOMAP_LIB octomap HINTS ${OCTOMAP_LIBRARY_DIRS})
find_library(MORPHPLAN_OCTOMATH_LIB octomath HINTS ${OCTOMAP_LIBRARY_DIRS})
_morphplan_imported(octomap "${OCTOMAP_INCLUDE_DIRS}" "${MORPHPLAN_OCTOMAP_LIB};${MORPHPLAN_OCTOMATH_LIB}")
find_library(MORPHPLAN_EDT_LIB dynamicedt3d HINTS ${DYNAMICEDT3D_LIBRARY_DIRS})
_morphplan_imported(dynamicedt3d "${DYNAMICEDT3D_INCLUDE_DIRS}" "${MORPHPLAN_EDT_LIB};morphplan_dep::octomap")
_morphplan_imported(urdfdom "${urdfdom_INCLUDE_DIRS}" "${urdfdom_LIBRARIES}")
_morphplan_imported(ompl "${OMPL_INCLUDE_DIRS}" "${OMPL_LIBRARIES};Boost::serialization;Boost::filesystem;Boost::system")
find_library(MORPHPLAN_LBFGS_LIB lbfgs REQUIRED)
find_path(MORPHPLAN_LBFGS_INC lbfgs.h REQUIRED)
_morphplan_imported(lbfgs "${MORPHPLAN_LBFGS_INC}" "${MORPHPLAN_LBFGS_LIB}")
# xxHash (libxxhash-dev): the content keys and checksums of the caches.
find_library(MORPHPLAN_XXHASH_LIB xxhash REQUIRED)
find_path(MORPHPLAN_XXHASH_INC xxhash.h REQUIRED)
_morphplan_imported(xxhash "${MORPHPLAN_XXHASH_INC}" "${MORPHPLAN_XXHASH_LIB}")
