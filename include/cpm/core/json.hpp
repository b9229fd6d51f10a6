#pragma once
#include <string>
#include <utility>
#include <vector>

namespace cpm {

// Minimal ordered JSON object writer for summary.json (machine-readable run figures).
class Json {
 public:
  Json& set(const std::string& key, double v);
  Json& set(const std::string& key, long v);
  Json& set(const std::string& key, int v) { return set(key, (long)v); }
  Json& set(const std::string& key, bool v);
  Json& set(const std::string& key, const std::string& v);
  Json& set(const std::string& key, const char* v) { return set(key, std::string(v)); }
  Json& set(const std::string& key, const std::vector<std::string>& v);
  Json& set(const std::string& key, const std::vector<double>& v);
  Json& set(const std::string& key, const Json& obj);
  std::string str(int indent = 0) const;

 private:
  std::vector<std::pair<std::string, std::string>> items_;  // key, raw JSON text
  Json& raw(const std::string& key, const std::string& text);
};

std::string json_quote(const std::string& s);

}  // namespace cpm
