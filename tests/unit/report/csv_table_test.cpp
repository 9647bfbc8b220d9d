// Reading recorded CSV files: columns by name, `inf`, and errors that name the
// file, the line and what was expected.

#include "starling/report/csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "starling/common/errors.hpp"
#include "support/test_support.hpp"

namespace starling::report {
namespace {

std::filesystem::path write(const std::string& text) {
  const auto file = test::scratch_dir() / "m.csv";
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

std::string error_of(const std::filesystem::path& file, const std::vector<std::string>& num,
                     const std::vector<std::string>& text = {}) {
  try {
    read_csv_table(file, num, text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ReadsColumnsByNameIgnoringOthers) {
  const auto t = read_csv_table(write("t,extra,x,mode\n0,a,1.5,collective\n0.1,b,inf,evasion\n"), {"x", "t"}, {"mode"});
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.num("t")[1], 0.1);
  EXPECT_EQ(t.num("x")[0], 1.5);
  EXPECT_TRUE(std::isinf(t.num("x")[1]));
  EXPECT_EQ(t.text("mode")[1], "evasion");
}

TEST(CsvTable, ErrorsNameFileLineAndExpectation) {
  const auto f1 = write("t,x\n0,1\n0.1\n");
  EXPECT_EQ(error_of(f1, {"t"}), f1.string() + ":3: expected 2 fields, found 1");
  const auto f2 = write("t,x\n0,1\n0.1,1e\n");
  EXPECT_EQ(error_of(f2, {"t", "x"}), f2.string() + ":3: column \"x\": expected a number, found \"1e\"");
  const auto f3 = write("t,x\n");
  EXPECT_EQ(error_of(f3, {"y"}), f3.string() + ":1: missing column \"y\" (header: t,x)");
  const auto f4 = write("");
  EXPECT_EQ(error_of(f4, {"t"}), f4.string() + ":1: empty file, expected a header line");
  EXPECT_NE(error_of(f4.parent_path() / "absent.csv", {"t"}).find("absent.csv: cannot read"), std::string::npos);
}

}  // namespace
}  // namespace starling::report
