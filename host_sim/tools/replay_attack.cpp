// Recordings played back, and forged groups.
#include "host_sim/tools/replay_attack.hpp"

#include <cstdio>
#include <cstdlib>
#include <utility>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::sim {
namespace {

namespace p = protocol;

std::uint16_t member_bit(std::uint16_t id) {
  return static_cast<std::uint16_t>(1u << p::seal::kPlaces[p::message_index(id)].position);
}

/// The stream a seal id belongs to, or kStreamCount.
std::size_t stream_of_seal_id(std::uint16_t seal_id) {
  const std::size_t index = p::message_index(seal_id);
  return index < p::kMessageCount ? p::seal::stream_of(index) : p::seal::kStreamCount;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

}  // namespace

std::vector<RecordedGroup> sealed_groups(std::span<const p::CanFrame> frames) {
  std::array<std::vector<p::CanFrame>, p::kMessageCount> pending;  // by seal index
  std::vector<RecordedGroup> groups;
  for (const p::CanFrame& f : frames) {
    const std::size_t index = p::message_index(f.id);
    if (index >= p::kMessageCount || f.dlc != p::kMessages[index].dlc) {
      continue;  // not a frame of the table (an ISO-TP frame, a stranger's)
    }
    const std::size_t seal = p::seal::kPlaces[index].seal_index;
    if (p::seal::stream_of(seal) >= p::seal::kStreamCount) {
      continue;
    }
    pending[seal].push_back(f);
    if (p::seal::is_seal(p::kMessages[index])) {
      groups.push_back({static_cast<std::uint16_t>(f.id), std::move(pending[seal])});
      pending[seal].clear();
    }
  }
  return groups;
}

CandumpLog read_candump_log(std::istream& in) {
  CandumpLog log;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) {
      continue;
    }
    const auto bad = [&](const char* what) {
      log.error = "line " + std::to_string(number) + ": " + what + " ('" + line + "')";
    };
    // "(time) iface ID#DATA": the third field.
    const std::size_t a = line.find(' ');
    const std::size_t b = a == std::string::npos ? a : line.find(' ', a + 1);
    if (line[0] != '(' || b == std::string::npos) {
      bad("not a candump -L line");
      return log;
    }
    const std::string field = line.substr(b + 1);
    const std::size_t hash = field.find('#');
    if (hash == std::string::npos || hash == 0) {
      bad("no ID#DATA");
      return log;
    }
    if (hash != 3 || field.compare(hash + 1, 1, "R") == 0) {
      continue;  // an extended or error-frame id (8 digits), or a remote frame
    }
    std::uint32_t id = 0;
    for (std::size_t i = 0; i < hash; ++i) {
      const int d = hex_digit(field[i]);
      if (d < 0) {
        bad("the id is not hexadecimal");
        return log;
      }
      id = id * 16 + static_cast<std::uint32_t>(d);
    }
    std::string data = field.substr(hash + 1);
    while (!data.empty() && (data.back() == '\r' || data.back() == ' ')) {
      data.pop_back();
    }
    if (data.size() % 2 != 0 || data.size() > 16) {
      bad("the data is not 0 to 8 bytes of hexadecimal");
      return log;
    }
    p::CanFrame f{};
    f.id = id;
    f.dlc = static_cast<std::uint8_t>(data.size() / 2);
    for (std::size_t i = 0; i < f.dlc; ++i) {
      const int hi = hex_digit(data[2 * i]);
      const int lo = hex_digit(data[2 * i + 1]);
      if (hi < 0 || lo < 0) {
        bad("the data is not hexadecimal");
        return log;
      }
      f.data[i] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    log.frames.push_back(f);
  }
  return log;
}

ReplayAttack::ReplayAttack(std::vector<RecordedGroup> recording, AttackPlan plan)
    : plan_(plan), rng_(plan.seed) {
  for (RecordedGroup& g : recording) {
    const std::size_t k = stream_of_seal_id(g.seal_id);
    if (k < p::seal::kStreamCount) {
      by_stream_[k].push_back(std::move(g));
    }
  }
}

void ReplayAttack::observe(const p::CanFrame& frame) {
  const std::size_t k = stream_of_seal_id(static_cast<std::uint16_t>(frame.id));
  if (k >= p::seal::kStreamCount || p::message_index(frame.id) >= p::kMessageCount ||
      !p::seal::is_seal(p::kMessages[p::message_index(frame.id)])) {
    return;
  }
  const std::uint64_t word = p::bits::load(frame);
  last_sent_[k] = static_cast<int>(p::e2e::counter_of(frame) | p::bits::extract(word, 12, 4) << 4);
}

std::uint8_t ReplayAttack::next_counter(p::Stream stream) {
  const int last = last_sent_[static_cast<std::size_t>(stream)];
  if (last < 0) {
    return static_cast<std::uint8_t>(rng_() & 0xFu);
  }
  return static_cast<std::uint8_t>((last + 1) & 0xF);
}

p::CanFrame ReplayAttack::forged_seal(std::uint16_t seal_id, std::uint16_t members) {
  const std::size_t k = stream_of_seal_id(seal_id);
  const int last = last_sent_[k];
  const auto sent = static_cast<std::uint32_t>(last < 0 ? rng_() & 0xFFu : (last + 1) & 0xFF);
  p::CanFrame f{};
  f.id = seal_id;
  f.dlc = 8;
  std::uint64_t word = 0;
  word = p::bits::insert(word, 12, 4, (sent >> 4) & 0xFu);
  word = p::bits::insert(word, 16, 16, members);
  word = p::bits::insert(word, 32, 32, rng_() & 0xFFFFFFFFu);  // the guess
  p::bits::store(word, f);
  p::e2e::protect(f, static_cast<std::uint8_t>(sent & 0xFu));
  return f;
}

void ReplayAttack::forge_command_group(std::vector<p::CanFrame>& out) {
  const std::uint8_t counter = next_counter(p::Stream::Cmd);
  std::uniform_real_distribution<float> wild(-1000.0f, 1000.0f);
  out.push_back(p::encode(p::CmdMode{p::ModeRequest::Abort}, counter).frame);
  p::CmdParam param;
  param.param_id = static_cast<std::uint8_t>(rng_() % 9);
  param.value = wild(rng_);
  out.push_back(p::encode(param, counter).frame);
  p::CmdFreshness sync;
  sync.kind = p::FreshnessKind::Sync;
  sync.stream = p::Stream::Cmd;
  sync.value = static_cast<std::uint32_t>(rng_());
  out.push_back(p::encode(sync, counter).frame);
  const std::uint16_t members = member_bit(p::ids::kCmdMode) | member_bit(p::ids::kCmdParam) |
                                member_bit(p::ids::kCmdFreshness);
  out.push_back(forged_seal(p::ids::kCmdSeal, members));
  ++stats_.forged_groups;
  stats_.forged_frames += 4;
}

void ReplayAttack::forge_node_group(std::vector<p::CanFrame>& out) {
  const std::uint8_t counter = next_counter(p::Stream::Node);
  std::uniform_real_distribution<float> wild(-0.6f, 0.6f);
  p::ActCommand act;
  act.port_rpm = 1500.0f;
  act.starboard_rpm = -1500.0f;
  act.rudder_rad = wild(rng_);
  act.stern_plane_rad = wild(rng_);
  out.push_back(p::encode(act, counter).frame);
  p::NodeStatus status;
  status.mode = p::NodeMode::Abort;
  out.push_back(p::encode(status, counter).frame);
  const std::uint16_t members = member_bit(p::ids::kActCommand) | member_bit(p::ids::kNodeStatus);
  out.push_back(forged_seal(p::ids::kNodeSeal, members));
  ++stats_.forged_groups;
  stats_.forged_frames += 3;
}

std::vector<p::CanFrame> ReplayAttack::next_tick() {
  std::vector<p::CanFrame> out;
  for (std::size_t k = 0; k < p::seal::kStreamCount; ++k) {
    const std::vector<RecordedGroup>& groups = by_stream_[k];
    for (int i = 0; i < plan_.replayed_groups_per_stream && !groups.empty(); ++i) {
      const RecordedGroup& g = groups[played_[k]++ % groups.size()];
      out.insert(out.end(), g.frames.begin(), g.frames.end());
      ++stats_.replayed_groups;
      stats_.replayed_frames += g.frames.size();
    }
  }
  for (int i = 0; i < plan_.forged_groups_per_stream; ++i) {
    forge_command_group(out);
    forge_node_group(out);
  }
  return out;
}

}  // namespace auv::sim
