# Shared compile settings: every mrmp target links mrmp_warnings.
add_library(mrmp_warnings INTERFACE)
add_library(mrmp::warnings ALIAS mrmp_warnings)
target_compile_options(mrmp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                                               -Wnon-virtual-dtor)
target_compile_features(mrmp_warnings INTERFACE cxx_std_17)

# mrmp_add_library(<name> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# One library per top-level folder, exported as mrmp::<name>.
function(mrmp_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(mrmp_${name} STATIC ${ARG_SOURCES})
  add_library(mrmp::${name} ALIAS mrmp_${name})
  target_include_directories(mrmp_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(mrmp_${name} PUBLIC ${ARG_DEPS} PRIVATE mrmp::warnings ${ARG_PRIVATE_DEPS})
  set_target_properties(mrmp_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# MRMP_FUZZ: the libFuzzer targets of fuzz/ (clang only). Every project library is then built
# with coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer (any UB report
# aborts, so the fuzzer records it as a crash).
option(MRMP_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(MRMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MRMP_FUZZ needs clang: CC=clang CXX=clang++ cmake -DMRMP_FUZZ=ON ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
