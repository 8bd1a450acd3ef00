#include "swarmplan/maps/Parameters.hpp"

#include <gtest/gtest.h>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {
namespace {

struct Sample {
  double speed = 0.35;
  int count = 3;
  bool flag = false;
  std::string label = "a";
  void describe(ParameterTable& t, const std::string& p) {
    t.add(p + "speed", &speed, "m/s", "speed", 0.0, 1.0);
    t.add(p + "count", &count, "", "count", 1, 10);
    t.add(p + "flag", &flag, "a flag");
    t.add(p + "label", &label, "a label");
  }
};

TEST(Parameters, SetWritesThroughToTheStruct) {
  Sample s;
  ParameterTable t;
  s.describe(t, "x.");
  t.set("x.speed", "0.5");
  t.set("x.count", "7");
  t.set("x.flag", "yes");
  t.set("x.label", "hello world");
  EXPECT_DOUBLE_EQ(s.speed, 0.5);
  EXPECT_EQ(s.count, 7);
  EXPECT_TRUE(s.flag);
  EXPECT_EQ(s.label, "hello world");
  t.set("x.flag", "off");
  EXPECT_FALSE(s.flag);
  EXPECT_TRUE(t.has("x.speed"));
  EXPECT_FALSE(t.has("speed"));
  EXPECT_EQ(t.entries().size(), 4u);
}

TEST(Parameters, GetRoundTripsDoubles) {
  Sample s;
  ParameterTable t;
  s.describe(t, "");
  s.speed = 0.1 + 0.2;  // not representable in short decimal
  const std::string text = t.get("speed");
  const double before = s.speed;
  t.set("speed", text);
  EXPECT_EQ(s.speed, before);
  EXPECT_EQ(t.get("count"), "3");
  EXPECT_EQ(t.get("flag"), "false");
  EXPECT_EQ(t.get("label"), "a");
}

TEST(Parameters, RejectsOutOfRangeAndKeepsTheOldValue) {
  Sample s;
  ParameterTable t;
  s.describe(t, "");
  try {
    t.set("speed", "1.5");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("speed"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(s.speed, 0.35);
  EXPECT_THROW(t.set("count", "0"), InputError);
  EXPECT_THROW(t.set("speed", "nan"), InputError);
}

TEST(Parameters, RejectsMalformedValues) {
  Sample s;
  ParameterTable t;
  s.describe(t, "");
  EXPECT_THROW(t.set("speed", "fast"), InputError);
  EXPECT_THROW(t.set("speed", "0.5m"), InputError);
  EXPECT_THROW(t.set("count", "2.5"), InputError);
  EXPECT_THROW(t.set("flag", "maybe"), InputError);
}

TEST(Parameters, UnknownNamesAreTyped) {
  Sample s;
  ParameterTable t;
  s.describe(t, "");
  EXPECT_THROW(t.set("sped", "0.1"), UnknownNameError);
  EXPECT_THROW((void)t.get("sped"), UnknownNameError);
}

TEST(Parameters, SplitAssignment) {
  const auto [name, value] = splitAssignment("sonar.noise_sigma=0.01");
  EXPECT_EQ(name, "sonar.noise_sigma");
  EXPECT_EQ(value, "0.01");
  EXPECT_EQ(splitAssignment("a=b=c").second, "b=c");
  EXPECT_THROW((void)splitAssignment("novalue"), InputError);
  EXPECT_THROW((void)splitAssignment("=3"), InputError);
}

}  // namespace
}  // namespace swarmplan
