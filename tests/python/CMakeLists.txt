# The Python package's tests, run with Debian's /usr/bin/python3 and its unittest: every bound
# function against the morphplan command, the figures, the payload study example, and the
# package after `cmake --install`. Skipped (not registered) without pybind11-dev.
if(NOT MORPHPLAN_PYTHON_AVAILABLE)
  return()
endif()
set(_env
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  MORPHPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  MORPHPLAN_CLI=$<TARGET_FILE:morphplan_cli>
  MORPHPLAN_BINARY_DIR=${PROJECT_BINARY_DIR}
  MPLBACKEND=Agg
  PYTHONDONTWRITEBYTECODE=1)
foreach(_name module plots example install)
  add_test(NAME python.${_name}
    COMMAND ${MORPHPLAN_PYTHON_EXECUTABLE} -m unittest -v test_${_name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${_name} PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 600)
endforeach()
