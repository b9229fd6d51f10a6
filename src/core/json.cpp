#include "cpm/core/json.hpp"

#include <cmath>
#include <cstdio>

namespace cpm {

std::string json_quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (c == '\n') {
      o += "\\n";
    } else {
      o += c;
    }
  }
  return o + "\"";
}

static std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

Json& Json::raw(const std::string& key, const std::string& text) {
  for (auto& kv : items_)
    if (kv.first == key) {
      kv.second = text;
      return *this;
    }
  items_.emplace_back(key, text);
  return *this;
}

Json& Json::set(const std::string& k, double v) { return raw(k, num(v)); }
Json& Json::set(const std::string& k, long v) { return raw(k, std::to_string(v)); }
Json& Json::set(const std::string& k, bool v) { return raw(k, v ? "true" : "false"); }
Json& Json::set(const std::string& k, const std::string& v) { return raw(k, json_quote(v)); }
Json& Json::set(const std::string& k, const std::vector<std::string>& v) {
  std::string t = "[";
  for (size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + json_quote(v[i]);
  return raw(k, t + "]");
}
Json& Json::set(const std::string& k, const std::vector<double>& v) {
  std::string t = "[";
  for (size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + num(v[i]);
  return raw(k, t + "]");
}
Json& Json::set(const std::string& k, const Json& obj) { return raw(k, obj.str()); }

std::string Json::str(int indent) const {
  std::string pad(indent + 2, ' '), o = "{\n";
  for (size_t i = 0; i < items_.size(); ++i) {
    std::string v = items_[i].second;
    // Re-indent nested objects.
    std::string vi;
    for (char c : v) {
      vi += c;
      if (c == '\n') vi += std::string(indent + 2, ' ');
    }
    o += pad + json_quote(items_[i].first) + ": " + vi + (i + 1 < items_.size() ? ",\n" : "\n");
  }
  return o + std::string(indent, ' ') + "}";
}

}  // namespace cpm
