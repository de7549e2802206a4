// Defaults of the guidance choices that a mission may set (node parameters, the fixed
// core's boundary, the simulator's scenarios): one value, read by each of them. Plain
// floats, outside the core's build variants, so the boundary can hold them.
#pragma once

namespace auv::core::guidance_defaults {

/// GuidanceConfig::turn_preview_s for a mission that does not choose [s]. The yaw rate takes
/// ~5 s to build at full rudder, so a curvature step taken where the closest point reaches
/// it leaves the vehicle behind at every arc entry: 2.5 s of preview takes the lawnmower's
/// steady cross-track RMS from 0.67 to 0.10 m (docs/autopilot.md, "Corners"). On a path of
/// constant curvature (the paper's helix) it changes nothing but the last 2.5 s.
inline constexpr float kTurnPreview_s = 2.5f;

}  // namespace auv::core::guidance_defaults
