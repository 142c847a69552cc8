// The recorder's udpm tap (logger/udpm_tap.cpp): LCM 1.3.1's datagram formats reassembled as LCM
// does ("LC02" whole messages; "LC03" fragments keyed by sender, the first carrying the channel),
// and what is not LCM's counted and dropped. That it records exactly what LCM delivers, over a
// real bus, is tests/integration/record_tap.sh.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shipsim/udpm_tap.hpp"

using shipsim::logs::LcmDatagrams;
using shipsim::logs::UdpmTap;

namespace {

struct Got {
  std::string channel;
  std::vector<std::uint8_t> data;
  std::int64_t utime;
};

void put32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<std::uint8_t>(v >> s));
}
void put16(std::vector<std::uint8_t>& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v));
}
std::vector<std::uint8_t> short_msg(const std::string& ch, const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> b;
  put32(b, 0x4c433032);
  put32(b, 7);
  b.insert(b.end(), ch.begin(), ch.end());
  b.push_back(0);
  b.insert(b.end(), data.begin(), data.end());
  return b;
}
// Fragment `no` of `count` of a message of `size` bytes, carrying data[offset, offset + len).
std::vector<std::uint8_t> fragment(std::uint32_t seqno, const std::string& ch,
                                   const std::vector<std::uint8_t>& data, std::uint32_t offset,
                                   std::uint32_t len, int no, int count) {
  std::vector<std::uint8_t> b;
  put32(b, 0x4c433033);
  put32(b, seqno);
  put32(b, static_cast<std::uint32_t>(data.size()));
  put32(b, offset);
  put16(b, static_cast<std::uint16_t>(no));
  put16(b, static_cast<std::uint16_t>(count));
  if (no == 0) {
    b.insert(b.end(), ch.begin(), ch.end());
    b.push_back(0);
  }
  b.insert(b.end(), data.begin() + offset, data.begin() + offset + len);
  return b;
}

class TapTest : public ::testing::Test {
 protected:
  std::vector<Got> got;
  LcmDatagrams::Sink sink = [this](const std::string& c, const std::uint8_t* d, std::size_t n,
                              std::int64_t t) { got.push_back({c, {d, d + n}, t}); };
};

}  // namespace

TEST(UdpmTapUrl, ParsesGroupPortAndReceiveBuffer) {
  std::string g;
  int port = 0;
  long rb = 5;
  ASSERT_TRUE(UdpmTap::parse("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536", g, port, rb));
  EXPECT_EQ(g, "239.255.76.67");
  EXPECT_EQ(port, 7667);
  EXPECT_EQ(rb, 65536);
  rb = 5;
  ASSERT_TRUE(UdpmTap::parse("udpm://239.255.76.68:20001", g, port, rb));
  EXPECT_EQ(port, 20001);
  EXPECT_EQ(rb, 5);  // unchanged without the option
  EXPECT_FALSE(UdpmTap::parse("memq://", g, port, rb));
  EXPECT_FALSE(UdpmTap::parse("udpm://239.255.76.67", g, port, rb));
  EXPECT_FALSE(UdpmTap::parse("udpm://239.255.76.67:70000", g, port, rb));
}

TEST_F(TapTest, WholeAndFragmentedMessages) {
  LcmDatagrams tap;
  const auto whole = short_msg("SHIPSIM_STATE", {1, 2, 3});
  tap.feed(1, whole.data(), whole.size(), 11, sink);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].channel, "SHIPSIM_STATE");
  EXPECT_EQ(got[0].data, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(got[0].utime, 11);

  // A 3000-byte message in three fragments, interleaved with another sender's 2-fragment one.
  std::vector<std::uint8_t> big(3000), other(1500);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<std::uint8_t>(i * 7);
  for (std::size_t i = 0; i < other.size(); ++i) other[i] = static_cast<std::uint8_t>(i * 3 + 1);
  const auto a0 = fragment(9, "SHIPSIM_HULL_GEOMETRY", big, 0, 1300, 0, 3);
  const auto b0 = fragment(4, "X", other, 0, 1000, 0, 2);
  const auto a1 = fragment(9, "", big, 1300, 1300, 1, 3);
  const auto b1 = fragment(4, "", other, 1000, 500, 1, 2);
  const auto a2 = fragment(9, "", big, 2600, 400, 2, 3);
  tap.feed(2, a0.data(), a0.size(), 20, sink);
  tap.feed(3, b0.data(), b0.size(), 21, sink);
  tap.feed(2, a1.data(), a1.size(), 22, sink);
  tap.feed(3, b1.data(), b1.size(), 23, sink);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1].channel, "X");
  EXPECT_EQ(got[1].data, other);
  tap.feed(2, a2.data(), a2.size(), 24, sink);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[2].channel, "SHIPSIM_HULL_GEOMETRY");
  EXPECT_EQ(got[2].data, big);
  EXPECT_EQ(got[2].utime, 24);  // the time the message was whole
  // An empty message in one fragment (nothing to copy).
  const auto empty = fragment(10, "E", {}, 0, 0, 0, 1);
  tap.feed(2, empty.data(), empty.size(), 25, sink);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[3].channel, "E");
  EXPECT_TRUE(got[3].data.empty());
  EXPECT_EQ(tap.foreign(), 0);
}

TEST_F(TapTest, ForeignDatagramsAreCountedAndDropped) {
  LcmDatagrams tap;
  const std::vector<std::uint8_t> junk = {'L', 'C', '0', '9', 0, 0, 0, 1, 'A', 0};
  tap.feed(1, junk.data(), junk.size(), 1, sink);                // wrong magic
  tap.feed(1, junk.data(), 5, 1, sink);                          // too short
  auto no_nul = short_msg("ABC", {});
  no_nul.pop_back();                                             // channel not terminated
  tap.feed(1, no_nul.data(), no_nul.size(), 1, sink);
  std::vector<std::uint8_t> big(2000, 5);
  const auto f1 = fragment(3, "", big, 1000, 1000, 1, 2);        // its first fragment never came
  tap.feed(1, f1.data(), f1.size(), 1, sink);
  auto f0 = fragment(3, "C", big, 0, 1000, 0, 2);
  auto bad = fragment(3, "", big, 1000, 1000, 1, 2);
  bad[15] = 0xff;                                                // offset beyond the message
  tap.feed(1, f0.data(), f0.size(), 1, sink);
  tap.feed(1, bad.data(), bad.size(), 1, sink);
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(tap.foreign(), 5);
}
