// A path: a fixed-capacity sequence of segments (lines, arcs, helices).
//
// The capacity lives in the owning type; the tracker and the guidance take a
// capacity-free view (std::span) of it. Segments need not join end to start: LOS
// converges onto the next segment from wherever the vehicle is when it switches.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

template <std::size_t kCapacity>
class Path {
 public:
  static_assert(kCapacity > 0, "a path needs room for at least one segment");

  /// Appends a segment; refuses an invalid one (see `validate`) or one beyond capacity.
  [[nodiscard]] PathError add(const PathSegment& segment) {
    if (count_ >= kCapacity) {
      return PathError::kFull;
    }
    const PathError error = validate(segment);
    if (error != PathError::kOk) {
      return error;
    }
    segments_[count_] = segment;
    ++count_;
    return PathError::kOk;
  }

  /// Appends the segment of a factory result, or passes its error on.
  [[nodiscard]] PathError add(const SegmentResult& result) {
    if (result.error != PathError::kOk) {
      return result.error;
    }
    return add(result.segment);
  }

  void clear() { count_ = 0; }

  /// Every segment seen from an origin moved by (north_m, east_m) (see translate()).
  void translate(Real north_m, Real east_m) {
    for (std::size_t i = 0; i < count_; ++i) {
      guidance::translate(segments_[i], north_m, east_m);
    }
  }

  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] static constexpr std::size_t capacity() { return kCapacity; }

  [[nodiscard]] std::span<const PathSegment> segments() const {
    return std::span<const PathSegment>(segments_.data(), count_);
  }

  /// Sum of the horizontal segment lengths [m].
  [[nodiscard]] Real length_m() const {
    Real total = R(0);
    for (std::size_t i = 0; i < count_; ++i) {
      total += segment_length_m(segments_[i]);
    }
    return total;
  }

 private:
  std::array<PathSegment, kCapacity> segments_{};
  std::size_t count_ = 0;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
