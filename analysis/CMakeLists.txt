mrmp_add_library(analysis
  SOURCES betweenness.cpp
  DEPS mrmp::core
  PRIVATE_DEPS Threads::Threads)
