// Mission wire encoding.
#include "firmware/protocol/mission_wire.hpp"

#include "firmware/contract/contract.hpp"
#include "firmware/protocol/crc32_ieee.hpp"

namespace auv::protocol::mission {
namespace {

class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}
  void u8(std::uint8_t v) { out_[at_++] = v; }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v & 0xFFu));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) {
      u8(static_cast<std::uint8_t>((v >> shift) & 0xFFu));
    }
  }
  void s32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  [[nodiscard]] std::size_t size() const { return at_; }

 private:
  std::span<std::uint8_t> out_;
  std::size_t at_ = 0;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return in_[at_++]; }
  std::uint16_t u16() {
    const std::uint8_t lo = u8();
    return static_cast<std::uint16_t>(lo | (std::uint16_t{u8()} << 8));
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int shift = 0; shift < 32; shift += 8) {
      v |= std::uint32_t{u8()} << shift;
    }
    return v;
  }
  std::int32_t s32() { return static_cast<std::int32_t>(u32()); }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t at_ = 0;
};

void write_header(Writer& w, const WireMission& mission) {
  w.u8(kServiceUpload);
  w.u8(kFormatVersion);
  w.u16(mission.id);
  w.u8(mission.count);
  w.u8(0);  // flags
  w.u16(mission.speed_mmps);
  w.u16(mission.max_depth_cm);
}

void write_segment(Writer& w, const WireSegment& s) {
  w.u8(static_cast<std::uint8_t>(s.kind));
  if (s.kind == SegmentKind::kLine) {
    w.s32(s.north0_cm);
    w.s32(s.east0_cm);
    w.s32(s.down0_cm);
    w.s32(s.north1_cm);
    w.s32(s.east1_cm);
    w.s32(s.down1_cm);
    w.u32(0);
    return;
  }
  w.s32(s.centre_north_cm);
  w.s32(s.centre_east_cm);
  w.u32(s.radius_cm);
  w.s32(s.start_bearing_urad);
  w.u32(s.sweep_urad);
  w.s32(s.start_down_cm);
  w.s32(s.down_per_turn_cm);
}

/// false: a reserved field is not zero (the encoding would not be canonical).
bool read_segment(Reader& r, WireSegment& s) {
  s = WireSegment{};
  s.kind = static_cast<SegmentKind>(r.u8());
  if (s.kind == SegmentKind::kLine) {
    s.north0_cm = r.s32();
    s.east0_cm = r.s32();
    s.down0_cm = r.s32();
    s.north1_cm = r.s32();
    s.east1_cm = r.s32();
    s.down1_cm = r.s32();
    return r.u32() == 0;
  }
  s.centre_north_cm = r.s32();
  s.centre_east_cm = r.s32();
  s.radius_cm = r.u32();
  s.start_bearing_urad = r.s32();
  s.sweep_urad = r.u32();
  s.start_down_cm = r.s32();
  s.down_per_turn_cm = r.s32();
  return true;
}

bool known_kind(std::uint8_t kind) {
  return kind <= static_cast<std::uint8_t>(SegmentKind::kArcCounterClockwise);
}

}  // namespace

std::string_view to_string(MissionResult result) {
  switch (result) {
    case MissionResult::kOk:
      return "ok";
    case MissionResult::kTruncated:
      return "length does not match the segment count";
    case MissionResult::kBadService:
      return "not a service the node takes";
    case MissionResult::kBadVersion:
      return "unknown format version";
    case MissionResult::kBadCrc:
      return "CRC-32 mismatch";
    case MissionResult::kNoSegments:
      return "no segments";
    case MissionResult::kTooManySegments:
      return "more segments than the node stores";
    case MissionResult::kBadKind:
      return "unknown segment kind";
    case MissionResult::kNotCanonical:
      return "reserved bytes not zero";
    case MissionResult::kBadSpeed:
      return "speed beyond the vehicle";
    case MissionResult::kGap:
      return "segment does not join the one before";
    case MissionResult::kTooTight:
      return "turn tighter than the vehicle can fly";
    case MissionResult::kTooSteep:
      return "slope steeper than the vehicle can hold";
    case MissionResult::kDepthOutOfRange:
      return "depth out of range";
    case MissionResult::kPositionOutOfRange:
      return "position beyond what the node carries";
    case MissionResult::kDegenerate:
      return "segment of no length";
    case MissionResult::kCornerTooTight:
      return "leg too short for its rounded corners";
    case MissionResult::kNoMission:
      return "no mission stored";
    case MissionResult::kBusy:
      return "the node takes missions in IDLE or RUN only";
  }
  return "invalid result";
}

std::size_t encode(const WireMission& mission, std::span<std::uint8_t> out) {
  if (mission.count == 0 || mission.count > kMaxSegments ||
      out.size() < encoded_bytes(mission.count)) {
    return 0;
  }
  Writer w(out);
  write_header(w, mission);
  for (const WireSegment& s : mission.active()) {
    write_segment(w, s);
  }
  w.u32(crc32_ieee::of(out.first(w.size())));
  return w.size();
}

std::uint32_t crc_of(const WireMission& mission) {
  if (mission.count == 0 || mission.count > kMaxSegments) {
    return 0;
  }
  // The encoding a piece at a time (no 1.9 KB buffer on a node's stack).
  std::array<std::uint8_t, kHeaderBytes> header{};
  Writer h(header);
  write_header(h, mission);
  std::uint32_t state = crc32_ieee::update(crc32_ieee::kInit, header);
  for (const WireSegment& s : mission.active()) {
    std::array<std::uint8_t, kSegmentBytes> bytes{};
    Writer w(bytes);
    write_segment(w, s);
    state = crc32_ieee::update(state, bytes);
  }
  return crc32_ieee::finish(state);
}

DecodeResult MissionView::parse(std::span<const std::uint8_t> bytes, MissionView& out) {
  if (bytes.size() < kHeaderBytes + kCrcBytes) {
    return {MissionResult::kTruncated, kNoIndex};
  }
  if (bytes[0] != kServiceUpload) {
    return {MissionResult::kBadService, kNoIndex};
  }
  if (bytes[1] != kFormatVersion) {
    return {MissionResult::kBadVersion, kNoIndex};
  }
  const std::size_t count = bytes[4];
  if (bytes.size() != encoded_bytes(count)) {
    return {MissionResult::kTruncated, kNoIndex};
  }
  Reader crc_reader(bytes.subspan(bytes.size() - kCrcBytes));
  if (crc_reader.u32() != crc32_ieee::of(bytes.first(bytes.size() - kCrcBytes))) {
    return {MissionResult::kBadCrc, kNoIndex};
  }
  if (count == 0) {
    return {MissionResult::kNoSegments, kNoIndex};
  }
  if (count > kMaxSegments) {
    return {MissionResult::kTooManySegments, kNoIndex};
  }
  if (bytes[5] != 0) {
    return {MissionResult::kNotCanonical, kNoIndex};
  }
  for (std::size_t i = 0; i < count; ++i) {
    const auto index = static_cast<std::uint8_t>(i);
    const std::size_t at = kHeaderBytes + kSegmentBytes * i;
    if (!known_kind(bytes[at])) {
      return {MissionResult::kBadKind, index};
    }
    Reader r(bytes.subspan(at, kSegmentBytes));
    WireSegment segment;
    if (!read_segment(r, segment)) {
      return {MissionResult::kNotCanonical, index};
    }
  }
  out.bytes_ = bytes;
  return {MissionResult::kOk, kNoIndex};
}

std::uint16_t MissionView::id() const {
  Reader r(bytes_.subspan(2));
  return r.u16();
}

std::uint16_t MissionView::speed_mmps() const {
  Reader r(bytes_.subspan(6));
  return r.u16();
}

std::uint16_t MissionView::max_depth_cm() const {
  Reader r(bytes_.subspan(8));
  return r.u16();
}

WireSegment MissionView::segment(std::size_t index) const {
  AUV_EXPECTS(index < count());
  if (index >= count()) {
    return WireSegment{};  // past the view: subspan would be undefined
  }
  Reader r(bytes_.subspan(kHeaderBytes + kSegmentBytes * index, kSegmentBytes));
  WireSegment s;
  const bool read = read_segment(r, s);
  AUV_EXPECTS(read);  // parse() checked every segment
  return read ? s : WireSegment{};
}

std::uint32_t MissionView::crc() const {
  return crc32_ieee::of(bytes_.first(bytes_.size() - kCrcBytes));
}

DecodeResult decode(std::span<const std::uint8_t> bytes, WireMission& out) {
  MissionView view;
  const DecodeResult r = MissionView::parse(bytes, view);
  if (r.result != MissionResult::kOk) {
    return r;
  }
  out.id = view.id();
  out.speed_mmps = view.speed_mmps();
  out.max_depth_cm = view.max_depth_cm();
  out.count = view.count();
  for (std::size_t i = 0; i < out.count; ++i) {
    out.segments[i] = view.segment(i);
  }
  return r;
}

std::array<std::uint8_t, kAckBytes> encode_ack(const Ack& ack) {
  std::array<std::uint8_t, kAckBytes> bytes{};
  Writer w(bytes);
  w.u8(kServiceAck);
  w.u8(static_cast<std::uint8_t>(ack.result));
  w.u8(ack.index);
  w.u16(ack.id);
  w.u8(ack.count);
  w.u32(ack.crc);
  return bytes;
}

bool decode_ack(std::span<const std::uint8_t> bytes, Ack& out) {
  if (bytes.size() != kAckBytes || bytes[0] != kServiceAck) {
    return false;
  }
  Reader r(bytes.subspan(1));
  Ack a;
  a.result = static_cast<MissionResult>(r.u8());
  a.index = r.u8();
  a.id = r.u16();
  a.count = r.u8();
  a.crc = r.u32();
  out = a;
  return true;
}

}  // namespace auv::protocol::mission
