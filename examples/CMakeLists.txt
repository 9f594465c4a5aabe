# Small programs against the library API; the tests build and run each of them.
foreach(example prm_team resolution_study custom_solver)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE mrmp::envs mrmp::solvers mrmp::warnings)
  target_compile_definitions(example_${example} PRIVATE
                             MRMP_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  if(MRMP_BUILD_TESTS)
    add_test(NAME example.${example} COMMAND example_${example})
    set_tests_properties(example.${example} PROPERTIES TIMEOUT 300)
  endif()
endforeach()

# The bundled problem files, solved and validated through the CLI.
if(MRMP_BUILD_TESTS)
  foreach(problem warehouse warehouse-mixed-6 open-lattice)
    add_test(NAME example.problem.${problem}
             COMMAND mrmp_cli solve --problem ${CMAKE_CURRENT_SOURCE_DIR}/problems/${problem}.yaml
                     -s cbs -t 120)
    set_tests_properties(example.problem.${problem} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
