// Strict input validation: unknown keys, wrong types and out-of-range values give one line
// naming the file and the full key.
#include <gtest/gtest.h>

#include "cpm/config/config.hpp"
#include "cpm/core/error.hpp"

using namespace cpm;

static Config make(const std::string& text) { return Config(YAML::Load(text), "case.yaml", ""); }

static std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, UnknownKeyNamesValidKeys) {
  auto msg = error_of([] {
    Config c = make("time: {end: 1, dtt: 2}");
    Config t = c.child("time");
    t.get_double("end", 0);
    t.get_double("dt", 0);
    t.finish();
  });
  EXPECT_NE(msg.find("case.yaml: key 'time.dtt': unknown key"), std::string::npos) << msg;
  EXPECT_NE(msg.find("end, dt"), std::string::npos) << msg;
}

TEST(Config, RangeAndType) {
  EXPECT_NE(error_of([] { make("a: -1").get_double("a", 0, 0.0); }).find("out of range"), std::string::npos);
  EXPECT_NE(error_of([] { make("a: abc").get_double("a", 0); }).find("must be a number"), std::string::npos);
  EXPECT_NE(error_of([] { make("a: [1]").get_vec("a", Vec{}); }).find("list of 2 numbers"), std::string::npos);
  EXPECT_NE(error_of([] { make("a: x").get_string("a", "y", {"y", "z"}); }).find("allowed: y, z"), std::string::npos);
  EXPECT_NE(error_of([] { make("b: 1").require_double("a"); }).find("is required"), std::string::npos);
}

TEST(Config, UsedConfigHasDefaults) {
  Config c = make("time: {end: 1}");
  Config t = c.child("time");
  t.get_double("end", 0);
  t.get_double("dt", 0.5);
  Config q = c.child("cpm");
  q.get_string("weight", "quadratic");
  YAML::Node u = c.used();
  EXPECT_EQ(u["time"]["end"].as<double>(), 1.0);
  EXPECT_EQ(u["time"]["dt"].as<double>(), 0.5);
  EXPECT_EQ(u["cpm"]["weight"].as<std::string>(), "quadratic");
}
