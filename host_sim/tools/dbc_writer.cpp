// DBC writer: walks the protocol table and prints VERSION, NS_, BS_, BU_, BO_/SG_, CM_,
// BA_DEF_/BA_ (cycle times), VAL_ (enum labels) and SIG_VALTYPE_ (float signals).
#include "host_sim/tools/dbc_writer.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <iomanip>
#include <string>
#include <string_view>

#include "firmware/protocol/bus_load.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/mission_wire.hpp"
#include "firmware/protocol/spec.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::tools {
namespace {

using protocol::Message;
using protocol::Node;
using protocol::Signal;
using protocol::SignalKind;

/// Shortest text that reads back as the same double, in plain decimals ("0.0002",
/// "-8388.607") unless the value is huge (float limits: "3.4028234663852886e+38").
std::string number(double value) {
  std::array<char, 400> buffer{};
  const double magnitude = value < 0 ? -value : value;
  const auto format = magnitude < 1e15 ? std::chars_format::fixed : std::chars_format::scientific;
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, format);
  return std::string(buffer.data(), result.ptr);
}

struct IsoTpMessage {
  std::uint32_t id;
  const char* name;
  Node sender;
  Node receiver;
};

/// The mission transfer's two ids (firmware/protocol/mission_wire.hpp).
constexpr std::array<IsoTpMessage, 2> kIsoTpMessages{{
    {protocol::mission::kOperatorId, "MISSION_TX", Node::Sim, Node::Autopilot},
    {protocol::mission::kNodeId, "MISSION_RX", Node::Autopilot, Node::Sim},
}};

std::string_view node_name(Node node) {
  switch (node) {
    case Node::Autopilot:
      return "AUTOPILOT";
    case Node::Sim:
      return "SIM";
  }
  return "Vector__XXX";
}

/// DBC strings are in double quotes; the table's text has none, but never emit a broken file.
std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    out += c == '"' ? '\'' : c;
  }
  return out + "\"";
}

void write_signal(std::ostream& out, const Signal& s, Node receiver) {
  const char sign = s.kind == SignalKind::Unsigned ? '+' : '-';
  out << " SG_ " << s.name << " : " << unsigned{s.start_bit} << '|' << unsigned{s.length} << "@1"
      << sign << " (" << number(s.factor) << ',' << number(s.offset) << ") [" << number(s.min)
      << '|' << number(s.max) << "] " << quoted(s.unit) << ' ' << node_name(receiver) << '\n';
}

template <class F>
void for_each_signal(const Message& m, F&& f) {
  for (const Signal& s : protocol::kHeaderSignals) {
    f(s);
  }
  for (const Signal& s : m.signals) {
    f(s);
  }
}

}  // namespace

void write_dbc(std::ostream& out) {
  out << "VERSION \"auv-protocol-" << unsigned{protocol::kProtocolVersion} << "\"\n\n";
  out << "NS_ :\n";
  for (const char* keyword : {"NS_DESC_",     "CM_",
                              "BA_DEF_",      "BA_",
                              "VAL_",         "CAT_DEF_",
                              "CAT_",         "FILTER",
                              "BA_DEF_DEF_",  "EV_DATA_",
                              "ENVVAR_DATA_", "SGTYPE_",
                              "SGTYPE_VAL_",  "BA_DEF_SGTYPE_",
                              "BA_SGTYPE_",   "SIG_TYPE_REF_",
                              "VAL_TABLE_",   "SIG_GROUP_",
                              "SIG_VALTYPE_", "SIGTYPE_VALTYPE_",
                              "BO_TX_BU_",    "BA_DEF_REL_",
                              "BA_REL_",      "BA_DEF_DEF_REL_",
                              "BU_SG_REL_",   "BU_EV_REL_",
                              "BU_BO_REL_",   "SG_MUL_VAL_"}) {
    out << '\t' << keyword << '\n';
  }
  out << "\nBS_:\n\n";
  out << "BU_: " << node_name(Node::Autopilot) << ' ' << node_name(Node::Sim) << "\n\n";

  for (const Message& m : protocol::kMessages) {
    out << "BO_ " << m.id << ' ' << m.name << ": " << unsigned{m.dlc} << ' ' << node_name(m.sender)
        << '\n';
    for_each_signal(m, [&](const Signal& s) { write_signal(out, s, m.receiver); });
    out << '\n';
  }
  // The mission transfer (ISO-TP): not in the table, since its frames have no E2E header;
  // the DBC names the PCI so that a log shows the transfer's frames.
  for (const auto& [id, name, sender, receiver] : kIsoTpMessages) {
    out << "BO_ " << id << ' ' << name << ": 8 " << node_name(sender) << '\n';
    out << " SG_ pci_low : 0|4@1+ (1,0) [0|15] \"\" " << node_name(receiver) << '\n';
    out << " SG_ pci_type : 4|4@1+ (1,0) [0|3] \"\" " << node_name(receiver) << "\n\n";
  }

  out << "CM_ "
      << quoted(
             "AUV autopilot bus, generated from firmware/protocol/table.hpp by "
             "auv-dbc; do not edit. Every frame starts with an E2E header: crc "
             "(byte 0) is CRC-8 SAE J1850 as AUTOSAR E2E profile 1 computes "
             "it (poly 0x1D, init 0x00, no final xor) over the data id "
             "0x1000 * protocol version + CAN id (low byte, then high byte) "
             "and bytes 1..DLC-1; counter (byte 1 bits 0-3) is bits 0-3 of "
             "its group's freshness value, one more per group. A receiver acts "
             "on a frame only once the seal of its group (CMD_SEAL, NAV_SEAL, "
             "NODE_SEAL) has matched it: the seal's tag is an AES-128-CMAC under "
             "the bus key. See docs/protocol.md and docs/security.md.")
      << ";\n";
  out << "CM_ BU_ AUTOPILOT " << quoted("The firmware node (auv-fw)") << ";\n";
  out << "CM_ BU_ SIM "
      << quoted("Everything else: navigation, propeller and fin nodes, operator (auv-sim)")
      << ";\n";
  for (const auto& [id, name, sender, receiver] : kIsoTpMessages) {
    out << "CM_ BO_ " << id << ' '
        << quoted(
               "ISO-TP (ISO 15765-2), no E2E header: the mission transfer, padded with "
               "0xCC; pci_low is a single frame's length, a consecutive frame's sequence "
               "number or a flow control's status. See docs/protocol.md, Missions.")
        << ";\n";
  }
  for (const Message& m : protocol::kMessages) {
    std::string comment(m.comment);
    if (const Message* seal = protocol::find_message(m.sealed_by); seal != nullptr) {
      comment += " (sealed by " + std::string(seal->name) + ")";
    }
    out << "CM_ BO_ " << m.id << ' ' << quoted(comment) << ";\n";
    // The header signals are explained once, in the file comment.
    for (const Signal& s : m.signals) {
      if (!s.comment.empty()) {
        out << "CM_ SG_ " << m.id << ' ' << s.name << ' ' << quoted(s.comment) << ";\n";
      }
    }
  }
  out << '\n';

  out << "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\n";
  out << "BA_DEF_DEF_ \"GenMsgCycleTime\" 0;\n";
  for (const Message& m : protocol::kMessages) {
    if (m.period_ms > 0) {
      out << "BA_ \"GenMsgCycleTime\" BO_ " << m.id << ' ' << m.period_ms << ";\n";
    }
  }
  out << '\n';

  for (const auto& iso : kIsoTpMessages) {
    out << "VAL_ " << iso.id
        << " pci_type 0 \"single\" 1 \"first\" 2 \"consecutive\" 3 \"flow_control\" ;\n";
  }
  for (const Message& m : protocol::kMessages) {
    for (const Signal& s : m.signals) {
      if (s.values.empty()) {
        continue;
      }
      out << "VAL_ " << m.id << ' ' << s.name;
      for (const protocol::ValueName& v : s.values) {
        out << ' ' << v.raw << ' ' << quoted(v.name);
      }
      out << " ;\n";
    }
  }
  out << '\n';

  for (const Message& m : protocol::kMessages) {
    for (const Signal& s : m.signals) {
      if (s.kind == SignalKind::Float32) {
        out << "SIG_VALTYPE_ " << m.id << ' ' << s.name << " : 1;\n";
      }
    }
  }
}

void write_bus_load(std::ostream& out, unsigned bit_rate_bps) {
  namespace load = protocol::bus_load;
  out << "message             id     dlc  period_ms  bits_nominal  bits_worst\n";
  for (const Message& m : protocol::kMessages) {
    out << std::left << std::setw(20) << m.name << "0x" << std::hex << std::setw(5) << m.id
        << std::dec << std::setw(5) << unsigned{m.dlc} << std::setw(11) << m.period_ms
        << std::setw(14) << load::nominal_frame_bits(m.dlc) << load::worst_case_frame_bits(m.dlc)
        << '\n';
  }
  const double nominal = load::periodic_nominal_bits_per_s();
  const double worst = load::periodic_worst_case_bits_per_s();
  out << std::right << "periodic traffic: " << nominal << " bit/s nominal, " << worst
      << " bit/s with worst-case stuffing\n";
  out << "load at " << bit_rate_bps << " bit/s: " << 100.0 * nominal / bit_rate_bps
      << " % nominal, " << 100.0 * worst / bit_rate_bps << " % worst case\n";
}

}  // namespace auv::tools
