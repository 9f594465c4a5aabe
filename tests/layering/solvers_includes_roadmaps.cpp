// Must not compile: the solvers do not know how roadmaps are built.
#include "mrmp/roadmaps/prm_roadmap.hpp"
#include "mrmp/solvers/solver.hpp"
