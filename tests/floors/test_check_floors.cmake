# Runs cmake/check_floors.cmake on scratch trees: a clean one must pass; each tree with one
# wrong-way include added on purpose must fail and name the file, line and header.
#   cmake -DCHECK=<check_floors.cmake> -DSCRATCH=<dir> -P test_check_floors.cmake

function(make_tree dir)
  file(REMOVE_RECURSE ${dir})
  file(WRITE ${dir}/core/types.h "#pragma once\n#include <vector>\n")
  file(WRITE ${dir}/collision/field.h "#pragma once\n#include \"core/types.h\"\n")
  file(WRITE ${dir}/sim/body.h "#pragma once\n#include \"core/types.h\"\n")
  file(WRITE ${dir}/plugins/api/frontend.h "#pragma once\n#include \"collision/field.h\"\n")
  file(WRITE ${dir}/plugins/frontends/astar.h "#pragma once\n\n#include \"plugins/api/frontend.h\"\n")
  file(WRITE ${dir}/pipeline/plan.h "#pragma once\n#include \"plugins/frontends/astar.h\"\n#include \"sim/body.h\"\n")
  file(WRITE ${dir}/app/main.cpp "#include \"pipeline/plan.h\"\n")
  file(WRITE ${dir}/tests/any/test.cpp "#include \"app/anything.h\"\n")
endfunction()

function(run_check dir out_rc out_text)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${dir} -P ${CHECK}
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  set(${out_rc} ${_rc} PARENT_SCOPE)
  set(${out_text} "${_out}${_err}" PARENT_SCOPE)
endfunction()

make_tree(${SCRATCH}/clean)
run_check(${SCRATCH}/clean _rc _text)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "the clean scratch tree failed the check:\n${_text}")
endif()

# Each case: the file to append to, the include added, and the text the failure must contain.
set(_cases
  "core/types.h|plugins/api/frontend.h|core/types.h:3: core may not include plugins/api/frontend.h"
  "sim/body.h|plugins/api/frontend.h|sim/body.h:3: sim may not include plugins/api/frontend.h"
  "sim/body.h|collision/field.h|sim/body.h:3: sim may not include collision/field.h"
  "plugins/api/frontend.h|pipeline/plan.h|plugins/api/frontend.h:3: plugins/api may not include pipeline/plan.h"
  "plugins/frontends/astar.h|plugins/optimizers/minco.h|plugins/frontends/astar.h:4: plugins/frontends may not include plugins/optimizers/minco.h"
  "pipeline/plan.h|bench/table1.h|pipeline/plan.h:4: pipeline may not include bench/table1.h"
  "collision/field.h|sim/body.h|collision/field.h:3: collision may not include sim/body.h")
set(_i 0)
foreach(_case ${_cases})
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _file)
  list(GET _parts 1 _inc)
  list(GET _parts 2 _expect)
  set(_dir ${SCRATCH}/case${_i})
  make_tree(${_dir})
  file(APPEND ${_dir}/${_file} "#include \"${_inc}\"\n")
  run_check(${_dir} _rc _text)
  if(_rc EQUAL 0)
    message(FATAL_ERROR "case ${_i}: ${_file} including ${_inc} passed the check")
  endif()
  string(FIND "${_text}" "${_expect}" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR "case ${_i}: expected '${_expect}' in:\n${_text}")
  endif()
  math(EXPR _i "${_i} + 1")
endforeach()
message(STATUS "check_floors: clean tree passed, ${_i} wrong-way includes caught")
