find_package(GTest REQUIRED)
include(GoogleTest)

# mrmp_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, tests discovered by CTest.
function(mrmp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} mrmp_test_support GTest::gtest_main
                                        mrmp::warnings)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_library(mrmp_test_support INTERFACE)
target_include_directories(mrmp_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mrmp_test_support INTERFACE
  MRMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(mrmp_test_support INTERFACE GTest::gtest)

foreach(dir mrmp geometry robots envs roadmaps solvers analysis experiments viz cli corpus
            benchmarks)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

add_subdirectory(layering)

# Install into a temporary prefix and build an out-of-tree project against it (tests/install).
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES RESOURCE_LOCK build_tree TIMEOUT 600)
