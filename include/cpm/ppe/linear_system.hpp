#pragma once
#include <mpi.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace cpm {

struct SolveInfo {
  int iterations = 0;
  double residual = 0;
  int reason = 0;  // PETSc KSPConvergedReason; < 0 means diverged
  std::string reason_text;
  // The default solver failed (with failed_reason_text) and the fallback solver (BoomerAMG
  // strong threshold 0.5, options under <prefix>fallback_) was run from the same initial guess;
  // reason, residual are the fallback's, iterations the sum of both.
  bool fallback = false;
  int failed_reason = 0;
  std::string failed_reason_text;
  bool converged() const { return reason > 0; }
};

// A distributed sparse system (PETSc MatAIJ made on its own CSR arrays, or by PETSc's COO
// assembly with -<prefix>cpm_assembly coo; KSP) under an options prefix such as "ppe_". A solve that does not converge is run once more with a fallback solver (the same
// options with BoomerAMG's strong threshold 0.5, under "ppe_fallback_"). The pattern is set
// once per neighbour rebuild; values every step. PETSc types stay inside the implementation.
//
// Gathered mode (`gather`, cpm.ppe_gather): rank 0 collects the system, numbers its rows by
// the keys given with set_row_keys (the particles' global ids), and solves it alone on
// PETSC_COMM_SELF with the same options; the other ranks wait for the solution. The system and
// so the solution are then the same to the last bit at every rank count: a verification mode
// (the rest of the step is already partition-independent), not a production one.
class LinearSystem {
 public:
  // Collective. Inserts defaults (code defaults overridden by `yaml_options`) into the PETSc
  // options database under the prefix unless the command line already set them.
  LinearSystem(MPI_Comm comm, const std::string& prefix,
               const std::vector<std::pair<std::string, std::string>>& yaml_options, bool gather = false);
  ~LinearSystem();
  LinearSystem(const LinearSystem&) = delete;
  LinearSystem& operator=(const LinearSystem&) = delete;

  // The keys of the owned rows, in row order (unique over all ranks); needed before set_pattern
  // in gathered mode, ignored otherwise.
  void set_row_keys(const std::vector<std::int64_t>& keys);
  // Collective. n_rows_local owned rows; COO (row, col) pairs in global numbering (duplicates
  // are summed). Rows of this rank are [row_begin, row_begin + n_rows_local). With the CSR
  // assembly (the default) the matrix is made at the next set_values, without the entries whose
  // values are all 0 (made anew when a later value lands on one).
  void set_pattern(int n_rows_local, const std::vector<std::int64_t>& rows,
                   const std::vector<std::int64_t>& cols);
  // Collective. Values in pattern order; rhs of the owned rows.
  void set_values(const std::vector<double>& values, const std::vector<double>& rhs);
  // Collective. A new right-hand side for the assembled matrix: the next solve reuses the
  // preconditioner built for it.
  void set_rhs(const std::vector<double>& rhs);
  // Collective. x: initial guess in, solution out (owned rows).
  SolveInfo solve(std::vector<double>& x);
  // The code's default solver options (without the prefix): GMRES + hypre BoomerAMG.
  static std::vector<std::pair<std::string, std::string>> default_options();
  // Collective. Writes the last assembled system (matrix, right-hand side, the initial guess of
  // the last solve) to `path` in PETSc binary format, for replay with cpm_ppe_replay.
  void dump(const std::string& path) const;
  // The options actually in force for this solver (for used_config.yaml / summary).
  std::vector<std::pair<std::string, std::string>> options() const { return options_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<std::pair<std::string, std::string>> options_;
};

}  // namespace cpm
