#pragma once
#include <mpi.h>

#include <string>
#include <vector>

namespace cpm {

// Named phases backed by PetscLogEvent, so -log_view shows them per rank. PETSc types stay out of
// this header. A phase is registered only by the part that uses it, so a scene that does not need
// a part has no phase of it in the breakdown.
using PhaseId = int;

// Not collective. Registers (or finds) a phase by name.
PhaseId register_phase(const std::string& name);
void phase_begin(PhaseId id);
void phase_end(PhaseId id);
// Names of all registered phases, in registration order.
std::vector<std::string> phase_names();
// Collective: seconds spent in each phase on this rank, then min and max over ranks.
struct PhaseTime {
  std::string name;
  double local = 0, min = 0, max = 0;
  long count = 0;
};
std::vector<PhaseTime> phase_times(MPI_Comm comm);

class ScopedPhase {
 public:
  explicit ScopedPhase(PhaseId id) : id_(id) { phase_begin(id_); }
  ~ScopedPhase() { phase_end(id_); }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  PhaseId id_;
};

double wall_time();

// Not collective. This process's resident memory now and its peak so far, in MiB (Linux:
// /proc/self/statm and getrusage; 0 where the system does not tell).
double resident_mib();
double peak_resident_mib();

}  // namespace cpm
