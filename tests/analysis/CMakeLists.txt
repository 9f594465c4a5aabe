# Boost Graph (header-only, libboost-graph-dev) is the oracle of the betweenness tests only.
mrmp_add_test(analysis_betweenness_test SOURCES betweenness_test.cpp
              LIBS mrmp::analysis mrmp::envs Boost::boost)
mrmp_add_test(analysis_topology_test SOURCES topology_test.cpp LIBS mrmp::analysis mrmp::envs)
mrmp_add_test(analysis_advice_test SOURCES advice_test.cpp LIBS mrmp::analysis)
