cmake_minimum_required(VERSION 3.16)
project(mrmp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(MRMP_TOP_LEVEL ON)
else()
  set(MRMP_TOP_LEVEL OFF)
endif()
option(MRMP_BUILD_TESTS "Build the tests" ${MRMP_TOP_LEVEL})
option(MRMP_BUILD_BENCHMARKS "Build the benchmarks" ${MRMP_TOP_LEVEL})
option(MRMP_BUILD_EXAMPLES "Build the examples" ${MRMP_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(MrmpOptions)

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(ccd QUIET)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)

# OMPL 1.5 exports no imported target.
add_library(mrmp_ompl INTERFACE)
target_include_directories(mrmp_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(mrmp_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem
                                          Boost::system)
install(TARGETS mrmp_ompl mrmp_warnings EXPORT mrmpTargets)

add_subdirectory(mrmp core)  # binary dir "core": build/mrmp is the CLI
add_subdirectory(geometry)
add_subdirectory(robots)
add_subdirectory(roadmaps)
add_subdirectory(envs)
add_subdirectory(solvers)
add_subdirectory(analysis)
add_subdirectory(experiments)
add_subdirectory(viz)
add_subdirectory(cli)

# find_package(mrmp): the exported targets, a package configuration and its version.
include(CMakePackageConfigHelpers)
set(MRMP_CMAKE_DIR lib/cmake/mrmp)
install(EXPORT mrmpTargets NAMESPACE mrmp:: DESTINATION ${MRMP_CMAKE_DIR})
configure_package_config_file(cmake/mrmpConfig.cmake.in ${PROJECT_BINARY_DIR}/mrmpConfig.cmake
                              INSTALL_DESTINATION ${MRMP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mrmpConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mrmpConfig.cmake ${PROJECT_BINARY_DIR}/mrmpConfigVersion.cmake
        DESTINATION ${MRMP_CMAKE_DIR})

if(MRMP_BUILD_TESTS)
  enable_testing()
endif()
if(MRMP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MRMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MRMP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(MRMP_FUZZ)
  add_subdirectory(fuzz)
endif()
