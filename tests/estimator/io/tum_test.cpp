#include "estimator/io/tum.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "gf_tum_" + name; }

std::string writeText(const std::string& name, const std::string& text) {
  std::string path = tempPath(name);
  std::ofstream(path) << text;
  return path;
}

/// Expect readTum to throw an InputError whose message holds "path:line" and `what`.
void expectError(const std::string& name, const std::string& text, int line,
                 const std::string& what, TumOrder order = TumOrder::Lenient) {
  const std::string path = writeText(name, text);
  try {
    readTum(path, order);
    ADD_FAILURE() << name << ": no error thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

const char* kGood = "1.0 0 0 0 0 0 0 1\n";

TEST(Tum, ReadsCommentsBlankLinesAndNormalisesNearUnitQuaternions) {
  const std::string path = writeText("ok.tum",
                                     "# timestamp tx ty tz qx qy qz qw\n"
                                     "\n"
                                     "  # indented comment\n"
                                     "0.5 1 2 3 0 0 0 1\n"
                                     "0.75\t-1.5e-1 2 3 0 0 0.0004 1.0003\n");
  const auto traj = readTum(path);
  ASSERT_EQ(traj.size(), 2u);
  EXPECT_DOUBLE_EQ(traj[0].t, 0.5);
  EXPECT_DOUBLE_EQ(traj[0].T.p.x(), 1.0);
  EXPECT_DOUBLE_EQ(traj[1].T.p.x(), -0.15);
  EXPECT_NEAR(traj[1].T.q.norm(), 1.0, 1e-15);
  EXPECT_GT(traj[1].T.q.z(), 0.0);
}

TEST(Tum, WriteReadRoundTripIsExact) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 10.0);
  std::vector<StampedPose> in;
  for (int i = 0; i < 200; ++i) {
    StampedPose sp;
    sp.t = 1.7e9 + 0.033 * i;
    sp.T = Pose(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)),
                Eigen::Vector3d(n(rng), n(rng), n(rng)));
    in.push_back(sp);
  }
  const std::string path = tempPath("roundtrip.tum");
  writeTum(path, in);
  const auto out = readTum(path);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_NEAR(out[i].t, in[i].t, 1e-6);  // 9 decimals at 1.7e9 s: double resolution ~2e-7
    EXPECT_EQ(out[i].T.p, in[i].T.p);
    EXPECT_NEAR((out[i].T.q.coeffs() - in[i].T.q.coeffs()).norm(), 0.0, 1e-15);
  }
}

TEST(Tum, TimestampsKeepNineDecimals) {
  const std::string path = tempPath("ns.tum");
  writeTum(path, {{12.123456789, Pose()}, {12.123456790, Pose()}});
  const auto out = readTum(path);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[1].t - out[0].t, 1e-9, 1e-12);
}

TEST(Tum, WrongColumnCount) {
  expectError("cols7.tum", std::string(kGood) + "2.0 0 0 0 0 0 1\n", 2, "expected 8 numbers");
  expectError("cols9.tum", std::string("#c\n") + kGood + "2.0 0 0 0 0 0 0 1 5\n", 3, "got 9");
  EXPECT_FALSE(::testing::Test::HasFailure());
}

TEST(Tum, NotANumber) {
  expectError("word.tum", "1.0 0 zero 0 0 0 0 1\n", 1, "column 'ty': expected a number");
  expectError("suffix.tum", "1.0 0 0 0 0 0 0 1x\n", 1, "column 'qw'");
  expectError("comma.tum", "1.0,0,0,0,0,0,0,1\n", 1, "expected 8 numbers");
  EXPECT_FALSE(::testing::Test::HasFailure());
}

TEST(Tum, NanAndInf) {
  expectError("nan.tum", std::string(kGood) + "2.0 nan 0 0 0 0 0 1\n", 2, "finite");
  expectError("inf.tum", "inf 0 0 0 0 0 0 1\n", 1, "column 't': expected a finite");
  EXPECT_FALSE(::testing::Test::HasFailure());
}

TEST(Tum, NonUnitQuaternion) {
  expectError("quat.tum", std::string(kGood) + "2.0 0 0 0 0 0 0 1.01\n", 2, "unit quaternion");
  expectError("quat0.tum", "2.0 0 0 0 0 0 0 0\n", 1, "unit quaternion");
  EXPECT_FALSE(::testing::Test::HasFailure());
}

TEST(Tum, StrictRejectsUnsortedAndDuplicateTimestamps) {
  expectError("unsorted.tum", std::string(kGood) + "0.5 0 0 0 0 0 0 1\n", 2, "not sorted", TumOrder::Strict);
  expectError("dup.tum", std::string(kGood) + "\n1.0 0 0 0 0 0 0 1\n", 3,
              "duplicate timestamp 1 (same as line 1)", TumOrder::Strict);
  EXPECT_FALSE(::testing::Test::HasFailure());
}

// A real file (TUM RGB-D fr2/desk's ground truth has one stamp twice with two poses): sorted,
// the first of a duplicate kept (what evo's association matches), each case said with file:line.
TEST(Tum, LenientSortsKeepsTheFirstDuplicateAndSaysSo) {
  const std::string path = writeText("messy.tum",
                                     "# t tx ty tz qx qy qz qw\n"
                                     "0.0 0 0 0 0 0 0 1\n"
                                     "2.0 2 0 0 0 0 0 1   # trailing comment\n"
                                     "  1.0\t1  0 0 0 0 0 1 \r\n"
                                     "# a comment in the middle\n"
                                     "2.0 99 0 0 0 0 0 1\n"
                                     "3.0 3 0 0 0 0 0 1\n");
  std::vector<std::string> warnings;
  const auto traj = readTum(path, TumOrder::Lenient, &warnings);
  ASSERT_EQ(traj.size(), 4u);
  for (std::size_t i = 0; i < traj.size(); ++i) {
    EXPECT_DOUBLE_EQ(traj[i].t, double(i));
    EXPECT_DOUBLE_EQ(traj[i].T.p.x(), double(i)) << i;  // 99 (the second 2.0) dropped
  }
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find(path + ":4: 1 row(s) earlier"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find(path + ":6: duplicate timestamp 2 (first at line 3); the first is kept"),
            std::string::npos)
      << warnings[1];
  std::vector<std::string> none;
  EXPECT_EQ(readTum(writeText("clean.tum", "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"), TumOrder::Lenient, &none).size(), 2u);
  EXPECT_TRUE(none.empty());
}

TEST(Tum, EmptyFile) {
  expectError("empty.tum", "", 1, "no poses");
  expectError("comments.tum", "# a\n# b\n\n", 3, "no poses");
  EXPECT_FALSE(::testing::Test::HasFailure());
}

TEST(Tum, MissingFileNamesThePath) {
  const std::string path = tempPath("does_not_exist.tum");
  try {
    readTum(path);
    ADD_FAILURE() << "no error thrown";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(Tum, WriteRejectsNonFinite) {
  StampedPose bad;
  bad.T.p.x() = NAN;
  EXPECT_THROW(writeTum(tempPath("bad_out.tum"), {bad}), std::runtime_error);
  std::ifstream f(tempPath("bad_out.tum"));
  EXPECT_FALSE(f.good());  // nothing written
}

}  // namespace
}  // namespace gf
