#pragma once
#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace cpm {

// A parallel HDF5 file (MPI-IO). Writing goes to PATH.tmp, renamed to PATH by close(), so a run
// killed at any moment never leaves a half-written file under the final name. Datasets are
// global [n_global, ncomp] arrays; each rank writes its slab of rows by hyperslab, collectively.
// Every method is collective.
class H5File {
 public:
  enum class Mode { Write, Read };
  H5File(const std::string& path, Mode mode, MPI_Comm comm);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  // Rows [offset, offset + n_local) of a global dataset with n_global rows.
  void write(const std::string& name, const double* data, long n_local, int ncomp);
  void write(const std::string& name, const std::int64_t* data, long n_local);
  void attr(const std::string& name, double v);
  void attr(const std::string& name, const std::string& v);
  void attr(const std::string& name, const std::vector<double>& v);

  bool has(const std::string& name) const;
  long rows(const std::string& name) const;
  int columns(const std::string& name) const;
  // Reads rows [first, first + n) of a dataset.
  std::vector<double> read_real(const std::string& name, long first, long n, int ncomp) const;
  std::vector<std::int64_t> read_int(const std::string& name, long first, long n) const;
  double attr_double(const std::string& name) const;
  std::string attr_string(const std::string& name) const;
  std::vector<double> attr_doubles(const std::string& name) const;
  std::vector<std::string> dataset_names() const;

  // Closes and (when writing) renames PATH.tmp to PATH.
  void close();

 private:
  MPI_Comm comm_;
  std::string path_, tmp_;
  Mode mode_;
  hid_t file_ = -1;
  void write_any(const std::string& name, hid_t type, const void* data, long n_local, int ncomp);
};

}  // namespace cpm
