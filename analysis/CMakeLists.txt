mrmp_add_library(analysis
  SOURCES betweenness.cpp topology.cpp
  DEPS mrmp::core
  PRIVATE_DEPS Threads::Threads)
