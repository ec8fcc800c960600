#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/params.h"

using morphplan::InputError;
using morphplan::Params;

namespace {

Params parse(const std::string& text) {
  return Params(YAML::Load(text), "cfg.yaml: block");
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Params, ReadsTypedValuesAndDefaults) {
  const Params p = parse("a: 1.5\nb: 3\nc: true\nd: hello\ne: [1, 2, 3]\n");
  EXPECT_DOUBLE_EQ(p.getDouble("a", 0.0), 1.5);
  EXPECT_EQ(p.getInt("b", 0), 3);
  EXPECT_TRUE(p.getBool("c", false));
  EXPECT_EQ(p.getString("d", ""), "hello");
  EXPECT_EQ(p.getVector3("e", Eigen::Vector3d::Zero()), Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(p.getDouble("missing", 7.0), 7.0);
  EXPECT_NO_THROW(p.finish());
}

TEST(Params, UnknownKeysAreNamed) {
  const Params p = parse("max_vel: 2\nmax_vell: 3\nfoo: 1\n");
  p.getDouble("max_vel", 1.0);
  const std::string msg = messageOf([&] { p.finish(); });
  EXPECT_NE(msg.find("cfg.yaml: block"), std::string::npos) << msg;
  EXPECT_NE(msg.find("max_vell"), std::string::npos) << msg;
  EXPECT_NE(msg.find("foo"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("max_vel,"), std::string::npos) << msg;
}

TEST(Params, RejectsWrongTypesNaNAndRanges) {
  const Params p = parse("a: abc\nb: .nan\nc: -1\nd: 2.5\ne: [1, 2]\nf: maybe\ng: 99\n");
  EXPECT_NE(messageOf([&] { p.getDouble("a", 0); }).find("block.a: expected a number"), std::string::npos);
  EXPECT_NE(messageOf([&] { p.getDouble("b", 0); }).find("finite"), std::string::npos);
  EXPECT_NE(messageOf([&] { p.getPositive("c", 1); }).find("> 0"), std::string::npos);
  EXPECT_NE(messageOf([&] { p.getInt("d", 0); }).find("integer"), std::string::npos);
  EXPECT_NE(messageOf([&] { p.getVector3("e", Eigen::Vector3d::Zero()); }).find("[x, y, z]"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { p.getBool("f", false); }).find("true or false"), std::string::npos);
  EXPECT_NE(messageOf([&] { p.getInt("g", 0, 0, 10); }).find("[0, 10]"), std::string::npos);
  EXPECT_NE(messageOf([&] {
              p.getChoice("f", "x", {"x", "y"});
            }).find("expected one of: x, y"),
            std::string::npos);
}

TEST(Params, NonMappingIsAnError) {
  EXPECT_THROW(Params(YAML::Load("[1, 2]"), "ctx"), InputError);
  EXPECT_NO_THROW(Params(YAML::Node(), "ctx"));
}

TEST(Params, ChildKeysAreTrackedSeparately) {
  const Params p = parse("inner: {x: 1, y: 2}\n");
  const Params inner = p.child("inner");
  inner.getDouble("x", 0);
  EXPECT_NO_THROW(p.finish());
  const std::string msg = messageOf([&] { inner.finish(); });
  EXPECT_NE(msg.find("block.inner: unknown key(s): y"), std::string::npos) << msg;
}

// Regression: a child of a missing key used to throw yaml-cpp's InvalidNode ("internal error")
// instead of behaving as an empty mapping.
TEST(Params, ChildOfMissingKeyIsEmpty) {
  const Params p = parse("a: 1\n");
  p.getDouble("a", 0);
  const Params missing = p.child("limits");
  EXPECT_DOUBLE_EQ(missing.getDouble("max_vel", 2.0), 2.0);
  EXPECT_NO_THROW(missing.finish());
}
