// AtomicOfstream / TumWriter (issue #13, atomic outputs): an interrupted write leaves the old
// file or none, never a half-written one; the streamed TUM file equals writeTum's.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "estimator/io/atomic_file.hpp"
#include "estimator/io/atomic_stream.hpp"
#include "estimator/io/tum_writer.hpp"

namespace gf {
namespace {
namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string scratch(const std::string& name) {
  const std::string p = ::testing::TempDir() + "/atomic_stream_" + name;
  std::remove(p.c_str());
  std::remove((p + ".tmp").c_str());
  return p;
}

TEST(AtomicOfstream, DestroyedWithoutCommitLeavesTheOldFile) {
  const std::string p = scratch("old.txt");
  std::ofstream(p) << "old\n";
  {
    AtomicOfstream out(p);
    out.stream() << "new, half written";
    EXPECT_TRUE(fs::exists(p + ".tmp"));
    EXPECT_EQ(slurp(p), "old\n");  // never touched while writing
  }                                // interrupted: no commit
  EXPECT_EQ(slurp(p), "old\n");
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST(AtomicOfstream, DestroyedWithoutCommitLeavesNoFile) {
  const std::string p = scratch("none.txt");
  try {
    AtomicOfstream out(p);
    out.stream() << "partial";
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST(AtomicOfstream, CommitReplacesTheFile) {
  const std::string p = scratch("replace.txt");
  std::ofstream(p) << "old\n";
  AtomicOfstream out(p);
  out.stream() << "new\n";
  out.commit();
  out.commit();  // second call: nothing
  EXPECT_TRUE(out.committed());
  EXPECT_EQ(slurp(p), "new\n");
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST(AtomicOfstream, UnopenableFileThrows) {
  EXPECT_THROW(AtomicOfstream("/nonexistent_dir_gf/x.txt"), std::runtime_error);
}

TEST(WriteFileAtomically, ThrowingWriterLeavesTheOldFile) {
  const std::string p = scratch("callback.txt");
  std::ofstream(p) << "old\n";
  EXPECT_THROW(writeFileAtomically(p, [](std::ostream& o) {
                 o << "half";
                 throw std::runtime_error("interrupted");
               }),
               std::runtime_error);
  EXPECT_EQ(slurp(p), "old\n");
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST(TumWriter, SameBytesAsWriteTum) {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 50; ++i) {
    StampedPose sp;
    sp.t = 0.001 * i + 1e-10 * i * i;
    sp.T.p = Eigen::Vector3d(0.1 * i, -1.0 / (i + 1), 1e-7 * i);
    sp.T.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    poses.push_back(sp);
  }
  const std::string a = scratch("a.tum"), b = scratch("b.tum");
  writeTum(a, poses);
  TumWriter w(b);
  for (const auto& p : poses) w.add(p);
  EXPECT_FALSE(fs::exists(b));  // only the temporary file until commit
  w.commit();
  EXPECT_EQ(w.size(), poses.size());
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_EQ(readTum(b).size(), poses.size());
}

TEST(TumWriter, NonFiniteThrows) {
  TumWriter w(scratch("nan.tum"));
  StampedPose sp;
  sp.T.p.x() = std::nan("");
  EXPECT_THROW(w.add(sp), std::runtime_error);
}

}  // namespace
}  // namespace gf
