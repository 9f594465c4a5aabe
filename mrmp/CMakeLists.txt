mrmp_add_library(core
  SOURCES roadmap.cpp path.cpp instance.cpp solve_result.cpp validate.cpp)
