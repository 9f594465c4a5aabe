# An out-of-tree project that uses an installed mrmp, as a library user's experiment would.
# tests/install_test.cmake installs mrmp into a temporary prefix, then configures, builds and
# runs this project against it.
cmake_minimum_required(VERSION 3.16)
project(mrmp_consumer LANGUAGES CXX)

find_package(mrmp 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
target_link_libraries(consumer PRIVATE mrmp::envs mrmp::solvers)
