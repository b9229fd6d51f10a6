#include "cpm/core/series_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace cpm {

SeriesFile::~SeriesFile() {
  if (f_) std::fclose(f_);
}

void SeriesFile::flush() {
  if (f_) std::fflush(f_);
}

bool SeriesFile::open(const std::string& path, const std::string& header, double restart_time) {
  if (restart_time >= 0) {
    std::ifstream in(path);
    if (in) {
      std::string tmp = path + ".tmp", line;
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
      }
      std::rename(tmp.c_str(), path.c_str());
      f_ = std::fopen(path.c_str(), "a");
      return f_ != nullptr;
    }
  }
  f_ = std::fopen(path.c_str(), "w");
  if (f_) {
    std::fputs(header.c_str(), f_);
    std::fflush(f_);
  }
  return f_ != nullptr;
}

}  // namespace cpm
