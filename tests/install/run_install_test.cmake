# Installs the built mrmp into a temporary prefix, then configures, builds and runs the
# out-of-tree consumer project against it. Run by CTest:
#   cmake -DBINARY_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P run_install_test.cmake

foreach(var BINARY_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake: -D${var}=... is required")
  endif()
endforeach()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("install" "${CMAKE_COMMAND}" --install "${BINARY_DIR}" --prefix "${prefix}")

# The installed package must stand on its own: no path into the source or build tree.
file(GLOB_RECURSE config_files "${prefix}/lib/cmake/mrmp/*.cmake")
if(NOT config_files)
  message(FATAL_ERROR "no package configuration installed under ${prefix}/lib/cmake/mrmp")
endif()
foreach(f ${config_files})
  file(READ "${f}" text)
  foreach(tree "${SOURCE_DIR}" "${BINARY_DIR}")
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} refers to ${tree}")
    endif()
  endforeach()
endforeach()
# No header in a generic top-level folder: everything under include/mrmp/.
file(GLOB top_level RELATIVE "${prefix}/include" "${prefix}/include/*")
if(NOT top_level STREQUAL "mrmp")
  message(FATAL_ERROR "include/ holds ${top_level}; expected only mrmp/")
endif()

run_step("configure the consumer" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/tests/install"
         -B "${WORK_DIR}/build" "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run_step("build the consumer" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run_step("run the consumer" "${WORK_DIR}/build/consumer")
message(STATUS "${step_output}")
foreach(solver cbs cbswp)
  string(FIND "${step_output}" "${solver} soc" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the consumer printed no result for ${solver}")
  endif()
endforeach()
