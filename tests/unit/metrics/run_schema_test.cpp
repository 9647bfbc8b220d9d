// The run-format schema against docs/FORMATS.md, and the schema's member
// pointers against the Metrics fields they name.

#include "starling/metrics/run_schema.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "starling/report/run_stats.hpp"
#include "support/test_support.hpp"

namespace starling::schema {
namespace {

/// The lines of FORMATS.md's section `## heading`, up to the next `## `.
std::vector<std::string> section(const std::string& heading) {
  std::istringstream in(test::read_text(test::source_path("docs/FORMATS.md")));
  std::vector<std::string> out;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("## ")) inside = line == "## " + heading;
    else if (inside) out.push_back(line);
  }
  return out;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::istringstream in(row.substr(1));
  for (std::string c; std::getline(in, c, '|');) out.push_back(c);
  return out;
}

std::vector<std::string> backticked(const std::string& text) {
  std::vector<std::string> out;
  const std::regex code("`([^`]*)`");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), code); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

/// "name [unit]" for every column of the section's table, in order; a row naming several columns gives each.
std::vector<std::string> documented_columns(const std::string& heading) {
  std::vector<std::string> out;
  for (const std::string& line : section(heading)) {
    if (!line.starts_with("| `")) continue;
    const auto c = cells(line);
    std::string unit = c.at(1);
    unit.erase(0, unit.find_first_not_of(' '));
    unit.erase(unit.find_last_not_of(' ') + 1);
    for (const std::string& name : backticked(c.at(0))) out.push_back(name + " [" + unit + "]");
  }
  return out;
}

std::vector<std::string> schema_columns(std::span<const Column> columns) {
  std::vector<std::string> out;
  for (const Column& c : columns) out.push_back(std::string(c.name) + " [" + std::string(c.unit) + "]");
  return out;
}

/// The header line the section gives in backticks, e.g. `t,x,y,h,vx,vy,vh`.
std::string documented_header(const std::string& heading) {
  for (const std::string& line : section(heading))
    for (const std::string& code : backticked(line))
      if (code.starts_with("t,")) return code;
  return "";
}

TEST(RunSchema, FormatsDocListsTheSchema) {
  const std::pair<const char*, std::span<const Column>> files[] = {
      {"trajectory.csv", kTrajectoryColumns}, {"leader.csv", kLeaderColumns}, {"obstacles.csv", kObstacleColumns}};
  for (const auto& [file, columns] : files) {
    EXPECT_EQ(documented_columns(file), schema_columns(columns)) << file;
    EXPECT_EQ(documented_header(file), header(columns)) << file;
  }
  EXPECT_EQ(documented_columns("metrics.csv"), schema_columns(metrics_columns()));
}

TEST(RunSchema, FormatsDocListsTheSummaryMetricFields) {
  std::vector<std::string> contacts, final_fields;
  for (const std::string& line : section("summary.json")) {
    if (!line.starts_with("| `")) continue;
    const auto c = cells(line);
    for (const std::string& name : backticked(c.at(0)))
      if (name.starts_with("contacts.")) contacts.push_back(name.substr(9));
    if (backticked(c.at(0)) == std::vector<std::string>{"final"}) final_fields = backticked(c.at(1));
  }
  EXPECT_EQ(contacts, names(kSummaryContacts));
  std::vector<std::string> expected_final = {"t"};
  for (std::string_view f : kSummaryFinal) expected_final.emplace_back(f);
  EXPECT_EQ(final_fields, expected_final);
}

TEST(RunSchema, MetricColumnsReadTheFieldTheyName) {
  Metrics m;
  m.order = 0.5, m.safety = 0.25, m.tracking_error = 3, m.altitude_error = -1, m.min_obstacle_clearance = 7;
  m.min_uav_distance = 2, m.obstacle_contacts = 11, m.uav_contacts = 12, m.virtual_zone_uavs = 13, m.evading = 14;
  m.following = 15;
  const std::pair<const char*, double> expected[] = {
      {"order", 0.5},          {"safety", 0.25},         {"tracking_error", 3},     {"altitude_error", -1},
      {"min_obstacle_clearance", 7}, {"min_uav_distance", 2}, {"obstacle_contacts", 11}, {"uav_contacts", 12},
      {"virtual_zone_uavs", 13}, {"evading", 14},         {"following", 15}};
  ASSERT_EQ(std::size(kMetricSeries), std::size(expected));
  for (const auto& [name, v] : expected) {
    ASSERT_NE(find_metric(name), nullptr) << name;
    EXPECT_EQ(find_metric(name)->value(m), v) << name;
  }
}

TEST(RunSchema, SummaryFieldsResolveDottedPaths) {
  EXPECT_EQ(summary_field("safety.min").name, "safety");
  EXPECT_EQ(summary_field("min_obstacle_clearance.mean").unit, "m");
  EXPECT_EQ(summary_field("contacts.uav_contact_steps").name, "uav_contact_steps");
  EXPECT_EQ(summary_field("final.tracking_error").unit, "m");
  EXPECT_EQ(summary_field("final.t").name, "t");
  EXPECT_TRUE(summary_field("safety.median").name.empty());
  EXPECT_TRUE(summary_field("final.evading").name.empty());
  EXPECT_TRUE(summary_field("saftey.min").name.empty());
  EXPECT_TRUE(summary_field("order").name.empty());
}

TEST(RunSchema, ReportMetricsAreSchemaFields) {
  // Every statistic the report takes from summary.json names a field of the schema.
  for (const report::MetricDef& m : report::metric_defs()) {
    if (m.from_summary) {
      EXPECT_FALSE(summary_field(m.key).name.empty()) << m.key;
    }
  }
}

}  // namespace
}  // namespace starling::schema
