// Fixed-size Eigen types of the plant (double precision, no heap).
#pragma once

#include <Eigen/Dense>

namespace auv::sim {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

}  // namespace auv::sim
