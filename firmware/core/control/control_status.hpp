// Status values shared by the control laws (errors are values, never exceptions).
#pragma once

#include <cstdint>

#include "firmware/core/variant.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

/// What one `update` did. Anything but kOk means the law held its previous output and did
/// not touch its adaptive state.
enum class ControlStatus : std::uint8_t {
  kOk = 0,
  kNotConfigured,    ///< no valid configuration was ever applied: the output is neutral
  kInvalidTimeStep,  ///< dt_s not finite or not > 0
  kInvalidInput,     ///< an input was not finite
};

/// What `configure` thinks of a configuration.
enum class [[nodiscard]] ConfigError : std::uint8_t{
    kOk = 0,
    kBadGain,   ///< a gain, rate or time constant is negative, zero where it must not be, or not
                ///< finite
    kBadLimit,  ///< an actuator or command limit is not > 0 (or min >= max)
    kBadPlantData,   ///< a nominal plant coefficient is zero, of the wrong sign or not finite
    kBadNetwork,     ///< RBF widths not > 0 or weight bound not > 0
    kBadSpeedGuard,  ///< low-speed guard not > 0
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
