// The paper's spiral flown by a kinematic vehicle that holds the reference heading:
// checks the whole guidance chain (tracking, LOS, crab, reference model with its
// feedforward, completion) with and without the paper's 0.25 m/s current towards east.
#include <CppUTest/TestHarness.h>

#include <array>
#include <cmath>

#include "firmware/core/guidance/guidance.hpp"
#include "firmware/core/guidance/paper_mission.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kDt = 0.1;

struct SpiralRun {
  bool completed = false;
  double completed_at_s = 0.0;
  double steady_cross_track_max_m = 0.0;  ///< t >= 120 s
  double steady_depth_rate_error_mps = 0.0;
};

SpiralRun fly(double current_east_mps) {
  const SegmentResult helix = make_paper_spiral();
  CHECK(helix.error == PathError::kOk);
  const std::array<PathSegment, 1> path{helix.segment};
  Guidance guidance;
  CHECK(guidance.set_path(path) == GuidanceError::kOk);

  const StartPose pose = paper_start_pose();
  double n = pose.position.north_m;
  double e = pose.position.east_m;
  double psi = pose.heading_rad;
  double r = 0.0;
  const double slope = 10.0 / (2 * 3.14159265358979323846 * 30.0);
  SpiralRun run;
  for (int k = 0; k < 5000 && !run.completed; ++k) {
    // Ideal heading loop: the vehicle turns exactly as the reference does.
    const double vn = 1.8 * std::cos(psi);
    const double ve = 1.8 * std::sin(psi) + current_east_mps;
    GuidanceInputs in;
    in.position = NedPoint{R(n), R(e), R(0.5)};
    in.heading_rad = R(psi);
    in.yaw_rate_rps = R(r);
    in.ground_north_mps = R(vn);
    in.ground_east_mps = R(ve);
    const GuidanceOutput out = guidance.update(in, R(kDt));
    CHECK(out.status == GuidanceStatus::kOk);
    const double t = k * kDt;
    if (t >= 120.0 && !out.complete) {
      run.steady_cross_track_max_m =
          std::fmax(run.steady_cross_track_max_m, std::fabs(out.cross_track_m));
      // On the path, dz_d/dt is the slope times the speed along it.
      const double along = vn * std::cos(out.path_course_rad) + ve * std::sin(out.path_course_rad);
      run.steady_depth_rate_error_mps = std::fmax(
          run.steady_depth_rate_error_mps, std::fabs(out.depth_rate_desired_mps - slope * along));
    }
    if (out.complete) {
      run.completed = true;
      run.completed_at_s = t;
    }
    psi = out.heading_ref_rad;
    r = out.heading_rate_ref_rps;
    n += vn * kDt;
    e += ve * kDt;
  }
  return run;
}

}  // namespace

TEST_GROUP(PaperMission){};

TEST(PaperMission, KinematicVehicleFollowsTheSpiralWithoutCurrent) {
  const SpiralRun run = fly(0.0);
  CHECK(run.completed);
  // Three turns of 2 pi 30 m at 1.8 m/s take 314 s, plus the approach.
  CHECK(run.completed_at_s > 314.0 && run.completed_at_s < 340.0);
  // One tick of heading delay in this loop costs Delta r dt = 10.6 * 0.06 * 0.1 m.
  CHECK(run.steady_cross_track_max_m < 0.15);
  CHECK(run.steady_depth_rate_error_mps < 0.01);
}

TEST(PaperMission, KinematicVehicleFollowsTheSpiralInTheCurrent) {
  const SpiralRun run = fly(0.25);
  CHECK(run.completed);
  // The crab angle turns with the vehicle; without its rate in the reference model's
  // feedforward this would be about 0.7 m.
  CHECK(run.steady_cross_track_max_m < 0.3);
  CHECK(run.steady_depth_rate_error_mps < 0.01);
}
