#include "cpm/core/series_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cpm/core/log.hpp"

namespace cpm {

SeriesFile::~SeriesFile() {
  if (f_) std::fclose(f_);
}

void SeriesFile::flush() {
  if (!f_) return;
  // A full disk shows as a stream error: say so once (the run goes on; its checkpoints and
  // summary are written through temporary names and checked on their own).
  if ((std::fflush(f_) != 0 || std::ferror(f_)) && !warned_) {
    warned_ = true;
    log_rank("cpm: warning: cannot write %s (%s): its rows from here on are lost", path_.c_str(),
             std::strerror(errno));
  }
}

bool SeriesFile::open(const std::string& path, const std::string& header, double restart_time) {
  path_ = path;
  if (restart_time >= 0) {
    std::ifstream in(path);
    if (in) {
      std::string tmp = path + ".tmp", line;
      bool written = false;
      {
        std::ofstream out(tmp);
        while (std::getline(in, line)) {
          char* end = nullptr;
          double t = std::strtod(line.c_str(), &end);
          const bool data = end != line.c_str() && (*end == ',' || *end == '\0');
          // Times are printed with 9 decimals or 9 significant digits: the checkpoint step's own
          // row may read up to 5e-9 |t| later than restart_time, and the next row is a step away.
          if (!data || t <= restart_time + 1e-9 + 1e-8 * std::fabs(restart_time)) out << line << "\n";
        }
        out.close();
        written = (bool)out;
      }
      // A short copy (full disk) never replaces the series: the earlier rows are kept as they were.
      if (!written) {
        std::remove(tmp.c_str());
        log_rank("cpm: warning: cannot rewrite %s for the restart (%s): kept as it was, no rows added",
                 path.c_str(), std::strerror(errno));
        return false;
      }
      std::rename(tmp.c_str(), path.c_str());
      f_ = std::fopen(path.c_str(), "a");
      if (!f_) log_rank("cpm: warning: cannot append to %s (%s): no rows added", path.c_str(), std::strerror(errno));
      return f_ != nullptr;
    }
  }
  f_ = std::fopen(path.c_str(), "w");
  if (f_) {
    std::fputs(header.c_str(), f_);
    std::fflush(f_);
  } else {
    log_rank("cpm: warning: cannot write %s (%s): this series is not recorded", path.c_str(), std::strerror(errno));
  }
  return f_ != nullptr;
}

bool write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  bool ok = false;
  {
    std::ofstream f(tmp);
    f << text;
    f.close();
    ok = (bool)f;
  }
  if (ok && std::rename(tmp.c_str(), path.c_str()) == 0) return true;
  const int err = errno;
  std::remove(tmp.c_str());
  log_rank("cpm: warning: cannot write %s (%s): the previous version, if any, is kept", path.c_str(), std::strerror(err));
  return false;
}

}  // namespace cpm
