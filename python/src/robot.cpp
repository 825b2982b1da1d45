#include <pybind11/stl.h>

#include <algorithm>

#include "armtraj/io/robot_file.hpp"
#include "armtraj/robot/inverse_kinematics.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "bindings.hpp"

namespace armtraj::python {

namespace {
robot::JointVector joint_vector(const robot::Kinematics& kin, const py::handle& q) {
  const auto v = to_vector(q, "q");
  if (v.size() != kin.dof())
    throw py::value_error("q: " + std::to_string(v.size()) + " values, expected " + std::to_string(kin.dof()));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

robot::Frame frame(const py::handle& pose) {
  const auto rows = to_rows(pose, "pose");
  if (rows.size() != 4 || rows[0].size() != 4) throw py::value_error("pose: expected a 4×4 homogeneous transform");
  robot::Frame T = robot::Frame::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) T.matrix()(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return T;
}

py::array_t<double> vector_array(const Eigen::VectorXd& v) {
  auto a = new_array({v.size()});
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

/// Every IK solution of `pose` inside the ranges (analytic for a spherical wrist, else every one the multi-start
/// numeric solver finds), sorted by joint distance to `near` (default zeros).
std::vector<py::array_t<double>> ik(const robot::Kinematics& kin, const py::handle& pose, const py::object& near) {
  const auto T = frame(pose);
  const robot::JointVector start =
      near.is_none() ? robot::JointVector::Zero(static_cast<Eigen::Index>(kin.dof())) : joint_vector(kin, near);
  std::vector<robot::IkSolution> sols;
  {
    py::gil_scoped_release release;
    sols = robot::inverse_kinematics(kin, T, start);
  }
  std::erase_if(sols, [](const auto& s) { return !s.within_limits; });
  std::vector<py::array_t<double>> out;
  for (const auto& s : sols) out.push_back(vector_array(s.q));
  return out;
}
}  // namespace

void bind_robot(py::module_& m) {
  py::class_<robot::Kinematics>(m, "Robot", "A serial arm (DH table or URDF chain; lengths in m, angles in rad).")
      .def_static(
          "paper", [] { return robot::Kinematics(robot::paper_robot()); }, "The paper's 6-axis casting-sorting arm.")
      .def_static(
          "from_file",
          [](const std::string& path, const std::string& base, const std::string& tip) {
            return robot::Kinematics(io::load_robot(path, {base, tip}));
          },
          py::arg("path"), py::kw_only(), py::arg("base") = "", py::arg("tip") = "",
          "A robot file: DH YAML or URDF (docs/file-formats.md); for a URDF tree, base/tip choose the chain "
          "(default: the root and the only leaf). InputError names the file, line and field or element.")
      .def_property_readonly("name", [](const robot::Kinematics& k) { return k.robot().name; })
      .def_property_readonly("dof", &robot::Kinematics::dof, "number of joints")
      .def_property_readonly("joint_names",
                             [](const robot::Kinematics& k) {
                               std::vector<std::string> n;
                               for (const auto& j : k.robot().joints) n.push_back(j.name);
                               return n;
                             })
      .def_property_readonly(
          "joint_ranges",
          [](const robot::Kinematics& k) {
            Eigen::MatrixXd r(static_cast<Eigen::Index>(k.dof()), 2);
            for (std::size_t j = 0; j < k.dof(); ++j)
              r.row(static_cast<Eigen::Index>(j)) << k.robot().joints[j].lower, k.robot().joints[j].upper;
            return to_array(r);
          },
          "(dof, 2) array of [lower, upper] per joint [rad or m]")
      .def(
          "fk",
          [](const robot::Kinematics& k, const py::handle& q) {
            return to_array(k.forward(joint_vector(k, q)).matrix());
          },
          py::arg("q"), "End-effector pose: 4×4 homogeneous transform (translation in m).")
      .def(
          "jacobian",
          [](const robot::Kinematics& k, const py::handle& q) { return to_array(k.jacobian(joint_vector(k, q))); },
          py::arg("q"), "Geometric Jacobian, 6 × dof: rows vx, vy, vz [m/s], ωx, ωy, ωz [rad/s] per joint rate.")
      .def("ik", &ik, py::arg("pose"), py::kw_only(), py::arg("near") = py::none(),
           "Every inverse-kinematics solution of a 4×4 pose inside the joint ranges, nearest to `near` first.")
      .def("__repr__", [](const robot::Kinematics& k) {
        return "<armtraj.Robot '" + k.robot().name + "' with " + std::to_string(k.dof()) + " joints>";
      });
}

}  // namespace armtraj::python
