// Bag reader inputs found by fuzz/rosbag_fuzz.cpp (issue #13) and the structural check that
// fixes them: a corrupt bag is an InputError with the byte offset, never a huge allocation or a
// read past the file inside rosbag_storage.
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"
#include "interop/ros/bag_check.hpp"
#include "interop/ros/bag_import.hpp"
#include "test_bags.hpp"

namespace gf::ros_interop {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string writeBytes(const std::string& name, const std::string& bytes) {
  const std::string path = testing::tempDir("bag_fuzz") + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string inputErrorOf(const std::string& path) {
  try {
    BagReader reader(path, testing::smallCalibration());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kSeed = GF_TEST_DATA_DIR "/fuzz/corpus/rosbag/office3_tiny.bag";

// Found in the first 60 s: a connection record's header length of 1.1 GB made
// rosbag::Bag::readHeader allocate that much (libFuzzer out-of-memory).
TEST(BagFuzzRegression, HugeRecordLength) {
  const std::string err = inputErrorOf(GF_TEST_DATA_DIR "/tests/interop/ros/fuzz_inputs/rosbag_huge_record_length.bag");
  EXPECT_NE(err.find("corrupt ROS bag"), std::string::npos) << err;
  EXPECT_NE(err.find("byte "), std::string::npos) << err;
}

TEST(BagCheck, SeedBagsPass) {
  EXPECT_NO_THROW(checkBagStructure(kSeed));
  EXPECT_NO_THROW(checkBagStructure(GF_TEST_DATA_DIR "/fuzz/corpus/rosbag/office3_tiny_lz4.bag"));
  BagReader reader(kSeed, testing::smallCalibration());
  Measurement m;
  int n = 0;
  while (reader.next(m)) ++n;
  EXPECT_GT(n, 30);
}

TEST(BagCheck, TruncatedBagAndBadMagic) {
  const std::string seed = readAll(kSeed);
  ASSERT_GT(seed.size(), 1000u);
  for (std::size_t cut : {std::size_t(20), std::size_t(200), seed.size() / 2, seed.size() - 3}) {
    const std::string err = inputErrorOf(writeBytes("cut.bag", seed.substr(0, cut)));
    EXPECT_NE(err.find("corrupt ROS bag"), std::string::npos) << cut << ": " << err;
  }
  EXPECT_NE(inputErrorOf(writeBytes("v12.bag", "#ROSBAG V1.2\n")).find("expected '#ROSBAG V2.0'"), std::string::npos);
}

TEST(BagCheck, EveryLengthFieldCorruptedIsAnInputError) {
  // The 4-byte length right after the magic (the bag header record), set to huge values.
  std::string bag = readAll(kSeed);
  for (std::uint32_t v : {0xFFFFFFFFu, 0x7FFFFFFFu, 0x00100000u}) {
    std::memcpy(bag.data() + 13, &v, 4);
    const std::string err = inputErrorOf(writeBytes("len.bag", bag));
    EXPECT_NE(err.find("byte 13"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace gf::ros_interop
