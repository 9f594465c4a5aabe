// Compiled with the solvers target's include directories: the core and the solvers' own
// headers are visible.
#include "mrmp/roadmap.hpp"
#include "mrmp/solvers/solver_registry.hpp"

int layeringAllowed() { return static_cast<int>(mrmp::solverNames().size()); }
