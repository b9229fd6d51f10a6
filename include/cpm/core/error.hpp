#pragma once
#include <mpi.h>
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

// Exit codes (documented in docs/running.md).
constexpr int kExitOk = 0;
constexpr int kExitInput = 2;
constexpr int kExitRunFailure = 3;
constexpr int kExitInternal = 4;

}  // namespace cpm
