// The mission wire layout: encode and decode are inverses both ways (the canonical form),
// the CRC an ack carries is the upload's own, the layout matches docs/protocol.md byte for
// byte, and every malformed upload is refused with its reason (never accepted).
#include <CppUTest/TestHarness.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/protocol/crc32_ieee.hpp"
#include "firmware/protocol/mission_wire.hpp"

using namespace auv::protocol;
using namespace auv::protocol::mission;

namespace {

struct Random {
  std::uint32_t seed;
  std::uint32_t next() {
    seed = seed * 1664525u + 1013904223u;
    return seed;
  }
  std::int32_t signed_value() { return static_cast<std::int32_t>(next()); }
};

WireMission random_mission(std::uint32_t seed, std::uint8_t count) {
  Random r{seed};
  WireMission m;
  m.id = static_cast<std::uint16_t>(r.next());
  m.speed_mmps = static_cast<std::uint16_t>(r.next());
  m.max_depth_cm = static_cast<std::uint16_t>(r.next());
  m.count = count;
  for (std::uint8_t i = 0; i < count; ++i) {
    WireSegment& s = m.segments[i];
    s.kind = static_cast<SegmentKind>(r.next() % 3u);
    if (s.kind == SegmentKind::kLine) {
      s.north0_cm = r.signed_value(), s.east0_cm = r.signed_value(), s.down0_cm = r.signed_value();
      s.north1_cm = r.signed_value(), s.east1_cm = r.signed_value(), s.down1_cm = r.signed_value();
    } else {
      s.centre_north_cm = r.signed_value(), s.centre_east_cm = r.signed_value();
      s.radius_cm = r.next(), s.start_bearing_urad = r.signed_value(), s.sweep_urad = r.next();
      s.start_down_cm = r.signed_value(), s.down_per_turn_cm = r.signed_value();
    }
  }
  return m;
}

std::vector<std::uint8_t> encoded(const WireMission& m) {
  std::vector<std::uint8_t> bytes(kMaxMissionBytes);
  const std::size_t n = encode(m, bytes);
  bytes.resize(n);
  return bytes;
}

void rewrite_crc(std::vector<std::uint8_t>& bytes) {
  const std::uint32_t crc =
      crc32_ieee::of(std::span<const std::uint8_t>(bytes).first(bytes.size() - 4));
  for (int i = 0; i < 4; ++i) {
    bytes[bytes.size() - 4 + std::size_t(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  }
}

}  // namespace

TEST_GROUP(MissionWire){};

TEST(MissionWire, TheLayoutIsTheDocumentedOne) {
  WireMission m;
  m.id = 0x1234;
  m.speed_mmps = 1500;
  m.max_depth_cm = 5000;
  m.count = 2;
  m.segments[0].kind = SegmentKind::kLine;
  m.segments[0].north0_cm = -1;
  m.segments[0].north1_cm = 0x01020304;
  m.segments[1].kind = SegmentKind::kArcCounterClockwise;
  m.segments[1].radius_cm = 3000;
  m.segments[1].sweep_urad = 6283185;
  const auto b = encoded(m);
  LONGS_EQUAL(10 + 29 * 2 + 4, b.size());
  LONGS_EQUAL(0x01, b[0]);
  LONGS_EQUAL(1, b[1]);
  LONGS_EQUAL(0x34, b[2]);
  LONGS_EQUAL(0x12, b[3]);
  LONGS_EQUAL(2, b[4]);
  LONGS_EQUAL(0, b[5]);
  LONGS_EQUAL(1500 & 0xFF, b[6]);
  LONGS_EQUAL(1500 >> 8, b[7]);
  LONGS_EQUAL(0, b[10]);     // line
  LONGS_EQUAL(0xFF, b[11]);  // north0 = -1, little-endian
  LONGS_EQUAL(0xFF, b[14]);
  LONGS_EQUAL(0x04, b[23]);  // north1
  LONGS_EQUAL(0x01, b[26]);
  LONGS_EQUAL(2, b[39]);                // arc, counter-clockwise
  LONGS_EQUAL(3000 & 0xFF, b[39 + 9]);  // radius after two s32
  // The CRC: zlib's crc32 of all the bytes before it, little-endian.
  const std::uint32_t crc = crc32_ieee::of(std::span<const std::uint8_t>(b).first(b.size() - 4));
  LONGS_EQUAL(crc, std::uint32_t(b[68]) | std::uint32_t(b[69]) << 8 | std::uint32_t(b[70]) << 16 |
                       std::uint32_t(b[71]) << 24);
  LONGS_EQUAL(crc, crc_of(m));
}

TEST(MissionWire, DecodeInvertsEncodeAndEncodeInvertsDecode) {
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const auto count = static_cast<std::uint8_t>(1 + seed % kMaxSegments);
    const WireMission m = random_mission(seed, count);
    const auto bytes = encoded(m);
    WireMission back;
    const DecodeResult r = decode(bytes, back);
    CHECK(r.result == MissionResult::kOk);
    LONGS_EQUAL(m.count, back.count);
    LONGS_EQUAL(m.id, back.id);
    LONGS_EQUAL(m.speed_mmps, back.speed_mmps);
    LONGS_EQUAL(m.max_depth_cm, back.max_depth_cm);
    for (std::size_t i = 0; i < m.count; ++i) {
      // Lines carry no arc fields and arcs no line fields: those come back zero.
      WireSegment expected = m.segments[i];
      CHECK(expected == back.segments[i]);
    }
    CHECK(encoded(back) == bytes);
    LONGS_EQUAL(crc_of(m), crc_of(back));
  }
}

TEST(MissionWire, AViewReadsTheUploadInPlaceAsDecodeDoes) {
  const WireMission m = random_mission(5, 10);
  const auto bytes = encoded(m);
  MissionView view;
  CHECK(MissionView::parse(bytes, view).result == MissionResult::kOk);
  LONGS_EQUAL(m.id, view.id());
  LONGS_EQUAL(m.count, view.count());
  LONGS_EQUAL(m.speed_mmps, view.speed_mmps());
  LONGS_EQUAL(m.max_depth_cm, view.max_depth_cm());
  for (std::size_t i = 0; i < m.count; ++i) {
    CHECK(m.segments[i] == view.segment(i));
  }
  LONGS_EQUAL(crc_of(m), view.crc());
  CHECK(view.bytes().data() == bytes.data());  // no copy
  auto other_service = bytes;
  other_service[0] = kServiceData;
  CHECK(MissionView::parse(other_service, view).result == MissionResult::kBadService);
}

TEST(MissionWire, TheLargestMissionFitsOneIsoTpMessage) {
  LONGS_EQUAL(1870, kMaxMissionBytes);
  CHECK(kMaxMissionBytes <= 4095);
  const WireMission m = random_mission(9, kMaxSegments);
  LONGS_EQUAL(kMaxMissionBytes, encoded(m).size());
  std::vector<std::uint8_t> small(kMaxMissionBytes - 1);
  LONGS_EQUAL(0, encode(m, small));
  WireMission none;
  LONGS_EQUAL(0, encode(none, small));
}

TEST(MissionWire, EveryTruncationIsRefused) {
  const auto bytes = encoded(random_mission(3, 5));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    WireMission out;
    const DecodeResult r = decode(std::span<const std::uint8_t>(bytes).first(n), out);
    CHECK(r.result != MissionResult::kOk);
  }
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  WireMission out;
  CHECK(decode(longer, out).result == MissionResult::kTruncated);
}

TEST(MissionWire, EverySingleBitFlipIsRefused) {
  const WireMission m = random_mission(4, 3);
  const auto bytes = encoded(m);
  for (std::size_t bit = 0; bit < bytes.size() * 8; ++bit) {
    auto flipped = bytes;
    flipped[bit / 8] = static_cast<std::uint8_t>(flipped[bit / 8] ^ (1u << (bit % 8)));
    WireMission out;
    CHECK(decode(flipped, out).result != MissionResult::kOk);
  }
}

TEST(MissionWire, HeaderErrorsAreNamed) {
  auto bytes = encoded(random_mission(6, 2));
  WireMission out;
  auto version = bytes;
  version[1] = 2;
  CHECK(decode(version, out).result == MissionResult::kBadVersion);
  auto crc = bytes;
  LONGS_EQUAL(encoded_bytes(2), crc.size());
  crc[encoded_bytes(2) - 1] ^= 1u;
  CHECK(decode(crc, out).result == MissionResult::kBadCrc);
  auto flags = bytes;
  flags[5] = 1;
  rewrite_crc(flags);
  CHECK(decode(flags, out).result == MissionResult::kNotCanonical);
  // No segments, with a CRC that is right for what was sent.
  std::vector<std::uint8_t> empty(bytes.begin(), bytes.begin() + 10);
  empty[4] = 0;
  empty.resize(14);
  rewrite_crc(empty);
  CHECK(decode(empty, out).result == MissionResult::kNoSegments);
  // 65 segments: a layout the node cannot store.
  WireMission big = random_mission(7, kMaxSegments);
  auto many = encoded(big);
  many[4] = 65;
  const std::vector<std::uint8_t> one(many.begin() + 10, many.begin() + 10 + 29);
  many.insert(many.end() - 4, one.begin(), one.end());
  rewrite_crc(many);
  CHECK(decode(many, out).result == MissionResult::kTooManySegments);
}

TEST(MissionWire, SegmentErrorsNameTheSegment) {
  WireMission m = random_mission(8, 4);
  m.segments[2].kind = SegmentKind::kLine;
  auto bytes = encoded(m);
  WireMission out;
  auto kind = bytes;
  kind[10 + 29 * 1] = 3;
  rewrite_crc(kind);
  DecodeResult r = decode(kind, out);
  CHECK(r.result == MissionResult::kBadKind);
  LONGS_EQUAL(1, r.index);
  auto reserved = bytes;
  reserved[10 + 29 * 2 + 28] = 1;  // the last of the line's four zero bytes
  rewrite_crc(reserved);
  r = decode(reserved, out);
  CHECK(r.result == MissionResult::kNotCanonical);
  LONGS_EQUAL(2, r.index);
}

TEST(MissionWire, AcksRoundTripAndOnlyAcksDecode) {
  Ack a;
  a.result = MissionResult::kGap;
  a.index = 7;
  a.id = 0xBEEF;
  a.count = 12;
  a.crc = 0xDEADBEEF;
  const auto bytes = encode_ack(a);
  LONGS_EQUAL(kServiceAck, bytes[0]);
  Ack back;
  CHECK(decode_ack(bytes, back));
  CHECK(a == back);
  auto wrong = bytes;
  wrong[0] = kServiceData;
  CHECK_FALSE(decode_ack(wrong, back));
  CHECK_FALSE(decode_ack(std::span<const std::uint8_t>(bytes).first(9), back));
}

TEST(MissionWire, EveryResultHasAName) {
  for (int v = 0; v < 256; ++v) {
    const auto name = to_string(static_cast<MissionResult>(v));
    CHECK(!name.empty());
  }
  STRCMP_EQUAL("CRC-32 mismatch", std::string(to_string(MissionResult::kBadCrc)).c_str());
}
