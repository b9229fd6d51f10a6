#include "cpm/parallel/halo.hpp"

#include <algorithm>

namespace cpm {

void Halo::build_plan(const ParticleStore& ps, const CellGrid& grid, const Decomposition& dec,
                      MPI_Comm comm) {
  int rank;
  MPI_Comm_rank(comm, &rank);
  ranks_ = dec.neighbour_ranks();
  const int nr = (int)ranks_.size();
  send_idx_.assign(nr, {});
  std::vector<int> slot(dec.n_partitions(), -1);
  for (int k = 0; k < nr; ++k) slot[ranks_[k]] = k;
  const Real* x = ps.real(ps.pos);
  std::vector<int> nb, sent_to;
  for (int i = 0; i < ps.n_local(); ++i) {
    int c = grid.cell_of(&x[(size_t)i * kDim]);
    if (c < 0) continue;
    grid.neighbours(c, nb);
    sent_to.clear();
    for (int q : nb) {
      int r = dec.owner(q);
      if (r == rank || slot[r] < 0) continue;
      if (std::find(sent_to.begin(), sent_to.end(), r) != sent_to.end()) continue;
      sent_to.push_back(r);
      send_idx_[slot[r]].push_back(i);
    }
  }
  recv_count_.assign(nr, 0);
  std::vector<int> send_count(nr);
  std::vector<MPI_Request> req(2 * nr);
  for (int k = 0; k < nr; ++k) {
    send_count[k] = (int)send_idx_[k].size();
    MPI_Irecv(&recv_count_[k], 1, MPI_INT, ranks_[k], 71, comm, &req[k]);
    MPI_Isend(&send_count[k], 1, MPI_INT, ranks_[k], 71, comm, &req[nr + k]);
  }
  MPI_Waitall(2 * nr, req.data(), MPI_STATUSES_IGNORE);
  n_recv_total_ = 0;
  n_send_total_ = 0;
  for (int k = 0; k < nr; ++k) {
    n_recv_total_ += recv_count_[k];
    n_send_total_ += send_count[k];
  }
  sbuf_.assign(nr, {});
  rbuf_.assign(nr, {});
}

template <class Pack, class Unpack>
void Halo::run(int width, Pack pack, Unpack unpack, MPI_Comm comm) {
  const int nr = (int)ranks_.size();
  std::vector<MPI_Request> req(2 * nr);
  for (int k = 0; k < nr; ++k) {
    rbuf_[k].resize((size_t)recv_count_[k] * width);
    MPI_Irecv(rbuf_[k].data(), (int)rbuf_[k].size(), MPI_DOUBLE, ranks_[k], 72, comm, &req[k]);
  }
  for (int k = 0; k < nr; ++k) {
    sbuf_[k].resize(send_idx_[k].size() * width);
    for (size_t m = 0; m < send_idx_[k].size(); ++m) pack(send_idx_[k][m], &sbuf_[k][m * width]);
    MPI_Isend(sbuf_[k].data(), (int)sbuf_[k].size(), MPI_DOUBLE, ranks_[k], 72, comm, &req[nr + k]);
  }
  MPI_Waitall(2 * nr, req.data(), MPI_STATUSES_IGNORE);
  int g = 0;
  for (int k = 0; k < nr; ++k)
    for (int m = 0; m < recv_count_[k]; ++m, ++g) unpack(g, &rbuf_[k][(size_t)m * width]);
}

void Halo::exchange_all(ParticleStore& ps, MPI_Comm comm) {
  ps.resize_ghost(n_recv_total_);
  const int width = ps.packed_size(true);
  const int nl = ps.n_local();
  run(width, [&](int i, double* out) { ps.pack(i, true, out); },
      [&](int g, const double* in) { ps.unpack(nl + g, true, in); }, comm);
}

void Halo::update(ParticleStore& ps, const std::vector<ParticleStore::Handle>& reals,
                  const std::vector<ParticleStore::Handle>& ints, MPI_Comm comm) {
  int width = (int)ints.size();
  for (auto h : reals) width += ps.ncomp(h);
  const int nl = ps.n_local();
  run(width,
      [&](int i, double* out) {
        for (auto h : reals) {
          const int nc = ps.ncomp(h);
          for (int c = 0; c < nc; ++c) *out++ = ps.real(h)[(size_t)i * nc + c];
        }
        for (auto h : ints) *out++ = (double)ps.integer(h)[i];
      },
      [&](int g, const double* in) {
        const int i = nl + g;
        for (auto h : reals) {
          const int nc = ps.ncomp(h);
          for (int c = 0; c < nc; ++c) ps.real(h)[(size_t)i * nc + c] = *in++;
        }
        for (auto h : ints) ps.integer(h)[i] = (std::int64_t)*in++;
      },
      comm);
}

int migrate(ParticleStore& ps, const CellGrid& grid, const Decomposition& dec, MPI_Comm comm) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  ps.resize_ghost(0);
  const int nl = ps.n_local();
  const Real* x = ps.real(ps.pos);
  std::vector<int> dest(nl);
  int escaped = 0;
  for (int i = 0; i < nl; ++i) {
    int c = grid.cell_of(&x[(size_t)i * kDim]);
    if (c < 0) {
      ++escaped;
      dest[i] = rank;
    } else {
      dest[i] = dec.owner(c);
    }
  }
  if (size == 1) return escaped;
  const int width = ps.packed_size(false);
  std::vector<int> scount(size, 0), rcount(size, 0), sdisp(size + 1, 0), rdisp(size + 1, 0);
  for (int i = 0; i < nl; ++i)
    if (dest[i] != rank) scount[dest[i]] += width;
  MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) {
    sdisp[r + 1] = sdisp[r] + scount[r];
    rdisp[r + 1] = rdisp[r] + rcount[r];
  }
  std::vector<double> sbuf(sdisp[size]), rbuf(rdisp[size]);
  std::vector<int> fill(sdisp.begin(), sdisp.end() - 1);
  std::vector<char> keep(nl, 1);
  for (int i = 0; i < nl; ++i) {
    if (dest[i] == rank) continue;
    ps.pack(i, false, &sbuf[fill[dest[i]]]);
    fill[dest[i]] += width;
    keep[i] = 0;
  }
  MPI_Alltoallv(sbuf.data(), scount.data(), sdisp.data(), MPI_DOUBLE, rbuf.data(), rcount.data(),
                rdisp.data(), MPI_DOUBLE, comm);
  ps.compact_local(keep);
  const int n_in = rdisp[size] / width;
  const int base = ps.n_local();
  ps.resize_local(base + n_in);
  for (int m = 0; m < n_in; ++m) ps.unpack(base + m, false, &rbuf[(size_t)m * width]);
  return escaped;
}

}  // namespace cpm
