#include "armtraj/robot/workspace.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_set>

namespace armtraj::robot {

Workspace sample_workspace(const Kinematics& kin, const WorkspaceOptions& opt) {
  if (opt.samples == 0) throw std::invalid_argument("workspace: samples is 0, expected >= 1");
  if (!(opt.voxel > 0)) throw std::invalid_argument("workspace: voxel must be > 0");
  const auto& joints = kin.robot().joints;
  std::mt19937_64 rng(opt.seed);
  Workspace ws;
  ws.points.reserve(opt.samples);
  JointVector q(static_cast<Eigen::Index>(joints.size()));
  std::unordered_set<std::uint64_t> cells;
  for (std::size_t s = 0; s < opt.samples; ++s) {
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const auto [lo, hi] = joints[i].sampling_range();
      q[static_cast<Eigen::Index>(i)] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    const Eigen::Vector3d p = kin.forward(q).translation();
    ws.points.push_back(p);
    auto cell = [&](double x) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / opt.voxel)) + (1 << 20)) & 0x1FFFFF;
    };
    cells.insert(cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42));
  }
  ws.min = ws.max = ws.points.front();
  for (const auto& p : ws.points) {
    ws.min = ws.min.cwiseMin(p);
    ws.max = ws.max.cwiseMax(p);
  }
  ws.voxels = cells.size();
  ws.volume_m3 = static_cast<double>(cells.size()) * opt.voxel * opt.voxel * opt.voxel;
  return ws;
}

}  // namespace armtraj::robot
