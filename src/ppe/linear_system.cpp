#include "cpm/ppe/linear_system.hpp"

#include "cpm/core/error.hpp"

#include <petscksp.h>

#include <stdexcept>

#include "cpm/core/log.hpp"

namespace cpm {

#define CPM_PETSC(call)                                                              \
  do {                                                                               \
    PetscErrorCode ierr_ = (call);                                                   \
    if (ierr_) throw std::runtime_error(std::string("PETSc error in ") + #call);     \
  } while (0)

struct LinearSystem::Impl {
  MPI_Comm comm;
  std::string prefix;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr, x0 = nullptr;
  KSP ksp = nullptr;
  KSP fallback = nullptr;  // made on the first failed solve (prefix <prefix>fallback_)
  int n_local = -1;
  void make_ksp();
  SolveInfo info(KSP k) const;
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
                           const std::vector<std::pair<std::string, std::string>>& yaml_options)
    : impl_(std::make_unique<Impl>()) {
  impl_->comm = comm;
  impl_->prefix = prefix;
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
  // The fallback solver: the same options with BoomerAMG's strong threshold raised to 0.5
  // (fewer, stronger connections), under <prefix>fallback_ so that the command line can change it
  // on its own. A density-correction system of the 5 mm breakwater flume (t = 2.96 s) broke
  // GMRES down after 150 iterations with the default threshold and converged in 11 with 0.5.
  std::vector<std::pair<std::string, std::string>> fb = options_;
  bool has_threshold = false;
  for (auto& o : fb)
    if (o.first == "pc_hypre_boomeramg_strong_threshold") {
      o.second = "0.5";
      has_threshold = true;
    }
  if (!has_threshold) fb.push_back({"pc_hypre_boomeramg_strong_threshold", "0.5"});
  insert_defaults(prefix + "fallback_", fb);
  impl_->make_ksp();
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
  CPM_PETSC(KSPCreate(comm, &ksp));
  CPM_PETSC(KSPSetOptionsPrefix(ksp, prefix.c_str()));
  CPM_PETSC(KSPSetFromOptions(ksp));
}

LinearSystem::~LinearSystem() = default;

void LinearSystem::set_pattern(int n_rows_local, const std::vector<std::int64_t>& rows,
                               const std::vector<std::int64_t>& cols) {
  auto& m = *impl_;
  if (m.A) MatDestroy(&m.A);
  CPM_PETSC(MatCreate(m.comm, &m.A));
  CPM_PETSC(MatSetSizes(m.A, n_rows_local, n_rows_local, PETSC_DETERMINE, PETSC_DETERMINE));
  CPM_PETSC(MatSetType(m.A, MATAIJ));
  std::vector<PetscInt> r(rows.begin(), rows.end()), c(cols.begin(), cols.end());
  CPM_PETSC(MatSetPreallocationCOO(m.A, (PetscCount)r.size(), r.data(), c.data()));
  // Collective: the vectors and the KSP are PETSc objects of the whole communicator, so they are
  // made anew on every rank when any rank's row count changed (at 3 ranks or more one rank's
  // count may change while another's does not).
  if (any_rank(n_rows_local != m.n_local, m.comm)) {
    if (m.b) VecDestroy(&m.b);
    if (m.x) VecDestroy(&m.x);
    if (m.x0) VecDestroy(&m.x0);
    CPM_PETSC(MatCreateVecs(m.A, &m.x, &m.b));
    CPM_PETSC(VecDuplicate(m.x, &m.x0));
    m.n_local = n_rows_local;
    m.make_ksp();  // a KSP cannot change its operator's local sizes
  }
}

void LinearSystem::set_values(const std::vector<double>& values, const std::vector<double>& rhs) {
  auto& m = *impl_;
  CPM_PETSC(MatSetValuesCOO(m.A, values.data(), INSERT_VALUES));
  PetscScalar* pb;
  CPM_PETSC(VecGetArray(m.b, &pb));
  for (int i = 0; i < m.n_local; ++i) pb[i] = rhs[i];
  CPM_PETSC(VecRestoreArray(m.b, &pb));
}

void LinearSystem::set_rhs(const std::vector<double>& rhs) {
  auto& m = *impl_;
  PetscScalar* pb;
  CPM_PETSC(VecGetArray(m.b, &pb));
  for (int i = 0; i < m.n_local; ++i) pb[i] = rhs[i];
  CPM_PETSC(VecRestoreArray(m.b, &pb));
}

SolveInfo LinearSystem::solve(std::vector<double>& xv) {
  auto& m = *impl_;
  PetscScalar* px;
  CPM_PETSC(VecGetArray(m.x, &px));
  for (int i = 0; i < m.n_local; ++i) px[i] = xv[i];
  CPM_PETSC(VecRestoreArray(m.x, &px));
  CPM_PETSC(VecCopy(m.x, m.x0));
  CPM_PETSC(KSPSetOperators(m.ksp, m.A, m.A));
  CPM_PETSC(KSPSolve(m.ksp, m.b, m.x));
  SolveInfo info = m.info(m.ksp);
  if (!info.converged()) {
    // Once more from the same initial guess with the fallback preconditioner (collective: the
    // converged reason is the same on every rank). The system stays as it was for a dump.
    if (!m.fallback) {
      CPM_PETSC(KSPCreate(m.comm, &m.fallback));
      CPM_PETSC(KSPSetOptionsPrefix(m.fallback, (m.prefix + "fallback_").c_str()));
      CPM_PETSC(KSPSetFromOptions(m.fallback));
    }
    CPM_PETSC(VecCopy(m.x0, m.x));
    CPM_PETSC(KSPSetOperators(m.fallback, m.A, m.A));
    CPM_PETSC(KSPSolve(m.fallback, m.b, m.x));
    const SolveInfo second = m.info(m.fallback);
    info.failed_reason_text = info.reason_text;
    info.fallback = true;
    info.reason = second.reason;
    info.reason_text = second.reason_text;
    info.residual = second.residual;
    info.iterations += second.iterations;
  }
  const PetscScalar* cx;
  CPM_PETSC(VecGetArrayRead(m.x, &cx));
  for (int i = 0; i < m.n_local; ++i) xv[i] = cx[i];
  CPM_PETSC(VecRestoreArrayRead(m.x, &cx));
  return info;
}

void LinearSystem::dump(const std::string& path) const {
  auto& m = *impl_;
  if (!m.A) return;
  PetscViewer v;
  CPM_PETSC(PetscViewerBinaryOpen(m.comm, path.c_str(), FILE_MODE_WRITE, &v));
  CPM_PETSC(MatView(m.A, v));
  CPM_PETSC(VecView(m.b, v));
  CPM_PETSC(VecView(m.x0, v));
  CPM_PETSC(PetscViewerDestroy(&v));
}

}  // namespace cpm
