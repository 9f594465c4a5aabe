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
