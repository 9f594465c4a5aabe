# Shared compile settings: every mrmp target links mrmp_warnings.
add_library(mrmp_warnings INTERFACE)
add_library(mrmp::warnings ALIAS mrmp_warnings)
target_compile_options(mrmp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                                               -Wnon-virtual-dtor)
target_compile_features(mrmp_warnings INTERFACE cxx_std_17)

# MRMP_OLD_INCLUDES: also stage "<folder>/x.hpp" (the include form before "mrmp/<folder>/x.hpp").
option(MRMP_OLD_INCLUDES "Also accept includes of the form \"<folder>/x.hpp\"" OFF)

# mrmp_add_library(<name> SOURCES ... [FOLDER dir] [HEADERS ...] [DEPS ...] [PRIVATE_DEPS ...])
# One static library per folder, mrmp::<name>. Its headers (HEADERS, default every .hpp under the
# folder) are included as "mrmp/<folder>/x.hpp" ("mrmp/x.hpp" for the core in mrmp/). They are
# staged under build/include/<name>/ and that folder alone is the target's include directory, so
# a source sees only the headers of the targets it links: the layering is enforced by the build.
# Installed, the headers go to include/mrmp/<folder>/ and the target joins the export set.
function(mrmp_add_library name)
  cmake_parse_arguments(ARG "" "FOLDER" "SOURCES;HEADERS;DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_FOLDER)
    set(folder ${ARG_FOLDER})
  else()
    file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  if(folder STREQUAL "mrmp")
    set(prefix "mrmp")
  else()
    set(prefix "mrmp/${folder}")
  endif()
  if(ARG_HEADERS)
    set(headers ${ARG_HEADERS})
  else()
    file(GLOB_RECURSE headers RELATIVE ${PROJECT_SOURCE_DIR}/${folder} CONFIGURE_DEPENDS
         ${PROJECT_SOURCE_DIR}/${folder}/*.hpp)
  endif()
  set(stage ${PROJECT_BINARY_DIR}/include/${name})
  file(REMOVE_RECURSE ${stage})
  foreach(h ${headers})
    get_filename_component(sub ${h} DIRECTORY)
    file(MAKE_DIRECTORY ${stage}/${prefix}/${sub})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder}/${h} ${stage}/${prefix}/${h} SYMBOLIC)
    if(MRMP_OLD_INCLUDES AND NOT folder STREQUAL "mrmp")
      file(MAKE_DIRECTORY ${stage}/${folder}/${sub})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder}/${h} ${stage}/${folder}/${h} SYMBOLIC)
    endif()
    install(FILES ${PROJECT_SOURCE_DIR}/${folder}/${h} DESTINATION include/${prefix}/${sub})
  endforeach()

  add_library(mrmp_${name} STATIC ${ARG_SOURCES})
  add_library(mrmp::${name} ALIAS mrmp_${name})
  target_include_directories(mrmp_${name} PUBLIC $<BUILD_INTERFACE:${stage}>
                                                 $<INSTALL_INTERFACE:include>)
  target_link_libraries(mrmp_${name} PUBLIC ${ARG_DEPS} PRIVATE mrmp::warnings ${ARG_PRIVATE_DEPS})
  set_target_properties(mrmp_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  install(TARGETS mrmp_${name} EXPORT mrmpTargets ARCHIVE DESTINATION lib)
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
