#include "cpm/config/config.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <type_traits>
#include <sstream>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"

namespace cpm {

Config::Config(YAML::Node node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)),
      read_(std::make_shared<std::set<std::string>>()),
      used_(std::make_shared<YAML::Node>(YAML::NodeType::Map)) {
  used_here_.reset(*used_);
  if (node_ && !node_.IsNull() && !node_.IsMap())
    fail("", "must be a mapping of keys to values");
}

std::string Config::full_key(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

void Config::fail(const std::string& key, const std::string& msg) const {
  throw InputError(file_, full_key(key).empty() ? "(top level)" : full_key(key), msg);
}

bool Config::has(const std::string& key) const { return node_ && node_[key].IsDefined(); }

void Config::mark(const std::string& key) {
  read_->insert(full_key(key));
  seen_keys_.push_back(key);
}

// Numbers are kept with 12 significant digits, so used_config.yaml shows 0.1, not
// 0.10000000000000001.
static std::string short_number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

template <class T>
void Config::record(const std::string& key, const T& v) {
  if constexpr (std::is_same_v<T, double>)
    used_here_[key] = short_number(v);
  else
    used_here_[key] = v;
}

YAML::Node Config::scalar(const std::string& key, const char* what) const {
  YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, std::string("must be ") + what);
  return n;
}

static std::string range_text(double min, double max) {
  std::ostringstream s;
  s << "allowed: ";
  if (std::isfinite(min) && std::isfinite(max))
    s << "[" << min << ", " << max << "]";
  else if (std::isfinite(min))
    s << ">= " << min;
  else if (std::isfinite(max))
    s << "<= " << max;
  else
    s << "any number";
  return s.str();
}

double Config::get_double(const std::string& key, double def, double min, double max) {
  mark(key);
  double v = def;
  if (has(key)) {
    YAML::Node n = scalar(key, "a number");
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(key, "must be a finite number");
  }
  if (v < min || v > max) {
    std::ostringstream s;
    s << "value " << v << " out of range (" << range_text(min, max) << ")";
    fail(key, s.str());
  }
  record(key, v);
  return v;
}

double Config::require_double(const std::string& key, double min, double max) {
  if (!has(key)) fail(key, "is required (a number, " + range_text(min, max) + ")");
  return get_double(key, 0, min, max);
}

long Config::get_int(const std::string& key, long def, long min, long max) {
  mark(key);
  long v = def;
  if (has(key)) {
    YAML::Node n = scalar(key, "an integer");
    try {
      v = n.as<long>();
    } catch (const YAML::Exception&) {
      fail(key, "must be an integer, got '" + n.Scalar() + "'");
    }
  }
  if (v < min || v > max) {
    std::ostringstream s;
    s << "value " << v << " out of range (" << range_text((double)min, (double)max) << ")";
    fail(key, s.str());
  }
  record(key, v);
  return v;
}

bool Config::get_bool(const std::string& key, bool def) {
  mark(key);
  bool v = def;
  if (has(key)) {
    YAML::Node n = scalar(key, "true or false");
    try {
      v = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "must be true or false, got '" + n.Scalar() + "'");
    }
  }
  record(key, v);
  return v;
}

static std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

std::string Config::get_string(const std::string& key, const std::string& def,
                               const std::vector<std::string>& allowed) {
  mark(key);
  std::string v = def;
  if (has(key)) v = scalar(key, "a string").Scalar();
  if (!allowed.empty()) {
    bool ok = false;
    for (auto& a : allowed) ok = ok || a == v;
    if (!ok) fail(key, "unknown value '" + v + "' (allowed: " + join(allowed) + ")");
  }
  record(key, v);
  return v;
}

std::string Config::require_string(const std::string& key,
                                   const std::vector<std::string>& allowed) {
  if (!has(key))
    fail(key, allowed.empty() ? "is required" : "is required (one of: " + join(allowed) + ")");
  return get_string(key, "", allowed);
}

Vec Config::get_vec(const std::string& key, const Vec& def) {
  mark(key);
  Vec v = def;
  if (has(key)) {
    YAML::Node n = node_[key];
    if (!n.IsSequence() || n.size() != (size_t)kDim)
      fail(key, "must be a list of " + std::to_string(kDim) + " numbers, e.g. [0.0, 0.5]");
    for (int d = 0; d < kDim; ++d) {
      try {
        v[d] = n[d].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, "must be a list of " + std::to_string(kDim) + " numbers");
      }
      if (!std::isfinite(v[d])) fail(key, "must hold finite numbers");
    }
  }
  YAML::Node out(YAML::NodeType::Sequence);
  for (int d = 0; d < kDim; ++d) out.push_back(short_number(v[d]));
  out.SetStyle(YAML::EmitterStyle::Flow);
  used_here_[key] = out;
  return v;
}

Vec Config::require_vec(const std::string& key) {
  if (!has(key)) fail(key, "is required (a list of " + std::to_string(kDim) + " numbers)");
  return get_vec(key, Vec{});
}

std::vector<double> Config::get_double_list(const std::string& key,
                                            const std::vector<double>& def) {
  mark(key);
  std::vector<double> v = def;
  if (has(key)) {
    YAML::Node n = node_[key];
    if (!n.IsSequence()) fail(key, "must be a list of numbers");
    v.clear();
    for (auto item : n) {
      try {
        v.push_back(item.as<double>());
      } catch (const YAML::Exception&) {
        fail(key, "must be a list of numbers");
      }
      if (!std::isfinite(v.back())) fail(key, "must be a list of finite numbers (no .nan or .inf)");
    }
  }
  YAML::Node out(YAML::NodeType::Sequence);
  for (double x : v) out.push_back(short_number(x));
  out.SetStyle(YAML::EmitterStyle::Flow);
  used_here_[key] = out;
  return v;
}

std::vector<std::string> Config::get_string_list(const std::string& key, const std::vector<std::string>& def,
                                                 const std::vector<std::string>& allowed) {
  mark(key);
  std::vector<std::string> v = def;
  if (has(key)) {
    YAML::Node n = node_[key];
    if (!n.IsSequence()) fail(key, "must be a list of names, e.g. [position, velocity]");
    v.clear();
    for (auto item : n) {
      if (!item.IsScalar()) fail(key, "must be a list of names");
      v.push_back(item.Scalar());
    }
  }
  for (auto& x : v) {
    bool ok = allowed.empty();
    for (auto& a : allowed) ok = ok || a == x;
    if (!ok) fail(key, "unknown value '" + x + "' (allowed: " + join(allowed) + ")");
  }
  YAML::Node out(YAML::NodeType::Sequence);
  for (auto& x : v) out.push_back(x);
  out.SetStyle(YAML::EmitterStyle::Flow);
  used_here_[key] = out;
  return v;
}

Config Config::child(const std::string& key) {
  mark(key);
  YAML::Node n = has(key) ? node_[key] : YAML::Node(YAML::NodeType::Map);
  if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  if (!n.IsMap()) fail(key, "must be a mapping (key: value lines)");
  Config c(n, file_, full_key(key));
  c.read_ = read_;
  if (!used_here_[key] || !used_here_[key].IsMap()) used_here_[key] = YAML::Node(YAML::NodeType::Map);
  c.used_here_.reset(used_here_[key]);
  c.used_ = used_;
  return c;
}

std::vector<Config> Config::child_list(const std::string& key) {
  mark(key);
  std::vector<Config> out;
  if (!has(key)) return out;
  YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "must be a list of mappings (lines starting with '- ')");
  YAML::Node used_seq(YAML::NodeType::Sequence);
  for (size_t i = 0; i < n.size(); ++i) {
    std::string p = full_key(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw InputError(file_, p, "must be a mapping");
    Config c(n[i], file_, p);
    c.read_ = read_;
    c.used_ = used_;
    used_seq.push_back(YAML::Node(YAML::NodeType::Map));
    c.used_here_.reset(used_seq[used_seq.size() - 1]);
    out.push_back(c);
  }
  used_here_[key] = used_seq;
  return out;
}

std::vector<std::pair<std::string, std::string>> Config::free_map(const std::string& key) {
  mark(key);
  std::vector<std::pair<std::string, std::string>> out;
  if (!has(key)) return out;
  YAML::Node n = node_[key];
  if (!n.IsMap()) fail(key, "must be a mapping of option names to values");
  for (auto it : n) {
    if (!it.second.IsScalar())
      throw InputError(file_, full_key(key) + "." + it.first.Scalar(), "must be a single value");
    out.emplace_back(it.first.Scalar(), it.second.Scalar());
    used_here_[key][it.first.Scalar()] = it.second.Scalar();
  }
  return out;
}

void Config::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (auto it : node_) {
    std::string k = it.first.Scalar();
    bool ok = false;
    for (auto& s : seen_keys_) ok = ok || s == k;
    if (!ok) {
      std::vector<std::string> valid;
      for (auto& s : seen_keys_)
        if (std::find(valid.begin(), valid.end(), s) == valid.end()) valid.push_back(s);
      fail(k, "unknown key (valid keys here: " + join(valid) + ")");
    }
  }
}

void Config::expect_keys(const std::vector<std::string>& keys) {
  for (auto& k : keys) allow(k);
  finish();
}

bool read_shared_text(const std::string& file, MPI_Comm comm, std::string& text) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  text.clear();
  int ok = 1;
  if (rank == 0) {
    std::ifstream in(file);
    if (!in) {
      ok = 0;
    } else {
      std::stringstream ss;
      ss << in.rdbuf();
      text = ss.str();
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) return false;
  long n = (long)text.size();
  MPI_Bcast(&n, 1, MPI_LONG, 0, comm);
  text.resize(n);
  MPI_Bcast(text.data(), (int)n, MPI_CHAR, 0, comm);
  return true;
}

Config load_config(const std::string& file, MPI_Comm comm, std::string* text_out) {
  std::string text;
  if (!read_shared_text(file, comm, text))
    throw InputError(file + ": cannot open the input file (does it exist and is it readable?)");
  if (text_out) *text_out = text;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                     ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file + ": the input must be a YAML mapping (key: value lines)");
  return Config(root, file, "");
}

}  // namespace cpm
