// The strict run-file CSV reader behind plot, compare and render: a cut-short
// last line, NaN and non-numbers are refused with file:line; extra columns and
// a trailing blank line are not.

#include "starling/report/csv_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "starling/common/errors.hpp"
#include "support/test_support.hpp"

namespace starling::report {
namespace {

std::filesystem::path write(const std::string& text) {
  const auto file = test::scratch_dir() / "r.csv";
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

/// Reads every row's columns t and x; returns the error or "".
std::string error_of(const std::string& text) {
  const auto file = write(text);
  try {
    CsvReader in(file, {"t", "x"});
    while (in.next()) {
      in.number(0);
      in.number(1);
    }
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(file.string().size());  // ":LINE: ..."
  }
  return "";
}

TEST(CsvReader, RefusesWhatAWriterNeverWrites) {
  EXPECT_EQ(error_of("t,x\n0,1\n0.1,2"), ":3: the last line has no line end (the file was cut short)");
  EXPECT_EQ(error_of("t,x\n0,1\n0.1,nan\n"), ":3: column \"x\": expected a number, found \"nan\"");
  EXPECT_EQ(error_of("t,x\n0,NaN\n"), ":2: column \"x\": expected a number, found \"NaN\"");
  EXPECT_EQ(error_of("t,x\n0,infinity\n"), ":2: column \"x\": expected a number, found \"infinity\"");
  EXPECT_EQ(error_of("t,x\n0,\n"), ":2: column \"x\": expected a number, found \"\"");
  EXPECT_EQ(error_of("t,x\n0,1,2\n"), ":2: expected 2 fields, found 3");
  EXPECT_EQ(error_of("t,y\n0,1\n"), ":1: missing column \"x\" (header: t,y)");
  EXPECT_EQ(error_of(""), ":1: empty file, expected a header line");
  EXPECT_EQ(error_of("t,x"), ":1: the header has no line end (the file was cut short)");
}

TEST(CsvReader, ToleratesExtraColumnsInfAndABlankLastLine) {
  EXPECT_EQ(error_of("t,x,later\n0,inf,a\n0.1,-inf,b\n\n"), "");
  EXPECT_EQ(error_of("t,x\r\n0,1\r\n"), "");
  CsvReader in(write("later,x,t\nq,2.5,0.25\n"), {"t", "x"});
  ASSERT_TRUE(in.next());
  EXPECT_EQ(in.number(0), 0.25);
  EXPECT_EQ(in.number(1), 2.5);
  EXPECT_EQ(in.line(), 2u);
  EXPECT_FALSE(in.next());
}

}  // namespace
}  // namespace starling::report
