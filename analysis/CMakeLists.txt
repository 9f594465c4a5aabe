mrmp_add_library(analysis
  SOURCES betweenness.cpp topology.cpp advice.cpp advice_model.cpp
  DEPS mrmp::core
  PRIVATE_DEPS Threads::Threads)
