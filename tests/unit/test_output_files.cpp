// Files written earlier are never lost or cut short by a write that fails (full disk, a folder
// that cannot be written): the atomic writer keeps the old file, and a restarted series keeps
// its rows. A write is made to fail by putting a directory where its temporary file would go.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cpm/core/series_file.hpp"

using namespace cpm;
namespace fs = std::filesystem;

static std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

static std::string fresh_dir(const std::string& name) {
  const std::string d = (fs::temp_directory_path() / ("cpm_test_output_files_" + name)).string();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A fresh series with rows t = 0, 0.1, ..., 0.4 (value k at row k).
static void write_five_rows(const std::string& path, const std::string& header) {
  SeriesFile f;
  ASSERT_TRUE(f.open(path, header, -1));
  for (int k = 0; k <= 4; ++k) std::fprintf(f.get(), "%.9f,%d\n", 0.1 * k, k);
  f.flush();
}

TEST(OutputFiles, AtomicWriteReplacesAndKeepsOldOnFailure) {
  const std::string d = fresh_dir("atomic"), path = d + "/summary.json";
  ASSERT_TRUE(write_file_atomically(path, "old\n"));
  EXPECT_EQ(slurp(path), "old\n");
  ASSERT_TRUE(write_file_atomically(path, "new\n"));
  EXPECT_EQ(slurp(path), "new\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  fs::create_directories(path + ".tmp");  // the temporary cannot be opened
  EXPECT_FALSE(write_file_atomically(path, "lost\n"));
  EXPECT_EQ(slurp(path), "new\n");
  EXPECT_FALSE(write_file_atomically(d + "/no/such/folder/x.json", "x"));
  fs::remove_all(d);
}

TEST(OutputFiles, SeriesRestartTruncatesAfterRestartTime) {
  const std::string d = fresh_dir("series"), path = d + "/gauges.csv";
  write_five_rows(path, "# head\ntime,E1\n");
  {
    SeriesFile f;  // restart from t = 0.2: rows after it belong to the lost part of the old run
    ASSERT_TRUE(f.open(path, "# head\ntime,E1\n", 0.2));
    std::fprintf(f.get(), "%.9f,%d\n", 0.3, 30);
    f.flush();
  }
  EXPECT_EQ(slurp(path), "# head\ntime,E1\n0.000000000,0\n0.100000000,1\n0.200000000,2\n0.300000000,30\n");
  fs::remove_all(d);
}

TEST(OutputFiles, SeriesRestartThatCannotRewriteKeepsTheRows) {
  const std::string d = fresh_dir("series_fail"), path = d + "/gauges.csv";
  write_five_rows(path, "time,E1\n");
  const std::string before = slurp(path);
  fs::create_directories(path + ".tmp");
  SeriesFile f;
  EXPECT_FALSE(f.open(path, "time,E1\n", 0.2));
  EXPECT_FALSE((bool)f);
  EXPECT_EQ(slurp(path), before);
  fs::remove_all(d);
}
