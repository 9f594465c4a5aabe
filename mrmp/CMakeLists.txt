mrmp_add_library(core
  SOURCES grid_map.cpp roadmap.cpp path.cpp instance.cpp solve_result.cpp validate.cpp
          trajectory.cpp svg_text.cpp)
