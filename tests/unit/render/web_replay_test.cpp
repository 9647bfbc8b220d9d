// The data packing of `starling view`: base64 and the automatic decimation.

#include <gtest/gtest.h>

#include "starling/render/web_replay.hpp"

namespace starling::render {
namespace {

TEST(WebReplay, Base64MatchesRfc4648) {
  EXPECT_EQ(base64("", 0), "");
  EXPECT_EQ(base64("f", 1), "Zg==");
  EXPECT_EQ(base64("fo", 2), "Zm8=");
  EXPECT_EQ(base64("foo", 3), "Zm9v");
  EXPECT_EQ(base64("foobar", 6), "Zm9vYmFy");
  const unsigned char high[] = {0xff, 0xfe, 0x00};
  EXPECT_EQ(base64(high, 3), "//4A");
}

TEST(WebReplay, AutomaticEveryKeepsTheUavSamplesWithinTheBudget) {
  EXPECT_EQ(automatic_every(50, 401), 1);         // the shipped 40 s scenarios: everything
  EXPECT_EQ(automatic_every(10000, 401), 5);      // 10,000 UAVs: every 5th sample
  EXPECT_EQ(automatic_every(10000, 100), 1);
  EXPECT_EQ(automatic_every(0, 0), 1);
  for (long long n : {1LL, 999LL, 10000LL, 100000LL})
    for (long long s : {1LL, 401LL, 4021LL}) {
      const long long every = automatic_every(n, s);
      EXPECT_LE(n * ((s + every - 1) / every), kUavSampleBudget + n) << n << " UAVs, " << s << " samples";
    }
}

}  // namespace
}  // namespace starling::render
