#pragma once
#include <yaml-cpp/yaml.h>
#include <mpi.h>

#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cpm/core/types.hpp"

namespace cpm {

// A view of one YAML mapping with strict validation. Every get_* records the key it read, with
// the value used (default filled in); finish() rejects any key that was never read, naming the
// valid ones. Errors throw InputError with "FILE: key 'a.b.c': what is wrong (what is allowed)".
// Not collective: every rank parses the same broadcast text and so fails identically.
class Config {
 public:
  Config(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  double get_double(const std::string& key, double def,
                    double min = -std::numeric_limits<double>::infinity(),
                    double max = std::numeric_limits<double>::infinity());
  double require_double(const std::string& key,
                        double min = -std::numeric_limits<double>::infinity(),
                        double max = std::numeric_limits<double>::infinity());
  long get_int(const std::string& key, long def, long min = std::numeric_limits<long>::min(),
               long max = std::numeric_limits<long>::max());
  bool get_bool(const std::string& key, bool def);
  std::string get_string(const std::string& key, const std::string& def,
                         const std::vector<std::string>& allowed = {});
  std::string require_string(const std::string& key, const std::vector<std::string>& allowed = {});
  Vec get_vec(const std::string& key, const Vec& def);
  Vec require_vec(const std::string& key);
  std::vector<std::string> get_string_list(const std::string& key, const std::vector<std::string>& def,
                                           const std::vector<std::string>& allowed = {});
  std::vector<double> get_double_list(const std::string& key, const std::vector<double>& def);

  // A child mapping. The returned Config shares this one's record of used values.
  Config child(const std::string& key);
  // Items of a sequence of mappings (e.g. walls, blocks).
  std::vector<Config> child_list(const std::string& key);
  // All (key, scalar-as-string) pairs of a mapping whose keys are free (e.g. ppe options).
  std::vector<std::pair<std::string, std::string>> free_map(const std::string& key);

  // Throws if the mapping has keys that were never read (or allowed).
  void finish() const;
  // Declares keys as valid without reading them (listed by finish's message).
  void allow(const std::string& key) { seen_keys_.push_back(key); }
  // Throws at once on a key outside `keys` (so a misspelt section is named before the checks
  // that its absence would trip); the keys become valid for finish().
  void expect_keys(const std::vector<std::string>& keys);

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const;
  const std::string& file() const { return file_; }
  std::string full_key(const std::string& key) const;

  // The configuration as read, with defaults filled in (for used_config.yaml).
  YAML::Node used() const { return *used_; }

 private:
  YAML::Node node_;
  std::string file_, path_;
  std::shared_ptr<std::set<std::string>> read_;
  std::shared_ptr<YAML::Node> used_;
  YAML::Node used_here_;
  std::vector<std::string> seen_keys_;
  void mark(const std::string& key);
  YAML::Node scalar(const std::string& key, const char* what) const;
  template <class T>
  void record(const std::string& key, const T& v);
};

// Collective: rank 0 reads FILE and broadcasts the text; every rank parses it. A missing or
// unparsable file throws InputError on every rank.
Config load_config(const std::string& file, MPI_Comm comm, std::string* text = nullptr);

// Collective: rank 0 reads the whole file and broadcasts it; false on every rank if it cannot.
bool read_shared_text(const std::string& file, MPI_Comm comm, std::string& text);

}  // namespace cpm
