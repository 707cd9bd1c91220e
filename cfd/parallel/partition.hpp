#pragma once
// Partition of the cells among ranks: METIS k-way on the cell dual graph
// (Karypis & Kumar 1998, SIAM J. Sci. Comput. 20:359), fixed seed, so the same
// mesh and rank count always give the same partition (restart bit-for-bit).

#include <vector>

#include "dual_graph.hpp"

namespace rotorship::cfd::parallel {

/// part[c] in [0, nparts) for each cell; all zeros when nparts == 1.
std::vector<int> partition_cells(const DualGraph& graph, int nparts);

}  // namespace rotorship::cfd::parallel
