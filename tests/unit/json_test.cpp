// The run log's forms: base64 bitsets round-trip and bad text is refused.
#include <random>

#include <gtest/gtest.h>

#include "swarm/app/json.hpp"

namespace swarm::app {
namespace {

TEST(Base64Test, KnownVectorsAndRoundTrips) {
  const auto bytes = [](const std::string& s) {
    return std::vector<std::uint8_t>(s.begin(), s.end());
  };
  EXPECT_EQ(Base64(bytes("")), "");
  EXPECT_EQ(Base64(bytes("f")), "Zg==");
  EXPECT_EQ(Base64(bytes("fo")), "Zm8=");
  EXPECT_EQ(Base64(bytes("foo")), "Zm9v");
  EXPECT_EQ(Base64(bytes("foobar")), "Zm9vYmFy");
  std::mt19937 rng(1);
  for (int n = 0; n < 300; ++n) {
    std::vector<std::uint8_t> v(static_cast<size_t>(n));
    for (auto& b : v) b = static_cast<std::uint8_t>(rng());
    std::vector<std::uint8_t> back;
    ASSERT_TRUE(FromBase64(Base64(v), &back)) << n;
    EXPECT_EQ(back, v);
  }
}

TEST(Base64Test, RefusesWhatIsNotBase64) {
  std::vector<std::uint8_t> out = {7};
  for (const char* bad : {"Zg=", "Z===", "Zg=a", "Zm9v!A==", "=Zm9", "Zg==Zg=="}) {
    EXPECT_FALSE(FromBase64(bad, &out)) << bad;
  }
  EXPECT_EQ(out, std::vector<std::uint8_t>{7}) << "untouched on failure";
}

}  // namespace
}  // namespace swarm::app
