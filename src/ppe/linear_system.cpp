#include "cpm/ppe/linear_system.hpp"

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
  Vec b = nullptr, x = nullptr;
  KSP ksp = nullptr;
  int n_local = -1;
  void make_ksp();
  ~Impl() {
    if (A) MatDestroy(&A);
    if (b) VecDestroy(&b);
    if (x) VecDestroy(&x);
    if (ksp) KSPDestroy(&ksp);
  }
};

LinearSystem::LinearSystem(MPI_Comm comm, const std::string& prefix,
                           const std::vector<std::pair<std::string, std::string>>& yaml_options)
    : impl_(std::make_unique<Impl>()) {
  impl_->comm = comm;
  impl_->prefix = prefix;
  std::vector<std::pair<std::string, std::string>> opts = {
      {"ksp_type", "gmres"}, {"ksp_gmres_restart", "50"}, {"ksp_rtol", "1e-8"},
      {"ksp_atol", "1e-12"}, {"ksp_max_it", "500"}, {"pc_type", "hypre"},
      {"pc_hypre_type", "boomeramg"}, {"ksp_initial_guess_nonzero", "true"}};
  for (auto& kv : yaml_options) {
    bool found = false;
    for (auto& o : opts)
      if (o.first == kv.first) {
        o.second = kv.second;
        found = true;
      }
    if (!found) opts.push_back(kv);
  }
  for (auto& o : opts) {
    std::string name = "-" + prefix + o.first;
    PetscBool set = PETSC_FALSE;
    PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set);
    if (!set) PetscOptionsSetValue(nullptr, name.c_str(), o.second.c_str());
    char buf[256] = {0};
    PetscBool has = PETSC_FALSE;
    PetscOptionsGetString(nullptr, nullptr, name.c_str(), buf, sizeof(buf), &has);
    options_.push_back({o.first, has ? std::string(buf) : o.second});
  }
  impl_->make_ksp();
}

void LinearSystem::Impl::make_ksp() {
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
  if (n_rows_local != m.n_local) {
    if (m.b) VecDestroy(&m.b);
    if (m.x) VecDestroy(&m.x);
    CPM_PETSC(MatCreateVecs(m.A, &m.x, &m.b));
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

SolveInfo LinearSystem::solve(std::vector<double>& xv) {
  auto& m = *impl_;
  PetscScalar* px;
  CPM_PETSC(VecGetArray(m.x, &px));
  for (int i = 0; i < m.n_local; ++i) px[i] = xv[i];
  CPM_PETSC(VecRestoreArray(m.x, &px));
  CPM_PETSC(KSPSetOperators(m.ksp, m.A, m.A));
  CPM_PETSC(KSPSolve(m.ksp, m.b, m.x));
  SolveInfo info;
  KSPConvergedReason reason;
  CPM_PETSC(KSPGetConvergedReason(m.ksp, &reason));
  PetscInt its;
  CPM_PETSC(KSPGetIterationNumber(m.ksp, &its));
  PetscReal res;
  CPM_PETSC(KSPGetResidualNorm(m.ksp, &res));
  info.iterations = (int)its;
  info.residual = (double)res;
  info.reason = (int)reason;
  info.reason_text = KSPConvergedReasons[reason];
  const PetscScalar* cx;
  CPM_PETSC(VecGetArrayRead(m.x, &cx));
  for (int i = 0; i < m.n_local; ++i) xv[i] = cx[i];
  CPM_PETSC(VecRestoreArrayRead(m.x, &cx));
  return info;
}

}  // namespace cpm
