#include "cpm/io/h5file.hpp"

#include <cstdio>
#include <stdexcept>

#include "cpm/core/error.hpp"

namespace cpm {

namespace {
// Collective: an HDF5 call of a parallel file may fail on one rank only (a full disk); every rank
// then throws together, so that none is left in the next collective call and the file's
// destructor closes it on all of them.
void check(herr_t e, const std::string& what, MPI_Comm comm) {
  if (any_rank(e < 0, comm)) throw std::runtime_error("HDF5 error: " + what);
}

// Collective transfer of rows [first, first + n) between a dataset and a contiguous buffer.
void transfer_rows(hid_t dset, hid_t fspace, int rank_ds, hid_t type, long first, long n, int ncomp,
                   void* buf, bool write, const std::string& name, MPI_Comm comm) {
  hsize_t start[2] = {(hsize_t)first, 0}, count[2] = {(hsize_t)n, (hsize_t)ncomp};
  hid_t mspace = H5Screate_simple(rank_ds, count, nullptr);
  if (n > 0) {
    H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
  } else {
    H5Sselect_none(fspace);
    H5Sselect_none(mspace);
  }
  hid_t dxpl = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE);
  herr_t e = write ? H5Dwrite(dset, type, mspace, fspace, dxpl, buf) : H5Dread(dset, type, mspace, fspace, dxpl, buf);
  check(e, (write ? "writing " : "reading ") + name, comm);
  H5Pclose(dxpl);
  H5Sclose(mspace);
}
}  // namespace

H5File::H5File(const std::string& path, Mode mode, MPI_Comm comm)
    : comm_(comm), path_(path), tmp_(path + ".tmp"), mode_(mode) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  if (mode == Mode::Write)
    file_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  else
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  if (any_rank(file_ < 0, comm)) {
    file_ = -1;  // not closed: a close on the ranks that did open it alone would not return
    throw std::runtime_error("cannot " + std::string(mode == Mode::Write ? "create " : "open ") + path);
  }
}

H5File::~H5File() {
  if (file_ >= 0) H5Fclose(file_);
}

void H5File::close() {
  if (file_ < 0) return;
  const herr_t flushed = H5Fflush(file_, H5F_SCOPE_GLOBAL);
  const herr_t closed = H5Fclose(file_);
  file_ = -1;
  if (mode_ == Mode::Write) {
    // The metadata goes out at the close: a file whose flush or close failed on any rank is
    // incomplete, and is not renamed over (or taken for) a good one. The reduction also waits
    // for every rank's close before rank 0 renames.
    const bool failed = any_rank(flushed < 0 || closed < 0, comm_);
    int rank;
    MPI_Comm_rank(comm_, &rank);
    int ok = 1;
    if (rank == 0) ok = failed ? (std::remove(tmp_.c_str()), 0) : std::rename(tmp_.c_str(), path_.c_str()) == 0;
    if (failed) throw std::runtime_error("HDF5: cannot complete " + tmp_ + " (flush or close failed; disk full?)");
    MPI_Bcast(&ok, 1, MPI_INT, 0, comm_);
    if (!ok) throw std::runtime_error("cannot rename " + tmp_ + " to " + path_);
  }
}

void H5File::write_any(const std::string& name, hid_t type, const void* data, long n_local, int ncomp) {
  long off = 0, n_global = 0;
  MPI_Exscan(&n_local, &off, 1, MPI_LONG, MPI_SUM, comm_);
  int rank;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) off = 0;
  MPI_Allreduce(&n_local, &n_global, 1, MPI_LONG, MPI_SUM, comm_);
  hsize_t dims[2] = {(hsize_t)n_global, (hsize_t)ncomp};
  const int rank_ds = ncomp == 1 ? 1 : 2;
  hid_t fspace = H5Screate_simple(rank_ds, dims, nullptr);
  hid_t dset = H5Dcreate2(file_, name.c_str(), type, fspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  check(dset < 0 ? -1 : 0, "cannot create dataset " + name, comm_);
  // An empty dataset (a part's series before its first entry) is created, not written: HDF5
  // fails a transfer into storage of size zero.
  if (n_global > 0)
    transfer_rows(dset, fspace, rank_ds, type, off, n_local, ncomp, const_cast<void*>(data), true, name, comm_);
  H5Sclose(fspace);
  H5Dclose(dset);
}

void H5File::write(const std::string& name, const double* data, long n_local, int ncomp) {
  write_any(name, H5T_NATIVE_DOUBLE, data, n_local, ncomp);
}
void H5File::write(const std::string& name, const std::int64_t* data, long n_local) {
  write_any(name, H5T_NATIVE_INT64, data, n_local, 1);
}

void H5File::attr(const std::string& name, double v) { attr(name, std::vector<double>{v}); }

void H5File::attr(const std::string& name, const std::vector<double>& v) {
  hsize_t n = v.size();
  hid_t sp = n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL);
  hid_t a = H5Acreate2(file_, name.c_str(), H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
  if (n) check(H5Awrite(a, H5T_NATIVE_DOUBLE, v.data()), "attribute " + name, comm_);
  H5Aclose(a);
  H5Sclose(sp);
}

void H5File::attr(const std::string& name, const std::string& v) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, v.size() + 1);
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(file_, name.c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(a, t, v.c_str()), "attribute " + name, comm_);
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}

bool H5File::has(const std::string& name) const { return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0; }

long H5File::rows(const std::string& name) const {
  hid_t d = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
  if (d < 0) throw std::runtime_error("HDF5: no dataset " + name + " in " + path_);
  hid_t s = H5Dget_space(d);
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(s, dims, nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return (long)dims[0];
}

int H5File::columns(const std::string& name) const {
  hid_t d = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
  hid_t s = H5Dget_space(d);
  int nd = H5Sget_simple_extent_ndims(s);
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(s, dims, nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return nd == 1 ? 1 : (int)dims[1];
}

namespace {
void read_rows(hid_t file, const std::string& name, hid_t type, long first, long n, int ncomp, void* out,
               MPI_Comm comm) {
  hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (d < 0) throw std::runtime_error("HDF5: no dataset " + name);
  hid_t fs = H5Dget_space(d);
  if (H5Sget_simple_extent_npoints(fs) > 0)  // every rank sees the same size: skipped by all or none
    transfer_rows(d, fs, H5Sget_simple_extent_ndims(fs), type, first, n, ncomp, out, false, name, comm);
  H5Sclose(fs);
  H5Dclose(d);
}
}  // namespace

std::vector<double> H5File::read_real(const std::string& name, long first, long n, int ncomp) const {
  std::vector<double> v((size_t)n * ncomp + 1);
  read_rows(file_, name, H5T_NATIVE_DOUBLE, first, n, ncomp, v.data(), comm_);
  v.resize((size_t)n * ncomp);
  return v;
}

std::vector<std::int64_t> H5File::read_int(const std::string& name, long first, long n) const {
  std::vector<std::int64_t> v((size_t)n + 1);
  read_rows(file_, name, H5T_NATIVE_INT64, first, n, 1, v.data(), comm_);
  v.resize(n);
  return v;
}

std::vector<double> H5File::attr_doubles(const std::string& name) const {
  hid_t a = H5Aopen(file_, name.c_str(), H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("HDF5: no attribute " + name + " in " + path_);
  hid_t s = H5Aget_space(a);
  hssize_t n = H5Sget_simple_extent_npoints(s);
  std::vector<double> v(n > 0 ? n : 0);
  if (n > 0) H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
  H5Sclose(s);
  H5Aclose(a);
  return v;
}

double H5File::attr_double(const std::string& name) const {
  auto v = attr_doubles(name);
  if (v.empty()) throw std::runtime_error("HDF5: empty attribute " + name);
  return v[0];
}

std::string H5File::attr_string(const std::string& name) const {
  hid_t a = H5Aopen(file_, name.c_str(), H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("HDF5: no attribute " + name + " in " + path_);
  hid_t t = H5Aget_type(a);
  size_t n = H5Tget_size(t);
  std::string s(n, '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

std::vector<std::string> H5File::dataset_names() const {
  std::vector<std::string> out;
  H5G_info_t info;
  H5Gget_info(file_, &info);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char buf[256];
    H5Lget_name_by_idx(file_, ".", H5_INDEX_NAME, H5_ITER_INC, i, buf, sizeof buf, H5P_DEFAULT);
    out.push_back(buf);
  }
  return out;
}

}  // namespace cpm
