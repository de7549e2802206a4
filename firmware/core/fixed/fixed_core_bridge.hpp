// The fixed-point autopilot behind a float-free, variant-free interface (boundary.hpp
// records), implemented in fixed_core_bridge.cpp, which is compiled for fixed point: a float
// program reaches auv::core::fx::Autopilot through these functions only, so it never sees
// the fixed-point declarations (and cannot confuse core::Autopilot of one build with the
// other's). FixedCoreAutopilot (fixed_core_autopilot.hpp) wraps them for float code.
//
// The autopilot lives in caller-provided storage (no heap): construct once, then configure,
// set_path, step, as core::Autopilot.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/autopilot/autopilot_setup.hpp"
#include "firmware/core/fixed/boundary.hpp"

namespace auv::core::boundary {

/// Bytes of a fixed-point Autopilot (checked against its sizeof in fixed_core_bridge.cpp).
inline constexpr std::size_t kFixedAutopilotBytes = 8168;

struct FixedAutopilotStorage {
  alignas(8) std::byte bytes[kFixedAutopilotBytes];
};

/// Constructs a fixed-point Autopilot in `storage` (trivially destructible: no destroy).
void fixed_construct(FixedAutopilotStorage& storage);
/// AutopilotError of configure(make_autopilot_config(setup)), as its underlying value (the
/// setup is the same type in both builds: autopilot_setup.hpp).
std::uint8_t fixed_configure(FixedAutopilotStorage& storage, const AutopilotSetup& setup);
/// AutopilotError of set_path.
std::uint8_t fixed_set_path(FixedAutopilotStorage& storage, std::span<const Segment> segments);
/// AutopilotError of continue_path; the progress dropped [m] in dropped_progress_m.
std::uint8_t fixed_continue_path(FixedAutopilotStorage& storage, std::span<const Segment> segments,
                                 float& dropped_progress_m);
void fixed_shift_origin(FixedAutopilotStorage& storage, std::int32_t north_m, std::int32_t east_m);
/// AutopilotError of switch_path, of check_path, of set_surge_ref.
std::uint8_t fixed_switch_path(FixedAutopilotStorage& storage, std::span<const Segment> segments);
std::uint8_t fixed_check_path(const FixedAutopilotStorage& storage,
                              std::span<const Segment> segments);
std::uint8_t fixed_set_surge_ref(FixedAutopilotStorage& storage, float surge_ref_mps);
/// The guidance's segment index of its last output (0 right after a new path).
[[nodiscard]] std::uint8_t fixed_segment_index(const FixedAutopilotStorage& storage);
/// One step: the record converted in, the output converted out.
void fixed_step(FixedAutopilotStorage& storage, const Nav& nav, Output& out);
void fixed_reset(FixedAutopilotStorage& storage);
/// reset(current): the laws restart from the command the actuators hold (rpm port, rpm
/// starboard, rudder, stern plane, as AutopilotOutput's command).
void fixed_reset_from(FixedAutopilotStorage& storage, const std::array<float, 4>& command);
[[nodiscard]] bool fixed_ready(const FixedAutopilotStorage& storage);

}  // namespace auv::core::boundary
