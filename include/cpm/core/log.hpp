#pragma once
#include <mpi.h>
#include <cstdarg>
#include <string>

namespace cpm {

// Not collective: prints on rank 0 of MPI_COMM_WORLD only.
void log_info(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
// Not collective: prints on the calling rank, prefixed with its rank.
void log_rank(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string strprintf(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

int world_rank();
int world_size();

}  // namespace cpm
