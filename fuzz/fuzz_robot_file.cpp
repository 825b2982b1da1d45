// libFuzzer harness: robot files. Any input must end in a valid robot (whose FK is finite) or in one InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "armtraj/io/error.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/robot/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto robot = armtraj::io::load_robot_text(text, "fuzz/robot.yaml");
    robot.validate();
    bool moderate = robot.dof() <= 64;
    for (const auto& j : robot.joints)
      moderate = moderate && j.placement.translation().norm() < 1e100 && std::abs(j.lower) < 1e100 &&
                 std::abs(j.upper) < 1e100;
    if (moderate) {  // finite, moderate parameters must give a finite pose
      armtraj::robot::Kinematics kin(robot);
      armtraj::robot::JointVector q = armtraj::robot::JointVector::Zero(static_cast<Eigen::Index>(robot.dof()));
      for (std::size_t j = 0; j < robot.dof(); ++j)
        q[static_cast<Eigen::Index>(j)] = 0.5 * (robot.joints[j].lower + robot.joints[j].upper);
      if (!kin.forward(q).matrix().allFinite()) std::abort();
    }
  } catch (const armtraj::io::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
