#include "cpm/core/timer.hpp"

#include <mpi.h>
#include <petscsys.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

namespace cpm {
namespace {
struct Phase {
  std::string name;
  PetscLogEvent event;
  double accumulated = 0;
  double started = 0;
  long count = 0;
};
std::vector<Phase>& phases() {
  static std::vector<Phase> p;
  return p;
}
PetscClassId phase_class() {
  static PetscClassId id = 0;
  if (id == 0) PetscClassIdRegister("cpm", &id);
  return id;
}
}  // namespace

double wall_time() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double resident_mib() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  long size = 0, resident = 0;
  const int got = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  return got == 2 ? (double)resident * (double)sysconf(_SC_PAGESIZE) / (1024.0 * 1024.0) : 0.0;
}

double peak_resident_mib() {
  struct rusage u;
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return std::max((double)u.ru_maxrss / 1024.0, resident_mib());  // kilobytes on Linux
}

PhaseId register_phase(const std::string& name) {
  auto& p = phases();
  for (size_t i = 0; i < p.size(); ++i)
    if (p[i].name == name) return static_cast<PhaseId>(i);
  Phase ph;
  ph.name = name;
  PetscLogEventRegister(name.c_str(), phase_class(), &ph.event);
  p.push_back(ph);
  return static_cast<PhaseId>(p.size() - 1);
}

void phase_begin(PhaseId id) {
  auto& ph = phases()[id];
  ph.started = wall_time();
  PetscLogEventBegin(ph.event, 0, 0, 0, 0);
}

void phase_end(PhaseId id) {
  auto& ph = phases()[id];
  PetscLogEventEnd(ph.event, 0, 0, 0, 0);
  ph.accumulated += wall_time() - ph.started;
  ++ph.count;
}

std::vector<std::string> phase_names() {
  std::vector<std::string> n;
  for (auto& p : phases()) n.push_back(p.name);
  return n;
}

std::vector<PhaseTime> phase_times(MPI_Comm comm) {
  auto& p = phases();
  std::vector<double> loc(p.size()), mn(p.size()), mx(p.size());
  for (size_t i = 0; i < p.size(); ++i) loc[i] = p[i].accumulated;
  MPI_Allreduce(loc.data(), mn.data(), (int)p.size(), MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(loc.data(), mx.data(), (int)p.size(), MPI_DOUBLE, MPI_MAX, comm);
  std::vector<PhaseTime> out;
  for (size_t i = 0; i < p.size(); ++i) out.push_back({p[i].name, loc[i], mn[i], mx[i], p[i].count});
  return out;
}

}  // namespace cpm
