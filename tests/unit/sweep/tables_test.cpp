// Rows and group statistics of the sweep tables: flattening summary.json,
// success, failed runs and empty cells in the aggregate, the row round trip
// used by resume and MPI.

#include <gtest/gtest.h>

#include "starling/sweep/run_row.hpp"
#include "starling/sweep/tables.hpp"

namespace starling::sweep {
namespace {

RunRow complete_row(double safety, int uav_contact_steps, const char* clearance) {
  nlohmann::ordered_json summary = {
      {"format_version", 1}, {"scenario", "s"}, {"seed", 3}, {"steps", 80}, {"complete", true},
      {"safety", {{"min", safety}, {"mean", 1.0}}},
      {"min_obstacle_clearance", {{"min", clearance ? nlohmann::ordered_json(std::stod(clearance)) : nlohmann::ordered_json()}}},
      {"contacts", {{"uav_contact_steps", uav_contact_steps}}}};
  return row_from_summary(summary, RowStatus::complete, "", 0.5);
}

TEST(SweepTables, SummaryIsFlattenedInOrderWithoutIdentityFields) {
  const RunRow row = complete_row(1.0, 0, "2.5");
  std::vector<std::string> names;
  for (const auto& [k, v] : row.figures) names.push_back(k);
  EXPECT_EQ(names, (std::vector<std::string>{"steps", "safety.min", "safety.mean", "min_obstacle_clearance.min",
                                             "contacts.uav_contact_steps"}));
  EXPECT_EQ(*row.figure("steps"), "80");
  EXPECT_EQ(*row.figure("safety.min"), "1");
  EXPECT_EQ(*row.figure("min_obstacle_clearance.min"), "2.5");
  EXPECT_TRUE(row.success());
  EXPECT_FALSE(complete_row(0.98, 0, "2.5").success());
  EXPECT_FALSE(complete_row(1.0, 2, "2.5").success());
  EXPECT_EQ(*complete_row(1.0, 0, nullptr).figure("min_obstacle_clearance.min"), "");  // null -> empty cell
}

TEST(SweepTables, GroupStatisticsSkipFailedRunsAndEmptyCells) {
  const std::vector<RunRow> rows = {complete_row(1.0, 0, "2"), complete_row(0.5, 0, nullptr), complete_row(1.0, 0, "4"),
                                    row_from_summary({}, RowStatus::error, "cannot place, UAVs", 0.1)};
  EXPECT_EQ(rows[3].message, "cannot place; UAVs");  // commas never reach a CSV cell
  const auto columns = figure_columns(rows);
  std::vector<const RunRow*> group;
  for (const auto& r : rows) group.push_back(&r);
  const GroupStats g = group_stats(group, columns);
  EXPECT_EQ(g.runs, 4u);
  EXPECT_EQ(g.complete, 3u);
  EXPECT_EQ(g.successes, 2u);
  const std::size_t safety = 1, clearance = 3;
  ASSERT_EQ(columns[safety], "safety.min");
  ASSERT_EQ(columns[clearance], "min_obstacle_clearance.min");
  EXPECT_EQ(g.figures[safety].n, 3u);
  EXPECT_DOUBLE_EQ(g.figures[safety].mean, 2.5 / 3.0);
  EXPECT_EQ(g.figures[clearance].n, 2u);  // the null is left out
  EXPECT_DOUBLE_EQ(g.figures[clearance].mean, 3.0);
  // The success rate counts every run of the group, failed ones as failures.
  const std::string cells = aggregate_cells(g);
  EXPECT_EQ(cells.substr(0, 12), "4,3,2,0.5,0.");
}

TEST(SweepTables, RowsSurviveTheJsonRoundTripByteForByte) {
  RunRow row = complete_row(0.1 + 0.2, 1, "1e-300");
  row.worker = "rank 2";
  const RunRow back = row_from_json(nlohmann::ordered_json::parse(row_to_json(row).dump()));
  EXPECT_EQ(back.figures, row.figures);
  EXPECT_EQ(back.status, row.status);
  EXPECT_EQ(back.worker, "rank 2");
  EXPECT_EQ(*back.figure("safety.min"), "0.30000000000000004");
}

}  // namespace
}  // namespace starling::sweep
