#pragma once
/// @file workspace.hpp
/// Monte Carlo workspace (paper Section 2.2): seeded random configurations inside the joint ranges,
/// their end-effector points, bounds and a voxel volume estimate.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "armtraj/robot/kinematics.hpp"

namespace armtraj::robot {

struct WorkspaceOptions {
  std::size_t samples = 30000;  ///< paper: 30,000
  std::uint64_t seed = 1;
  double voxel = 0.02;  ///< edge of the voxels used for the volume estimate [m]
};

struct Workspace {
  std::vector<Eigen::Vector3d> points;                                           ///< end-effector origins [m]
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  ///< bounds [m]
  double volume_m3 = 0.0;  ///< occupied voxels × voxel volume [m³] (a lower estimate at finite samples)
  std::size_t voxels = 0;
};

/// q_i ~ U(lower_i, upper_i), independently, from one std::mt19937_64 seeded with `seed`.
Workspace sample_workspace(const Kinematics& kin, const WorkspaceOptions& opt);

}  // namespace armtraj::robot
