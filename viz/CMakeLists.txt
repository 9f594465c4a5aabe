# The player script is kept as a JavaScript file and compiled in as a string.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/animation.js)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/animation.js MRMP_ANIMATION_JS)
configure_file(animation_script.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/animation_script.cpp @ONLY)

mrmp_add_library(viz
  SOURCES scene.cpp convex_hull.cpp footprint.cpp obstacles.cpp roadmap_drawing.cpp
          plan_conflicts.cpp scene_builder.cpp svg_layers.cpp svg_scene.cpp html_animation.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/animation_script.cpp
  DEPS mrmp::core mrmp::envs)
