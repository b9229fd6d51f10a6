#include "cpm/ppe/linear_system.hpp"

#include "cpm/core/error.hpp"

#include <petscksp.h>

#include <algorithm>
#include <memory>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "cpm/core/log.hpp"

namespace cpm {

#define CPM_PETSC(call)                                                              \
  do {                                                                               \
    PetscErrorCode ierr_ = (call);                                                   \
    if (ierr_) throw std::runtime_error(std::string("PETSc error in ") + #call);     \
  } while (0)

struct LinearSystem::Impl {
  MPI_Comm comm;
  // The communicator of the PETSc objects: `comm`, or PETSC_COMM_SELF on rank 0 when the system
  // is gathered (`gather`); the other ranks then hold no PETSc objects (`solver_rank` false).
  MPI_Comm pcomm;
  bool gather = false;
  bool solver_rank = true;
  std::string prefix;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr, x0 = nullptr;
  KSP ksp = nullptr;
  KSP fallback = nullptr;  // made on the first failed solve (prefix <prefix>fallback_)
  int n_local = -1;
  // Gathered mode (rank 0): rows per rank and their offsets, the canonical (key-sorted) index of
  // each global row, and for each canonical COO slot the gathered entry it takes its value from.
  std::vector<int> g_rows, g_row_off, g_ents, g_ent_off;
  std::vector<std::int64_t> g_canon;
  std::vector<int> g_order;
  std::vector<double> g_buf, g_buf2;
  std::vector<std::int64_t> keys;  // this rank's row keys (set_row_keys)
  int n_entries_local = 0;
  // Direct CSR assembly (the default; `-<prefix>cpm_assembly coo` for PETSc's COO): for each
  // entry of the pattern, its slot in the values of the diagonal block (k < nnz_diag) or of the
  // off-diagonal block (nnz_diag + k) of the assembled matrix.
  bool coo = false;
  std::vector<PetscInt> slot;  // -1: the entry is not in the matrix (its values so far were 0)
  PetscInt nnz_diag = 0, nnz_off = 0;
  // The pattern, sorted once per set_pattern: its entries by row and by column within a row.
  int p_n = 0;
  std::int64_t p_rstart = 0;
  std::vector<std::int64_t> p_cols;
  std::vector<PetscInt> p_order, p_start;
  void pattern_csr(int n, const std::vector<std::int64_t>& rows, const std::vector<std::int64_t>& cols);
  void build_csr(const double* v);
  void values_csr(const double* v);
  void make_ksp();
  SolveInfo info(KSP k) const;
  void pattern(int n, const std::vector<std::int64_t>& rows, const std::vector<std::int64_t>& cols);
  void values(const double* v, const double* rhs);
  void rhs(const double* r);
  SolveInfo solve_here(double* xv);
  // Gathered mode: owned-row data of every rank onto rank 0 (in global row order), and back.
  int n_rank_rows() const { return (int)keys.size(); }
  void gather_rows(const double* local, std::vector<double>& global) const;
  void scatter_rows(const std::vector<double>& global, double* local) const;
  ~Impl() {
    if (fallback) KSPDestroy(&fallback);
    if (A) MatDestroy(&A);
    if (b) VecDestroy(&b);
    if (x) VecDestroy(&x);
    if (x0) VecDestroy(&x0);
    if (ksp) KSPDestroy(&ksp);
  }
};

// BoomerAMG with HMIS coarsening and extended+i interpolation (P_max 4): the WLS Laplacian is
// not an M-matrix (positive off-diagonals), and with PETSc's hypre defaults (Falgout, classical
// interpolation) the preconditioner of a distorted particle cloud made GMRES break down
// (DIVERGED_BREAKDOWN at a restart) where HMIS/ext+i converges in under 10 iterations.
// rtol 1e-12, not 1e-8: the AMG hierarchy depends on the partition, so two rank counts solve
// to different answers within rtol, and a breaking wave amplifies that. At 1e-8 the 10 mm
// breakwater gave K_T 98.7 % at 1 rank and 107.0 % at 2 (gauges parting from t = 2.4 s); at
// 1e-12 98.287 % at both (parting from t = 2.9 s), for 1.6 times the iterations and 5-13 % more
// wall time (docs/validation.md, session 11).
// Smoothing: one forward hybrid Gauss-Seidel sweep going down and one backward sweep going up
// (a symmetric V-cycle, half the smoothing work of hypre's default symmetric sweeps on both
// legs), and interpolation weights below 0.3 of a row's largest dropped (truncfactor): the
// smoother was a third of the step's time in the breaking 5 mm flume. The fallback solver keeps
// the symmetric sweeps and untruncated interpolation (session 42, docs/validation.md).
std::vector<std::pair<std::string, std::string>> LinearSystem::default_options() {
  return {{"ksp_type", "gmres"},
          {"ksp_gmres_restart", "50"},
          {"ksp_rtol", "1e-12"},
          {"ksp_atol", "1e-14"},
          {"ksp_max_it", "500"},
          {"pc_type", "hypre"},
          {"pc_hypre_type", "boomeramg"},
          {"pc_hypre_boomeramg_coarsen_type", "HMIS"},
          {"pc_hypre_boomeramg_interp_type", "ext+i"},
          {"pc_hypre_boomeramg_P_max", "4"},
          {"pc_hypre_boomeramg_relax_type_down", "SOR/Jacobi"},
          {"pc_hypre_boomeramg_relax_type_up", "backward-SOR/Jacobi"},
          {"pc_hypre_boomeramg_truncfactor", "0.3"},
          {"ksp_initial_guess_nonzero", "true"}};
}

// Puts each option into the PETSc options database under `prefix` unless the command line
// already set it; returns the options in force.
static std::vector<std::pair<std::string, std::string>> insert_defaults(
    const std::string& prefix, const std::vector<std::pair<std::string, std::string>>& opts) {
  std::vector<std::pair<std::string, std::string>> in_force;
  for (auto& o : opts) {
    std::string name = "-" + prefix + o.first;
    PetscBool set = PETSC_FALSE;
    PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set);
    if (!set) PetscOptionsSetValue(nullptr, name.c_str(), o.second.c_str());
    char buf[256] = {0};
    PetscBool has = PETSC_FALSE;
    PetscOptionsGetString(nullptr, nullptr, name.c_str(), buf, sizeof(buf), &has);
    in_force.push_back({o.first, has ? std::string(buf) : o.second});
  }
  return in_force;
}

LinearSystem::LinearSystem(MPI_Comm comm, const std::string& prefix,
                           const std::vector<std::pair<std::string, std::string>>& yaml_options, bool gather)
    : impl_(std::make_unique<Impl>()) {
  impl_->comm = comm;
  impl_->prefix = prefix;
  impl_->gather = gather;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  impl_->pcomm = gather ? PETSC_COMM_SELF : comm;
  impl_->solver_rank = !gather || rank == 0;
  std::vector<std::pair<std::string, std::string>> opts = default_options();
  for (auto& kv : yaml_options) {
    bool found = false;
    for (auto& o : opts)
      if (o.first == kv.first) {
        o.second = kv.second;
        found = true;
      }
    if (!found) opts.push_back(kv);
  }
  options_ = insert_defaults(prefix, opts);
  {
    char buf[16] = {0};
    PetscBool has = PETSC_FALSE;
    PetscOptionsGetString(nullptr, prefix.c_str(), "-cpm_assembly", buf, sizeof(buf), &has);
    impl_->coo = has && std::string(buf) == "coo";
  }
  // The fallback solver: the same options with BoomerAMG's strong threshold raised to 0.5
  // (fewer, stronger connections), under <prefix>fallback_ so that the command line can change it
  // on its own. A density-correction system of the 5 mm breakwater flume (t = 2.96 s) broke
  // GMRES down after 150 iterations with the default threshold and converged in 11 with 0.5.
  // Its smoother and interpolation are the robust set-up from before session 42: symmetric
  // hybrid Gauss-Seidel on both legs, no truncation.
  std::vector<std::pair<std::string, std::string>> fb = options_;
  auto force = [&fb](const std::string& key, const std::string& value) {
    for (auto& o : fb)
      if (o.first == key) {
        o.second = value;
        return;
      }
    fb.push_back({key, value});
  };
  force("pc_hypre_boomeramg_strong_threshold", "0.5");
  force("pc_hypre_boomeramg_relax_type_down", "symmetric-SOR/Jacobi");
  force("pc_hypre_boomeramg_relax_type_up", "symmetric-SOR/Jacobi");
  force("pc_hypre_boomeramg_truncfactor", "0");
  insert_defaults(prefix + "fallback_", fb);
  if (impl_->solver_rank) impl_->make_ksp();
}

SolveInfo LinearSystem::Impl::info(KSP k) const {
  SolveInfo info;
  KSPConvergedReason reason;
  CPM_PETSC(KSPGetConvergedReason(k, &reason));
  PetscInt its;
  CPM_PETSC(KSPGetIterationNumber(k, &its));
  PetscReal res;
  CPM_PETSC(KSPGetResidualNorm(k, &res));
  info.iterations = (int)its;
  info.residual = (double)res;
  info.reason = (int)reason;
  info.reason_text = KSPConvergedReasons[reason];
  return info;
}

void LinearSystem::Impl::make_ksp() {
  if (fallback) KSPDestroy(&fallback);
  if (ksp) KSPDestroy(&ksp);
  CPM_PETSC(KSPCreate(pcomm, &ksp));
  CPM_PETSC(KSPSetOptionsPrefix(ksp, prefix.c_str()));
  CPM_PETSC(KSPSetFromOptions(ksp));
}

LinearSystem::~LinearSystem() = default;

void LinearSystem::Impl::pattern(int n, const std::vector<std::int64_t>& rows,
                                 const std::vector<std::int64_t>& cols) {
  if (A) MatDestroy(&A);
  if (coo) {
    CPM_PETSC(MatCreate(pcomm, &A));
    CPM_PETSC(MatSetSizes(A, n, n, PETSC_DETERMINE, PETSC_DETERMINE));
    CPM_PETSC(MatSetType(A, MATAIJ));
    std::vector<PetscInt> r(rows.begin(), rows.end()), c(cols.begin(), cols.end());
    CPM_PETSC(MatSetPreallocationCOO(A, (PetscCount)r.size(), r.data(), c.data()));
  } else {
    pattern_csr(n, rows, cols);
  }
  // Collective: the vectors and the KSP are PETSc objects of the whole communicator, so they are
  // made anew on every rank when any rank's row count changed (at 3 ranks or more one rank's
  // count may change while another's does not).
  if (any_rank(n != n_local, pcomm)) {
    if (b) VecDestroy(&b);
    if (x) VecDestroy(&x);
    if (x0) VecDestroy(&x0);
    CPM_PETSC(VecCreate(pcomm, &x));
    CPM_PETSC(VecSetSizes(x, n, PETSC_DETERMINE));
    CPM_PETSC(VecSetType(x, VECSTANDARD));
    CPM_PETSC(VecDuplicate(x, &b));
    CPM_PETSC(VecDuplicate(x, &x0));
    n_local = n;
    make_ksp();  // a KSP cannot change its operator's local sizes
  }
}

namespace {
// -log_view events of the direct assembly (PETSc's own MatSetPreallCOO / MatSetValuesCOO
// events time the COO path).
PetscLogEvent csr_event(const char* name) {
  PetscLogEvent e = 0;
  PetscLogEventRegister(name, MAT_CLASSID, &e);
  return e;
}
PetscLogEvent ev_csr_pattern() {
  static const PetscLogEvent e = csr_event("CpmMatPatternCSR");
  return e;
}
PetscLogEvent ev_csr_matrix() {
  static const PetscLogEvent e = csr_event("CpmMatMakeCSR");
  return e;
}
PetscLogEvent ev_csr_values() {
  static const PetscLogEvent e = csr_event("CpmMatValuesCSR");
  return e;
}
// The arrays of a matrix made on them (MatCreateSeqAIJWithArrays, MatCreateMPIAIJWithSplitArrays
// do not copy): composed with the matrix, so that they live exactly as long as it does (a KSP may
// hold the previous matrix for a while after the next one is made).
struct CsrArrays {
  std::vector<PetscInt> di, dj, oi, oj;
  std::vector<PetscScalar> da, oa;
};
PetscErrorCode destroy_csr_arrays(void* p) {
  delete static_cast<CsrArrays*>(p);
  return 0;
}
}  // namespace

// The pattern as CSR, split into the diagonal block (local columns) and the off-diagonal block
// (global columns) of this rank's rows. set_pattern sorts the entries once: bucketed by row (a
// counting sort) and by column within each row (insertion sort: rows hold a few tens of
// entries). The matrix itself is made at the first set_values, on arrays of its own, from the
// entries whose value is not 0 (and every diagonal): a neighbour list holds pairs beyond r_e and
// pairs with a surface particle, whose coefficients are 0 (40 % of the pressure system's entries
// and 38 % of the viscous one's in the breaking 5 mm flume), and BoomerAMG's set-up and
// V-cycles would carry them. A later set_values with a value on an entry left out makes the
// matrix anew (collective). Every entry's slot in the value arrays is kept for values_csr.
// PETSc's COO set-up (MatSetPreallocationCOO) sorts the whole entry list at each neighbour
// rebuild and keeps every entry (docs/validation.md, session 41).
void LinearSystem::Impl::pattern_csr(int n, const std::vector<std::int64_t>& rows,
                                     const std::vector<std::int64_t>& cols) {
  PetscLogEventBegin(ev_csr_pattern(), 0, 0, 0, 0);
  long long mine = n, before = 0;  // rows are numbered rank by rank
  MPI_Exscan(&mine, &before, 1, MPI_LONG_LONG, MPI_SUM, pcomm);
  int prank = 0;
  MPI_Comm_rank(pcomm, &prank);
  const std::int64_t rstart = prank == 0 ? 0 : before;
  const size_t ne = rows.size();
  p_start.assign((size_t)n + 1, 0);
  for (size_t k = 0; k < ne; ++k) {
    const std::int64_t r = rows[k] - rstart;
    if (r < 0 || r >= n) throw std::logic_error("LinearSystem: a pattern entry in a row of another rank");
    ++p_start[(size_t)r + 1];
  }
  for (int r = 0; r < n; ++r) p_start[r + 1] += p_start[r];
  p_order.resize(ne);
  std::vector<PetscInt> fill(p_start.begin(), p_start.end() - 1);
  for (size_t k = 0; k < ne; ++k) p_order[fill[rows[k] - rstart]++] = (PetscInt)k;
  for (int r = 0; r < n; ++r) {
    PetscInt* b = p_order.data() + p_start[r];
    PetscInt* e = p_order.data() + p_start[r + 1];
    for (PetscInt* q = b + 1; q < e; ++q) {  // stable insertion sort by column
      const PetscInt k = *q;
      PetscInt* t = q;
      while (t > b && cols[*(t - 1)] > cols[k]) {
        *t = *(t - 1);
        --t;
      }
      *t = k;
    }
  }
  p_n = n;
  p_rstart = rstart;
  p_cols = cols;
  slot.clear();  // no matrix yet: the first set_values makes it
  PetscLogEventEnd(ev_csr_pattern(), 0, 0, 0, 0);
}

void LinearSystem::Impl::build_csr(const double* v) {
  PetscLogEventBegin(ev_csr_matrix(), 0, 0, 0, 0);
  if (A) MatDestroy(&A);
  const int n = p_n;
  const std::int64_t rstart = p_rstart, rend = rstart + n;
  const std::vector<std::int64_t>& cols = p_cols;
  const size_t ne = cols.size();
  int psize = 1;
  MPI_Comm_size(pcomm, &psize);
  auto owned = std::make_unique<CsrArrays>();  // owned by the matrix once composed with it
  CsrArrays* m = owned.get();
  m->di.assign((size_t)n + 1, 0);
  m->oi.assign((size_t)n + 1, 0);
  m->dj.reserve(ne);
  slot.assign(ne, -1);
  for (int r = 0; r < n; ++r) {
    const PetscInt* b = p_order.data() + p_start[r];
    const PetscInt* e = p_order.data() + p_start[r + 1];
    for (const PetscInt* q = b; q != e;) {
      const std::int64_t c = cols[*q];
      const PetscInt* run = q;  // the entries of one (row, column): summed into one slot
      bool used = c == rstart + r;  // every diagonal
      for (; q != e && cols[*q] == c; ++q) used = used || v[*q] != 0;
      if (!used) continue;
      PetscInt sl;
      if (c >= rstart && c < rend) {
        m->dj.push_back((PetscInt)(c - rstart));
        sl = (PetscInt)m->dj.size() - 1;
      } else {
        m->oj.push_back((PetscInt)c);
        sl = -2 - ((PetscInt)m->oj.size() - 1);  // off-diagonal: -2 - position until nnz_diag is known
      }
      for (const PetscInt* t = run; t != q; ++t) slot[*t] = sl;
    }
    m->di[r + 1] = (PetscInt)m->dj.size();
    m->oi[r + 1] = (PetscInt)m->oj.size();
  }
  nnz_diag = (PetscInt)m->dj.size();
  nnz_off = (PetscInt)m->oj.size();
  for (auto& sl : slot)
    if (sl <= -2) sl = nnz_diag + (-2 - sl);
  m->da.assign(m->dj.size() + 1, 0.0);  // + 1: a valid pointer also for an empty block
  m->oa.assign(m->oj.size() + 1, 0.0);
  m->dj.push_back(0);
  m->oj.push_back(0);
  std::vector<PetscInt> oj_global;  // the off-diagonal columns as given (PETSc makes them local)
  if (psize == 1) {
    if (nnz_off) throw std::logic_error("LinearSystem: a column outside the matrix");
    CPM_PETSC(MatCreateSeqAIJWithArrays(pcomm, n, n, m->di.data(), m->dj.data(), m->da.data(), &A));
  } else {
    oj_global.assign(m->oj.begin(), m->oj.end() - 1);
    CPM_PETSC(MatCreateMPIAIJWithSplitArrays(pcomm, n, n, PETSC_DETERMINE, PETSC_DETERMINE, m->di.data(),
                                             m->dj.data(), m->da.data(), m->oi.data(), m->oj.data(),
                                             m->oa.data(), &A));
  }
  PetscContainer box = nullptr;
  CPM_PETSC(PetscContainerCreate(pcomm, &box));
  CPM_PETSC(PetscContainerSetPointer(box, owned.release()));
  CPM_PETSC(PetscContainerSetUserDestroy(box, destroy_csr_arrays));
  CPM_PETSC(PetscObjectCompose((PetscObject)A, "cpm_csr_arrays", (PetscObject)box));
  CPM_PETSC(PetscContainerDestroy(&box));
  CPM_PETSC(MatSetOption(A, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE));
  CPM_PETSC(MatSetOption(A, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE));  // values_csr's assemblies exchange no stash
  // The matrix must hold the arrays as given: values_csr writes into them by slot. The
  // off-diagonal block's columns are local after assembly, numbered in ascending global order.
  bool ok = true;
  if (psize == 1) {
    PetscScalar* pv = nullptr;
    CPM_PETSC(MatSeqAIJGetArray(A, &pv));
    ok = pv == m->da.data();
    CPM_PETSC(MatSeqAIJRestoreArray(A, &pv));
  } else {
    Mat Ad = nullptr, Ao = nullptr;
    const PetscInt* garray = nullptr;
    CPM_PETSC(MatMPIAIJGetSeqAIJ(A, &Ad, &Ao, &garray));
    PetscScalar *vd = nullptr, *vo = nullptr;
    CPM_PETSC(MatSeqAIJGetArray(Ad, &vd));
    CPM_PETSC(MatSeqAIJGetArray(Ao, &vo));
    ok = vd == m->da.data() && vo == m->oa.data();
    CPM_PETSC(MatSeqAIJRestoreArray(Ad, &vd));
    CPM_PETSC(MatSeqAIJRestoreArray(Ao, &vo));
    const PetscInt* aoj = nullptr;
    PetscInt nr = 0;
    PetscBool done = PETSC_FALSE;
    const PetscInt* aoi = nullptr;
    CPM_PETSC(MatGetRowIJ(Ao, 0, PETSC_FALSE, PETSC_FALSE, &nr, &aoi, &aoj, &done));
    ok = ok && done && nr == n && aoi[n] == nnz_off;
    for (PetscInt u = 0; ok && u < nnz_off; ++u) ok = garray[aoj[u]] == oj_global[u];
    CPM_PETSC(MatRestoreRowIJ(Ao, 0, PETSC_FALSE, PETSC_FALSE, &nr, &aoi, &aoj, &done));
  }
  PetscLogEventEnd(ev_csr_matrix(), 0, 0, 0, 0);
  if (!ok) throw std::logic_error("LinearSystem: the assembled matrix does not hold the CSR pattern as given");
}

// Values in pattern order, summed into the slots of the assembled blocks (duplicates in the
// order given); the matrix's state is raised so that the next KSPSolve sets up its
// preconditioner again.
void LinearSystem::Impl::values_csr(const double* v) {
  bool remake = !A || slot.size() != p_cols.size();
  for (size_t k = 0; k < slot.size() && !remake; ++k) remake = slot[k] < 0 && v[k] != 0;
  if (any_rank(remake, pcomm)) build_csr(v);
  PetscLogEventBegin(ev_csr_values(), 0, 0, 0, 0);
  PetscBool seq = PETSC_FALSE;
  CPM_PETSC(PetscObjectTypeCompare((PetscObject)A, MATSEQAIJ, &seq));
  Mat Ad = A, Ao = nullptr;
  if (!seq) CPM_PETSC(MatMPIAIJGetSeqAIJ(A, &Ad, &Ao, nullptr));
  PetscScalar *ad = nullptr, *ao = nullptr;
  CPM_PETSC(MatSeqAIJGetArray(Ad, &ad));
  std::fill(ad, ad + nnz_diag, 0.0);
  if (Ao) {
    CPM_PETSC(MatSeqAIJGetArray(Ao, &ao));
    std::fill(ao, ao + nnz_off, 0.0);
  }
  for (size_t k = 0; k < slot.size(); ++k) {
    const PetscInt s = slot[k];
    if (s < 0) continue;  // left out: its value is 0 (checked above)
    if (s < nnz_diag) ad[s] += v[k];
    else ao[s - nnz_diag] += v[k];
  }
  CPM_PETSC(MatSeqAIJRestoreArray(Ad, &ad));
  if (Ao) CPM_PETSC(MatSeqAIJRestoreArray(Ao, &ao));
  // The blocks' states rose with the restores; the parallel matrix's rises with an assembly
  // (no stash to exchange, no new nonzeros: a short pass over the rows and one reduction).
  if (!seq) {
    CPM_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
    CPM_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  }
  PetscLogEventEnd(ev_csr_values(), 0, 0, 0, 0);
}

void LinearSystem::set_row_keys(const std::vector<std::int64_t>& keys) { impl_->keys = keys; }

// Gathered mode: every rank's rows, their keys and COO entries go to rank 0, which numbers the
// rows by key (the canonical order, the same at every rank count) and keeps the entries of each
// row in the order its owner gave them. Rank 0 then holds the same system, entry for entry, as a
// 1-rank run would, and solves it with the same options on PETSC_COMM_SELF.
void LinearSystem::set_pattern(int n_rows_local, const std::vector<std::int64_t>& rows,
                               const std::vector<std::int64_t>& cols) {
  auto& m = *impl_;
  if (!m.gather) {
    m.pattern(n_rows_local, rows, cols);
    return;
  }
  if ((int)m.keys.size() != n_rows_local)
    throw std::logic_error("LinearSystem: gathered mode needs set_row_keys for the owned rows");
  int size = 1, rank = 0;
  MPI_Comm_size(m.comm, &size);
  MPI_Comm_rank(m.comm, &rank);
  m.n_entries_local = (int)rows.size();
  m.g_rows.assign(size, 0);
  m.g_ents.assign(size, 0);
  MPI_Gather(&n_rows_local, 1, MPI_INT, m.g_rows.data(), 1, MPI_INT, 0, m.comm);
  MPI_Gather(&m.n_entries_local, 1, MPI_INT, m.g_ents.data(), 1, MPI_INT, 0, m.comm);
  m.g_row_off.assign(size + 1, 0);
  m.g_ent_off.assign(size + 1, 0);
  for (int r = 0; r < size; ++r) {
    m.g_row_off[r + 1] = m.g_row_off[r] + m.g_rows[r];
    m.g_ent_off[r + 1] = m.g_ent_off[r] + m.g_ents[r];
  }
  const int N = m.g_row_off[size], E = m.g_ent_off[size];
  std::vector<std::int64_t> keys(rank == 0 ? N : 0), gr(rank == 0 ? E : 0), gc(rank == 0 ? E : 0);
  MPI_Gatherv(m.keys.data(), n_rows_local, MPI_INT64_T, keys.data(), m.g_rows.data(), m.g_row_off.data(),
              MPI_INT64_T, 0, m.comm);
  MPI_Gatherv(rows.data(), m.n_entries_local, MPI_INT64_T, gr.data(), m.g_ents.data(), m.g_ent_off.data(),
              MPI_INT64_T, 0, m.comm);
  MPI_Gatherv(cols.data(), m.n_entries_local, MPI_INT64_T, gc.data(), m.g_ents.data(), m.g_ent_off.data(),
              MPI_INT64_T, 0, m.comm);
  if (rank != 0) return;
  // Global row g (rank-major, as the owners number them) -> canonical index (rank of its key).
  std::vector<int> by_key(N);
  for (int g = 0; g < N; ++g) by_key[g] = g;
  std::sort(by_key.begin(), by_key.end(), [&](int a, int b) { return keys[a] < keys[b]; });
  m.g_canon.assign(N, 0);
  for (int k = 0; k < N; ++k) m.g_canon[by_key[k]] = k;
  m.g_order.resize(E);
  for (int e = 0; e < E; ++e) m.g_order[e] = e;
  std::stable_sort(m.g_order.begin(), m.g_order.end(),
                   [&](int a, int b) { return m.g_canon[gr[a]] < m.g_canon[gr[b]]; });
  std::vector<std::int64_t> r2(E), c2(E);
  for (int k = 0; k < E; ++k) {
    r2[k] = m.g_canon[gr[m.g_order[k]]];
    c2[k] = m.g_canon[gc[m.g_order[k]]];
  }
  m.pattern(N, r2, c2);
}

void LinearSystem::Impl::gather_rows(const double* local, std::vector<double>& global) const {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const int n = rank == 0 ? g_row_off.back() : 0;
  std::vector<double> byrank(n);
  MPI_Gatherv(local, n_rank_rows(), MPI_DOUBLE, byrank.data(), g_rows.data(), g_row_off.data(), MPI_DOUBLE, 0, comm);
  global.assign(n, 0.0);
  for (int g = 0; g < n; ++g) global[g_canon[g]] = byrank[g];
}

void LinearSystem::Impl::scatter_rows(const std::vector<double>& global, double* local) const {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const int n = rank == 0 ? g_row_off.back() : 0;
  std::vector<double> byrank(n);
  for (int g = 0; g < n; ++g) byrank[g] = global[g_canon[g]];
  MPI_Scatterv(byrank.data(), g_rows.data(), g_row_off.data(), MPI_DOUBLE, local, n_rank_rows(), MPI_DOUBLE, 0,
               comm);
}

void LinearSystem::Impl::values(const double* v, const double* r) {
  if (coo) CPM_PETSC(MatSetValuesCOO(A, v, INSERT_VALUES));
  else values_csr(v);
  rhs(r);
}

void LinearSystem::Impl::rhs(const double* r) {
  PetscScalar* pb;
  CPM_PETSC(VecGetArray(b, &pb));
  for (int i = 0; i < n_local; ++i) pb[i] = r[i];
  CPM_PETSC(VecRestoreArray(b, &pb));
}

void LinearSystem::set_values(const std::vector<double>& values, const std::vector<double>& rhs) {
  auto& m = *impl_;
  if (!m.gather) {
    m.values(values.data(), rhs.data());
    return;
  }
  int rank = 0;
  MPI_Comm_rank(m.comm, &rank);
  std::vector<double> ge(rank == 0 ? m.g_ent_off.back() : 0);
  MPI_Gatherv(values.data(), m.n_entries_local, MPI_DOUBLE, ge.data(), m.g_ents.data(), m.g_ent_off.data(),
              MPI_DOUBLE, 0, m.comm);
  m.gather_rows(rhs.data(), m.g_buf2);
  if (rank != 0) return;
  m.g_buf.resize(ge.size());
  for (size_t k = 0; k < ge.size(); ++k) m.g_buf[k] = ge[m.g_order[k]];
  m.values(m.g_buf.data(), m.g_buf2.data());
}

void LinearSystem::set_rhs(const std::vector<double>& rhs) {
  auto& m = *impl_;
  if (!m.gather) {
    m.rhs(rhs.data());
    return;
  }
  m.gather_rows(rhs.data(), m.g_buf2);
  if (m.solver_rank) m.rhs(m.g_buf2.data());
}

SolveInfo LinearSystem::Impl::solve_here(double* xv) {
  PetscScalar* px;
  CPM_PETSC(VecGetArray(x, &px));
  for (int i = 0; i < n_local; ++i) px[i] = xv[i];
  CPM_PETSC(VecRestoreArray(x, &px));
  CPM_PETSC(VecCopy(x, x0));
  CPM_PETSC(KSPSetOperators(ksp, A, A));
  CPM_PETSC(KSPSolve(ksp, b, x));
  SolveInfo out = info(ksp);
  if (!out.converged()) {
    // Once more from the same initial guess with the fallback preconditioner (collective: the
    // converged reason is the same on every rank). The system stays as it was for a dump.
    if (!fallback) {
      CPM_PETSC(KSPCreate(pcomm, &fallback));
      CPM_PETSC(KSPSetOptionsPrefix(fallback, (prefix + "fallback_").c_str()));
      CPM_PETSC(KSPSetFromOptions(fallback));
    }
    CPM_PETSC(VecCopy(x0, x));
    CPM_PETSC(KSPSetOperators(fallback, A, A));
    CPM_PETSC(KSPSolve(fallback, b, x));
    const SolveInfo second = info(fallback);
    out.failed_reason_text = out.reason_text;
    out.failed_reason = out.reason;
    out.fallback = true;
    out.reason = second.reason;
    out.reason_text = second.reason_text;
    out.residual = second.residual;
    out.iterations += second.iterations;
  }
  const PetscScalar* cx;
  CPM_PETSC(VecGetArrayRead(x, &cx));
  for (int i = 0; i < n_local; ++i) xv[i] = cx[i];
  CPM_PETSC(VecRestoreArrayRead(x, &cx));
  return out;
}

SolveInfo LinearSystem::solve(std::vector<double>& xv) {
  auto& m = *impl_;
  if (!m.gather) return m.solve_here(xv.data());
  m.gather_rows(xv.data(), m.g_buf);
  SolveInfo out;
  // What rank 0's solve says, for every rank: iterations, reason, fallback, the first solve's
  // reason (when it fell back), and the residual, in one message (the integers are exact as doubles).
  double msg[5] = {0, 0, 0, 0, 0};
  MPI_Request req;
  if (m.solver_rank) {
    out = m.solve_here(m.g_buf.data());
    msg[0] = out.iterations;
    msg[1] = out.reason;
    msg[2] = out.fallback ? 1 : 0;
    msg[3] = out.failed_reason;
    msg[4] = out.residual;
    MPI_Ibcast(msg, 5, MPI_DOUBLE, 0, m.comm, &req);
    MPI_Wait(&req, MPI_STATUS_IGNORE);
  } else {
    // The other ranks wait for the serial solve without holding a core: a blocking broadcast
    // busy-polls (Open MPI), which on a machine with fewer cores than ranks takes the core rank 0
    // solves on. Polled with a sleep that grows to 1 ms: at most ~1 ms late on a solve of 10-1000 ms.
    MPI_Ibcast(msg, 5, MPI_DOUBLE, 0, m.comm, &req);
    int done = 0;
    long us = 20;
    for (MPI_Test(&req, &done, MPI_STATUS_IGNORE); !done; MPI_Test(&req, &done, MPI_STATUS_IGNORE)) {
      std::this_thread::sleep_for(std::chrono::microseconds(us));
      us = std::min(2 * us, 1000L);
    }
  }
  m.scatter_rows(m.g_buf, xv.data());
  if (!m.solver_rank) {
    out.iterations = (int)msg[0];
    out.reason = (int)msg[1];
    out.reason_text = KSPConvergedReasons[out.reason];
    out.fallback = msg[2] != 0;
    out.failed_reason = (int)msg[3];
    if (out.fallback) out.failed_reason_text = KSPConvergedReasons[out.failed_reason];
    out.residual = msg[4];
  }
  return out;
}

void LinearSystem::dump(const std::string& path) const {
  auto& m = *impl_;
  if (!m.solver_rank || !m.A) return;
  PetscViewer v;
  CPM_PETSC(PetscViewerBinaryOpen(m.pcomm, path.c_str(), FILE_MODE_WRITE, &v));
  CPM_PETSC(MatView(m.A, v));
  CPM_PETSC(VecView(m.b, v));
  CPM_PETSC(VecView(m.x0, v));
  CPM_PETSC(PetscViewerDestroy(&v));
}

}  // namespace cpm
