#pragma once
#include <mpi.h>

#include <vector>

#include "cpm/parallel/decomposition.hpp"
#include "cpm/particles/particle_store.hpp"

namespace cpm {

// Halo (ghost) exchange. The plan -- which owned particles go to which neighbour rank -- is built
// once per neighbour rebuild (build_plan); exchanges reuse it and its buffers. A particle is sent
// to every rank that owns a cell adjacent to the particle's cell (cell edge >= cutoff, so every
// pair closer than the cutoff is covered). Ghosts are appended after the owned particles, in
// increasing sending-rank order.
class Halo {
 public:
  // Collective. Builds the plan from the owned particles' cells and sizes the ghost section.
  void build_plan(const ParticleStore& ps, const CellGrid& grid, const Decomposition& dec,
                  MPI_Comm comm);
  // Collective. Sends all fields whose halo flag is set (after build_plan).
  void exchange_all(ParticleStore& ps, MPI_Comm comm);
  // Collective. Refreshes only the given real / int fields of existing ghosts.
  void update(ParticleStore& ps, const std::vector<ParticleStore::Handle>& reals,
              const std::vector<ParticleStore::Handle>& ints, MPI_Comm comm);
  int n_ghost() const { return n_recv_total_; }
  long n_sent() const { return n_send_total_; }

 private:
  std::vector<int> ranks_;                  // neighbour ranks
  std::vector<std::vector<int>> send_idx_;  // per neighbour rank
  std::vector<int> recv_count_;
  int n_recv_total_ = 0;
  long n_send_total_ = 0;
  std::vector<std::vector<double>> sbuf_, rbuf_;
  template <class Pack, class Unpack>
  void run(int width, Pack pack, Unpack unpack, MPI_Comm comm);
};

// Collective. Sends owned particles whose cell belongs to another rank to that rank; drops
// ghosts. Returns the number of owned particles outside the grid (escaped), which stay put.
int migrate(ParticleStore& ps, const CellGrid& grid, const Decomposition& dec, MPI_Comm comm);

}  // namespace cpm
