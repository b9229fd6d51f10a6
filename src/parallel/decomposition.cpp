#include "cpm/parallel/decomposition.hpp"

#include <metis.h>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace cpm {

void Decomposition::partition(const CellGrid& grid, const std::vector<int>& counts_local,
                              MPI_Comm comm) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  n_parts_ = size;
  const int nc = grid.n_cells();
  std::vector<int> counts(nc, 0);
  MPI_Allreduce(counts_local.data(), counts.data(), nc, MPI_INT, MPI_SUM, comm);
  owner_.assign(nc, 0);
  if (size > 1) {
    int status = METIS_OK;
    if (rank == 0) {
      std::vector<idx_t> xadj(nc + 1, 0), adj, vwgt(nc);
      std::vector<int> nb;
      for (int c = 0; c < nc; ++c) {
        grid.neighbours(c, nb);
        for (int q : nb)
          if (q != c) adj.push_back(q);
        xadj[c + 1] = (idx_t)adj.size();
        // Empty cells weigh a little, so the air above the water is shared out too and a
        // particle entering it finds an owner next to its old one.
        vwgt[c] = (idx_t)(100 * counts[c] + 1);
      }
      idx_t nv = nc, ncon = 1, nparts = size, objval = 0;
      std::vector<idx_t> part(nc, 0);
      idx_t options[METIS_NOPTIONS];
      METIS_SetDefaultOptions(options);
      options[METIS_OPTION_SEED] = 12345;
      options[METIS_OPTION_CONTIG] = 0;
      status = METIS_PartGraphKway(&nv, &ncon, xadj.data(), adj.data(), vwgt.data(), nullptr,
                                   nullptr, &nparts, nullptr, nullptr, options, &objval,
                                   part.data());
      for (int c = 0; c < nc; ++c) owner_[c] = (int)part[c];
    }
    MPI_Bcast(&status, 1, MPI_INT, 0, comm);
    if (status != METIS_OK) throw std::runtime_error("METIS_PartGraphKway failed");
    MPI_Bcast(owner_.data(), nc, MPI_INT, 0, comm);
  }
  std::set<int> nbr;
  std::vector<int> nb;
  for (int c = 0; c < nc; ++c) {
    if (owner_[c] != rank) continue;
    grid.neighbours(c, nb);
    for (int q : nb)
      if (owner_[q] != rank) nbr.insert(owner_[q]);
  }
  neighbours_.assign(nbr.begin(), nbr.end());
}

}  // namespace cpm
