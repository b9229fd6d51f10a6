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
  // restart_time < 0: a fresh file. Returns false if the file cannot be written (on a restart
  // the old file is then left as it was).
  bool open(const std::string& path, const std::string& header, double restart_time);
  std::FILE* get() { return f_; }
  explicit operator bool() const { return f_ != nullptr; }
  // Flushes; warns once (on this rank) if the stream has failed, e.g. on a full disk.
  void flush();

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  bool warned_ = false;
};

// Writes text to path through path.tmp and a rename, so that a reader sees the old file or the
// new one, never a part. If the temporary cannot be written in full (full disk, unwritable
// folder) it is removed, the old file is kept, a warning names the file, and false is returned.
// Not collective.
bool write_file_atomically(const std::string& path, const std::string& text);

}  // namespace cpm
