// libFuzzer harness: URDF text → robot chain. Every input must end in a robot or one InputError; a robot with
// moderate numbers must have a finite pose at its range midpoints.
#include <cmath>
#include <cstdint>
#include <string>

#include "armtraj/error.hpp"
#include "armtraj/io/urdf_file.hpp"
#include "armtraj/robot/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto robot = armtraj::io::load_urdf_text(text, "fuzz/robot.urdf");
    bool moderate = robot.dof() <= 64 && robot.tool.translation().norm() < 1e100;
    for (const auto& j : robot.joints)
      moderate = moderate && j.placement.translation().norm() < 1e100 && std::abs(j.sampling_range().first) < 1e100 &&
                 std::abs(j.sampling_range().second) < 1e100;
    if (moderate) {
      armtraj::robot::Kinematics kin(robot);
      armtraj::robot::JointVector q(static_cast<Eigen::Index>(robot.dof()));
      for (std::size_t j = 0; j < robot.dof(); ++j) {
        const auto [lo, hi] = robot.joints[j].sampling_range();
        q[static_cast<Eigen::Index>(j)] = 0.5 * (lo + hi);
      }
      if (!kin.forward(q).matrix().allFinite()) std::abort();
    }
  } catch (const armtraj::InputError&) {
  }
  return 0;
}
