// Which build of the core this translation unit sees: float (the vehicle build) or fixed
// point (AUV_CORE_FIXED defined, docs/fixed-point.md).
//
// Every declaration of firmware/core lives in the inline namespace AUV_CORE_VARIANT of
// auv::core (auv::core::fl or auv::core::fx), so that one program can link both builds of
// the same sources without a clash, and `core::Autopilot` names the variant the including
// code was compiled for. Headers open their namespace as
//   namespace auv::core::inline AUV_CORE_VARIANT::guidance {
#pragma once

#if defined(AUV_CORE_FIXED)
#define AUV_CORE_VARIANT fx
#else
#define AUV_CORE_VARIANT fl
#endif
