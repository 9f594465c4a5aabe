// Must not compile: the solvers see roadmaps and conflicts through the core's interfaces only.
#include "mrmp/envs/grid_problem.hpp"
#include "mrmp/solvers/solver.hpp"
