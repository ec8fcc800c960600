# The `morphplan` Python package: a pybind11 module over the C++ libraries plus pure-Python
# plotting. Built when Debian's pybind11-dev is found, for Debian's /usr/bin/python3 (whose
# numpy and matplotlib the package uses); -DMORPHPLAN_PYTHON=OFF skips it.
# The plotting script alone is installed even without the module: `morphplan bench` runs it
# (it needs matplotlib, not the module).
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/morphplan/plots.py DESTINATION ${CMAKE_INSTALL_DATADIR}/morphplan COMPONENT python)
option(MORPHPLAN_PYTHON "Build the morphplan Python module (needs pybind11-dev)" ON)
set(MORPHPLAN_PYTHON_AVAILABLE OFF PARENT_SCOPE)
if(NOT MORPHPLAN_PYTHON)
  message(STATUS "morphplan Python module: off (MORPHPLAN_PYTHON=OFF)")
  return()
endif()
# The python3 first on PATH may not be Debian's (see docs/PYTHON.md); prefer /usr/bin/python3.
if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "morphplan Python module: not built (pybind11-dev not found)")
  return()
endif()
message(STATUS "morphplan Python module: building for ${PYTHON_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
set(MORPHPLAN_PYTHON_AVAILABLE ON PARENT_SCOPE)
set(MORPHPLAN_PYTHON_EXECUTABLE ${PYTHON_EXECUTABLE} PARENT_SCOPE)

# The package in the build tree: build/python/morphplan/{__init__.py, plots.py, _morphplan*.so},
# importable with PYTHONPATH=build/python.
set(_pkg ${PROJECT_BINARY_DIR}/python/morphplan)
file(GLOB _bindings CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
# NO_EXTRAS: no -flto (its serial LTRANS note is the only warning the build would print, and the
# module is a thin binding: link-time optimisation buys nothing here).
pybind11_add_module(morphplan_python NO_EXTRAS ${_bindings})
set_target_properties(morphplan_python PROPERTIES OUTPUT_NAME _morphplan LIBRARY_OUTPUT_DIRECTORY ${_pkg})
target_include_directories(morphplan_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(morphplan_python PRIVATE morphplan_bench morphplan_pipeline morphplan_warnings)
file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/morphplan/*.py)
foreach(_f ${_py})
  get_filename_component(_name ${_f} NAME)
  configure_file(${_f} ${_pkg}/${_name} COPYONLY)
endforeach()

# Installed where Debian's /usr/bin/python3 looks (/usr/lib/python3/dist-packages for the
# prefix /usr, <prefix>/lib/python3.X/dist-packages otherwise, on sys.path for /usr/local), so
# it imports after `cmake --install` with no PYTHONPATH.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_pydir lib/python3/dist-packages)
else()
  set(_pydir lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages)
endif()
set(MORPHPLAN_PYTHON_INSTALL_DIR ${_pydir} CACHE STRING
  "Install directory of the morphplan Python package, relative to the prefix")
install(TARGETS morphplan_python LIBRARY DESTINATION ${MORPHPLAN_PYTHON_INSTALL_DIR}/morphplan COMPONENT python)
install(FILES ${_py} DESTINATION ${MORPHPLAN_PYTHON_INSTALL_DIR}/morphplan COMPONENT python)
