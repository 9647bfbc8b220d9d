// The resume store: a stored row is reused only for the same run id and
// fingerprint and a result status; damaged or stale files are ignored.

#include <gtest/gtest.h>

#include <fstream>

#include "starling/sweep/result_store.hpp"
#include "support/test_support.hpp"

namespace starling::sweep {
namespace {

RunSpec spec(const std::string& id, const std::string& fingerprint) {
  RunSpec r;
  r.id = id;
  r.fingerprint = fingerprint;
  r.seed = 4;
  return r;
}

RunRow row(RowStatus status) {
  return row_from_summary({{"steps", 80}, {"safety", {{"min", 0.5}}}}, status, status == RowStatus::complete ? "" : "x", 1.0);
}

TEST(ResultStore, ReusesOnlyMatchingResults) {
  const auto dir = test::scratch_dir();
  const ResultStore store(dir);
  store.create();
  const RunSpec run = spec("00000000000000aa", "fp1");
  EXPECT_FALSE(store.load(run).has_value());
  store.save(run, row(RowStatus::complete));
  ASSERT_TRUE(store.load(run).has_value());
  EXPECT_EQ(store.load(run)->figures, row(RowStatus::complete).figures);
  EXPECT_FALSE(store.load(spec("00000000000000aa", "fp2")).has_value());  // scenario changed since
  // Interrupted and lost runs are not results: nothing is stored.
  const RunSpec other = spec("00000000000000bb", "fp1");
  store.save(other, row(RowStatus::interrupted));
  store.save(other, row(RowStatus::lost));
  EXPECT_FALSE(std::filesystem::exists(store.row_file(other)));
  store.save(other, row(RowStatus::fault));
  EXPECT_EQ(store.load(other)->status, RowStatus::fault);
  // A damaged file is ignored (the run is done again), never fatal.
  std::ofstream(store.row_file(other)) << "{\"id\": ";
  EXPECT_FALSE(store.load(other).has_value());
  for (const auto& e : std::filesystem::directory_iterator(dir / "runs")) EXPECT_NE(e.path().extension(), ".partial");
}

}  // namespace
}  // namespace starling::sweep
