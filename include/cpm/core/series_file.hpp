#pragma once
#include <cstdio>
#include <string>

namespace cpm {

// A CSV time series written while the run goes (gauges, diagnostics, ...), first column = time.
// A fresh run creates it with its header. A restarted run keeps the rows up to the restart time
// and drops the later ones (they belong to the part of the old run after its checkpoint), so
// appending neither duplicates nor loses rows. The file is rewritten through a temporary name.
// Not collective: open it on one rank.
class SeriesFile {
 public:
  SeriesFile() = default;
  ~SeriesFile();
  SeriesFile(const SeriesFile&) = delete;
  SeriesFile& operator=(const SeriesFile&) = delete;
  // restart_time < 0: a fresh file. Returns false if the file cannot be written.
  bool open(const std::string& path, const std::string& header, double restart_time);
  std::FILE* get() { return f_; }
  explicit operator bool() const { return f_ != nullptr; }
  void flush();

 private:
  std::FILE* f_ = nullptr;
};

}  // namespace cpm
