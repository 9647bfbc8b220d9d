// read_file_text: the bytes of a file exactly, and nothing for a path that
// cannot be read, a directory included (which std::ifstream opens).

#include "starling/common/file_text.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "support/test_support.hpp"

namespace starling {
namespace {

TEST(FileText, GivesTheBytesExactlyAndEmptyForAnEmptyFile) {
  const auto dir = test::scratch_dir();
  const std::string bytes("a\r\nb\0c\xff", 7);
  std::ofstream(dir / "f.bin", std::ios::binary) << bytes;
  std::ofstream(dir / "empty.txt");
  EXPECT_EQ(read_file_text(dir / "f.bin"), bytes);
  EXPECT_EQ(read_file_text(dir / "empty.txt"), "");
}

TEST(FileText, NothingForAMissingFileOrADirectory) {
  const auto dir = test::scratch_dir();
  EXPECT_FALSE(read_file_text(dir / "missing.yaml").has_value());
  EXPECT_FALSE(read_file_text(dir).has_value());
}

}  // namespace
}  // namespace starling
