# The layering of the README, enforced by the build: each target sees only the headers of the
# targets it links. The "violation" sources are compiled on demand by the tests (outside `all`)
# and must fail for the reason named; the "allowed" ones must compile.

add_library(layering_solvers_allowed OBJECT EXCLUDE_FROM_ALL solvers_allowed.cpp)
target_link_libraries(layering_solvers_allowed PRIVATE mrmp::solvers)
add_library(layering_solvers_includes_envs OBJECT EXCLUDE_FROM_ALL solvers_includes_envs.cpp)
target_link_libraries(layering_solvers_includes_envs PRIVATE mrmp::solvers)
add_library(layering_solvers_includes_roadmaps OBJECT EXCLUDE_FROM_ALL
            solvers_includes_roadmaps.cpp)
target_link_libraries(layering_solvers_includes_roadmaps PRIVATE mrmp::solvers)

function(layering_test name target)
  add_test(NAME layering.${name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${target})
  set_tests_properties(layering.${name} PROPERTIES RESOURCE_LOCK build_tree TIMEOUT 300 ${ARGN})
endfunction()
layering_test(solvers_may_include_core layering_solvers_allowed)
layering_test(solvers_cannot_include_envs layering_solvers_includes_envs
              PASS_REGULAR_EXPRESSION "mrmp/envs/grid_problem.hpp: No such file or directory")
layering_test(solvers_cannot_include_roadmaps layering_solvers_includes_roadmaps
              PASS_REGULAR_EXPRESSION "mrmp/roadmaps/prm_roadmap.hpp: No such file or directory")

# MovingAI loading and generation link the core only: this program links mrmp::movingai alone,
# so it would not link if they needed FCL, OMPL or yaml-cpp.
add_executable(layering_movingai_only movingai_only.cpp)
target_link_libraries(layering_movingai_only PRIVATE mrmp::movingai mrmp::warnings)
add_test(NAME layering.movingai_needs_core_only COMMAND layering_movingai_only)
