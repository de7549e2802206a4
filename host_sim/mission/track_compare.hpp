// Distance between two runs' tracks at equal path progress: how far apart the vehicle is
// in the two runs when it has come equally far along the path (the paper: "the two
// tracks are nearly identical" with and without current).
#pragma once

#include <string>

namespace auv::sim {

struct TrackDifference {
  bool ok = false;
  std::string error;
  int samples = 0;
  double from_progress_m = 0, to_progress_m = 0;
  double horizontal_rms_m = 0, horizontal_max_m = 0;
  double depth_rms_m = 0, depth_max_m = 0;
};

/// Compares the log.csv files of two mission runs over the progress both cover, from
/// `from_progress_m` on (0: all of it).
TrackDifference compare_tracks(const std::string& log_a, const std::string& log_b,
                               double from_progress_m);

}  // namespace auv::sim
