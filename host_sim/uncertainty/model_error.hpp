// Model error and actuator differences applied to the plant's parameters: the vehicle that
// flies is not the one the autopilot was designed for.
#pragma once

#include "host_sim/plant/vehicle_params.hpp"
#include "host_sim/uncertainty/perturbations.hpp"

namespace auv::sim {

/// The nominal vehicle with the model error and the actuators' effectiveness and thrust
/// factors applied (offsets and faults act on the commands: actuator_faults.hpp).
[[nodiscard]] VehicleParams perturbed_vehicle(const VehicleParams& nominal, const ModelError& e,
                                              const ActuatorErrors& a);

}  // namespace auv::sim
