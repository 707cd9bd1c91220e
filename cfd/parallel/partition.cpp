#include "partition.hpp"

#include <metis.h>

#include <stdexcept>
#include <string>

namespace rotorship::cfd::parallel {

std::vector<int> partition_cells(const DualGraph& g, int nparts) {
  const std::size_t nc = g.neighbour.size();
  std::vector<int> part(nc, 0);
  if (nparts <= 1 || nc == 0) return part;
  if (static_cast<std::size_t>(nparts) > nc)
    throw std::runtime_error("partition: " + std::to_string(nparts) + " ranks for only " + std::to_string(nc) +
                             " cells");
  std::vector<idx_t> xadj(nc + 1, 0), adjncy;
  adjncy.reserve(4 * nc);
  for (std::size_t c = 0; c < nc; ++c) {
    for (std::int64_t n : g.neighbour[c])
      if (n >= 0) adjncy.push_back(static_cast<idx_t>(n));
    xadj[c + 1] = static_cast<idx_t>(adjncy.size());
  }
  idx_t nvtxs = static_cast<idx_t>(nc), ncon = 1, np = nparts, objval = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  options[METIS_OPTION_NUMBERING] = 0;
  std::vector<idx_t> p(nc, 0);
  const int rc = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr, &np,
                                     nullptr, nullptr, options, &objval, p.data());
  if (rc != METIS_OK) throw std::runtime_error("partition: METIS_PartGraphKway failed, code " + std::to_string(rc));
  for (std::size_t c = 0; c < nc; ++c) part[c] = static_cast<int>(p[c]);
  return part;
}

}  // namespace rotorship::cfd::parallel
