// Track comparison at equal progress: both runs are interpolated linearly in progress on
// one uniform grid; only samples where the progress increases are used (in the start-up
// transient the closest point can stand still).
#include "host_sim/mission/track_compare.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace auv::sim {
namespace {

struct TrackPoint {
  double progress, x, y, z;
};

std::string read_track(const std::string& file, std::vector<TrackPoint>& out) {
  std::ifstream in(file);
  if (!in)
    return file + ": cannot read";
  std::string line;
  if (!std::getline(in, line))
    return file + ": empty";
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string name;
    while (std::getline(ss, name, ','))
      names.push_back(name);
  }
  const auto col = [&](const char* n) {
    const auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  };
  const int ix = col("x"), iy = col("y"), iz = col("z"), ip = col("progress");
  if (ix < 0 || iy < 0 || iz < 0 || ip < 0)
    return file + ": not a mission log (needs x,y,z,progress)";
  double last = -1e300;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
      v.push_back(std::strtod(cell.c_str(), nullptr));
    if (static_cast<int>(v.size()) != static_cast<int>(names.size()))
      return file + ": ragged row";
    if (v[ip] > last) {
      out.push_back({v[ip], v[ix], v[iy], v[iz]});
      last = v[ip];
    }
  }
  if (out.size() < 2)
    return file + ": fewer than two samples";
  return "";
}

}  // namespace

namespace {

// The point of a track at `progress` by linear interpolation; `hint` walks forward.
TrackPoint at_progress(const std::vector<TrackPoint>& t, double progress, std::size_t& hint) {
  while (hint + 2 < t.size() && t[hint + 1].progress < progress)
    ++hint;
  const TrackPoint& p0 = t[hint];
  const TrackPoint& p1 = t[hint + 1];
  const double f = std::clamp((progress - p0.progress) / (p1.progress - p0.progress), 0.0, 1.0);
  // (1 - f) a + f b is exact at both ends: a run compared with itself gives 0.
  const auto lerp = [f](double u, double v) { return (1.0 - f) * u + f * v; };
  return {progress, lerp(p0.x, p1.x), lerp(p0.y, p1.y), lerp(p0.z, p1.z)};
}

}  // namespace

TrackDifference compare_tracks(const std::string& log_a, const std::string& log_b,
                               double from_progress_m) {
  TrackDifference d;
  std::vector<TrackPoint> a, b;
  if (std::string e = read_track(log_a, a); !e.empty())
    return {false, e};
  if (std::string e = read_track(log_b, b); !e.empty())
    return {false, e};
  d.from_progress_m = std::max({from_progress_m, a.front().progress, b.front().progress});
  d.to_progress_m = std::min(a.back().progress, b.back().progress);
  if (!(d.to_progress_m > d.from_progress_m))
    return {false, "the two runs share no progress range"};
  // Both tracks on one uniform progress grid: the result does not depend on which run is
  // A, nor on how fast either went.
  constexpr double kGridM = 0.25;
  const int n = static_cast<int>(std::floor((d.to_progress_m - d.from_progress_m) / kGridM)) + 1;
  double sum_h2 = 0, sum_z2 = 0;
  std::size_t ia = 0, ib = 0;
  for (int i = 0; i < n; ++i) {
    const double s = d.from_progress_m + i * kGridM;
    const TrackPoint pa = at_progress(a, s, ia);
    const TrackPoint pb = at_progress(b, s, ib);
    const double h = std::hypot(pa.x - pb.x, pa.y - pb.y);
    const double dz = pa.z - pb.z;
    sum_h2 += h * h;
    sum_z2 += dz * dz;
    d.horizontal_max_m = std::max(d.horizontal_max_m, h);
    d.depth_max_m = std::max(d.depth_max_m, std::fabs(dz));
    ++d.samples;
  }
  d.horizontal_rms_m = std::sqrt(sum_h2 / d.samples);
  d.depth_rms_m = std::sqrt(sum_z2 / d.samples);
  d.ok = true;
  return d;
}

}  // namespace auv::sim
