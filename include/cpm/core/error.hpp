#pragma once
#include <mpi.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace cpm {

// Bad input: thrown identically on every rank (all ranks parse the same broadcast text), so the
// catch in main is collective. what() is the one-line message: "FILE: key 'K': problem".
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& key, const std::string& msg)
      : std::runtime_error(file + ": key '" + key + "': " + msg) {}
  explicit InputError(const std::string& msg) : std::runtime_error(msg) {}
};

// A run that went wrong (NaN, divergence, escaping particles). Thrown only after a collective
// decision (see any_rank), never from one rank alone inside a collective call.
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Collective: true on every rank if flag is true on any rank.
inline bool any_rank(bool flag, MPI_Comm comm) {
  int in = flag ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, comm);
  return out != 0;
}

// Collective: whether rank 0 can create the file at path (it does, empty). For the dumps a
// failure writes: a full or unwritable folder then costs the dump, not the diagnosis (a
// collective writer's open would fail on some ranks only).
inline bool rank0_can_create(const std::string& path, MPI_Comm comm) {
  int rank = 0, ok = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ok = f != nullptr;
    if (f) std::fclose(f);
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  return ok != 0;
}

// Exit codes (documented in docs/running.md).
constexpr int kExitOk = 0;
constexpr int kExitInput = 2;
constexpr int kExitRunFailure = 3;
constexpr int kExitInternal = 4;

}  // namespace cpm
