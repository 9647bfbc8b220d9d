// `starling report`'s Markdown table of an aggregate.csv: identity columns up
// to `runs`, incomplete groups, the success interval in percent, empty cells,
// significant digits, and refusals with the file.

#include <gtest/gtest.h>

#include <fstream>

#include "starling/common/errors.hpp"
#include "starling/sweep/report_table.hpp"
#include "support/test_support.hpp"

namespace starling::sweep {
namespace {

std::filesystem::path write_aggregate(const std::string& text) {
  const auto file = test::scratch_dir("report_table") / "aggregate.csv";
  std::ofstream(file) << text;
  return file;
}

const char* kHeader =
    "scenario,controller,radio.loss,runs,complete,successes,success_rate,success_ci_low,success_ci_high,"
    "safety.min.n,safety.min.mean,safety.min.std,safety.min.ci_low,safety.min.ci_high\n";

TEST(ReportTable, RowsHoldIdentityRunsSuccessAndFigureIntervals) {
  const auto file = write_aggregate(std::string(kHeader) +
                                    "s1,starling,0.1,30,30,27,0.9,0.7434,0.9654,30,0.987654,0.01,0.98312,0.99219\n"
                                    "s1,olfati_saber,,30,28,0,0,0,0.1135,1,0.5,,,\n");
  EXPECT_EQ(aggregate_table(file, {"safety.min"}, 3),
            "| scenario | controller | radio.loss | runs | success rate [95% CI] | safety.min [95% CI] |\n"
            "|---|---|---|---|---|---|\n"
            "| s1 | starling | 0.1 | 30 | 90% [74, 97] | 0.988 [0.983, 0.992] |\n"
            "| s1 | olfati_saber | - | 28/30 complete | 0% [0, 11] | 0.5 |\n");
  EXPECT_NE(aggregate_table(file, {"safety.min"}, 5).find("0.98765 [0.98312, 0.99219]"), std::string::npos);
}

TEST(ReportTable, RefusesAFigureTheFileDoesNotHoldAndAnEmptyTable) {
  const auto file = write_aggregate(kHeader);
  try {
    aggregate_table(file, {"order.mean"}, 3);
    FAIL() << "accepted a figure that is not in the file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": no figure 'order.mean'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(aggregate_table(file, {"safety.min"}, 3), InputError);  // no rows
  EXPECT_THROW(aggregate_table(file.parent_path() / "missing.csv", {"safety.min"}, 3), InputError);
}

TEST(ReportTable, AMalformedCellIsRefusedWithItsLine) {
  const auto file = write_aggregate(std::string(kHeader) + "s1,starling,0.1,30,30,27,x,0.7,0.9,30,1,0,1,1\n");
  try {
    aggregate_table(file, {"safety.min"}, 3);
    FAIL() << "accepted a non-numeric success rate";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace starling::sweep
