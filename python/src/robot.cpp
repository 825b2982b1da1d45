#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "armtraj/error.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/robot/dynamics.hpp"
#include "armtraj/robot/inverse_kinematics.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "bindings.hpp"

namespace armtraj::python {

namespace {
robot::JointVector joint_vector(const robot::Kinematics& kin, const double* q, std::size_t n, const char* what) {
  if (n != kin.dof())
    throw py::value_error(std::string(what) + ": " + std::to_string(n) + " values, expected " +
                          std::to_string(kin.dof()));
  require_finite(q, n, what);
  return Eigen::Map<const Eigen::VectorXd>(q, static_cast<Eigen::Index>(n));
}

/// A 4×4 rigid transform: finite, a rotation (orthonormal, determinant +1) and a last row 0 0 0 1.
robot::Frame frame(const Array& pose) {
  if (pose.ndim() != 2 || pose.shape(0) != 4 || pose.shape(1) != 4)
    throw py::value_error("pose: expected a 4×4 homogeneous transform");
  require_finite(pose.data(), 16, "pose");
  robot::Frame T = robot::Frame::Identity();
  const auto p = pose.unchecked<2>();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) T.matrix()(i, j) = p(i, j);
  const double ortho = (T.linear() * T.linear().transpose() - Eigen::Matrix3d::Identity()).norm();
  if (ortho > 1e-9 || T.linear().determinant() < 0)
    throw py::value_error("pose: the upper-left 3×3 block is not a rotation (orthonormal, determinant +1; off by " +
                          std::to_string(ortho) + ")");
  if (p(3, 0) != 0 || p(3, 1) != 0 || p(3, 2) != 0 || p(3, 3) != 1)
    throw py::value_error("pose: the last row is not 0 0 0 1");
  return T;
}

py::array_t<double> vector_array(const Eigen::VectorXd& v) {
  auto a = new_array({v.size()});
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

/// τ, M or g for one state (shape (dof,)) or a batch (K, dof): `f(q, qd, qdd)` gives the per-state matrix.
template <class F>
py::array_t<double> per_state(const robot::Kinematics& k, const Array& q, const Array* qd, const Array* qdd,
                              std::vector<py::ssize_t> one, const F& f) {
  if (q.ndim() != 1 && q.ndim() != 2) throw py::value_error("q: expected shape (dof,) or (K, dof)");
  for (const auto* a : {qd, qdd})
    if (a && (a->ndim() != q.ndim() || a->size() != q.size()))
      throw py::value_error("qd, qdd: expected the shape of q");
  const bool batch = q.ndim() == 2;
  const py::ssize_t K = batch ? q.shape(0) : 1, n = q.shape(batch ? 1 : 0);
  std::vector<py::ssize_t> shape = one;
  if (batch) shape.insert(shape.begin(), K);
  auto out = new_array(shape);
  py::ssize_t size = 1;
  for (auto s : one) size *= s;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k.dof()));
  for (py::ssize_t i = 0; i < K; ++i) {
    const auto qi = joint_vector(k, q.data() + i * n, static_cast<std::size_t>(n), "q");
    const auto vi = qd ? joint_vector(k, qd->data() + i * n, static_cast<std::size_t>(n), "qd") : zero;
    const auto ai = qdd ? joint_vector(k, qdd->data() + i * n, static_cast<std::size_t>(n), "qdd") : zero;
    const Eigen::MatrixXd m = f(qi, vi, ai);
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) out.mutable_data()[i * size + r * m.cols() + c] = m(r, c);
  }
  return out;
}

/// f(q) for q of shape (dof,) → shape `one`, or (K, dof) → (K, *one), filled row by row.
template <class F>
py::array_t<double> per_configuration(const robot::Kinematics& k, const Array& q, std::vector<py::ssize_t> one,
                                      const F& f) {
  return per_state(k, q, nullptr, nullptr, std::move(one),
                   [&](const auto& qi, const auto&, const auto&) { return f(qi); });
}

/// Every IK solution of `pose` inside the ranges (analytic for a spherical wrist, else every one the multi-start
/// numeric solver finds), sorted by joint distance to `near` (default zeros).
std::vector<py::array_t<double>> ik(const robot::Kinematics& kin, const Array& pose, const std::optional<Array>& near) {
  const auto T = frame(pose);
  robot::JointVector start = robot::JointVector::Zero(static_cast<Eigen::Index>(kin.dof()));
  if (near) {
    if (near->ndim() != 1) throw py::value_error("near: expected shape (dof,)");
    start = joint_vector(kin, near->data(), static_cast<std::size_t>(near->size()), "near");
  }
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

robot::Dynamics dynamics_of(const robot::Kinematics& k, const std::optional<py::dict>& payload,
                            const std::optional<std::array<double, 3>>& gravity) {
  if (!k.robot().has_dynamics())
    throw InputError("robot '" + k.robot().name + "' has no mass properties (URDF <inertial>, DH inertial)", "robot");
  Eigen::Vector3d g = robot::kStandardGravity;
  if (gravity) g = Eigen::Vector3d((*gravity)[0], (*gravity)[1], (*gravity)[2]);
  if (!g.allFinite()) throw py::value_error("gravity: expected 3 finite numbers [m/s^2]");
  return robot::Dynamics(k, g, payload ? inertial_from(*payload, "payload") : robot::Inertial{});
}

py::list matrix_list(const Eigen::Matrix4d& m) {
  py::list rows;
  for (int r = 0; r < 4; ++r) rows.append(py::make_tuple(m(r, 0), m(r, 1), m(r, 2), m(r, 3)));
  return rows;
}
robot::Frame frame_of_list(const py::handle& rows) {
  robot::Frame f = robot::Frame::Identity();
  const auto v = rows.cast<std::vector<std::vector<double>>>();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) f.matrix()(r, c) = v.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c));
  return f;
}
}  // namespace

py::dict inertial_dict(const robot::Inertial& in) {
  py::list I;
  for (int r = 0; r < 3; ++r) I.append(py::make_tuple(in.inertia(r, 0), in.inertia(r, 1), in.inertia(r, 2)));
  return py::dict(py::arg("mass") = in.mass, py::arg("com") = py::make_tuple(in.com.x(), in.com.y(), in.com.z()),
                  py::arg("inertia") = I);
}

robot::Inertial inertial_from(const py::handle& h, const std::string& what) {
  const auto d = h.cast<py::dict>();
  robot::Inertial in;
  for (const auto& [key, value] : d) {
    const auto k = key.cast<std::string>();
    if (k == "mass") {
      in.mass = value.cast<double>();
    } else if (k == "com") {
      const auto c = value.cast<std::vector<double>>();
      if (c.size() != 3) throw py::value_error(what + ".com: expected 3 numbers [m]");
      in.com = Eigen::Vector3d(c[0], c[1], c[2]);
    } else if (k == "inertia") {
      const auto rows = value.cast<std::vector<std::vector<double>>>();
      if (rows.size() != 3 || rows[0].size() != 3 || rows[1].size() != 3 || rows[2].size() != 3)
        throw py::value_error(what + ".inertia: expected a 3×3 matrix [kg m^2]");
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) in.inertia(r, c) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    } else {
      throw py::value_error(what + ": unknown key '" + k + "', expected mass, com, inertia");
    }
  }
  try {
    in.validate(what);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what(), what);
  }
  return in;
}

py::dict robot_state(const robot::Robot& r) {
  py::list joints;
  for (const auto& j : r.joints)
    joints.append(py::dict(py::arg("name") = j.name, py::arg("type") = util::name_of(j.type),
                           py::arg("placement") = matrix_list(j.placement.matrix()),
                           py::arg("axis") = py::make_tuple(j.axis.x(), j.axis.y(), j.axis.z()),
                           py::arg("lower") = j.lower, py::arg("upper") = j.upper,
                           py::arg("max_velocity") = j.max_velocity, py::arg("max_acceleration") = j.max_acceleration,
                           py::arg("max_jerk") = j.max_jerk, py::arg("inertial") = inertial_dict(j.inertial),
                           py::arg("max_torque") = j.max_torque,
                           py::arg("friction") = py::make_tuple(j.armature, j.viscous, j.coulomb)));
  py::object dh = py::none();
  if (r.dh) {
    py::list rows;
    for (const auto& d : r.dh->rows) rows.append(py::make_tuple(d.alpha, d.a, d.d, d.offset));
    dh = py::make_tuple(robot::to_string(r.dh->convention), rows);
  }
  py::list bodies;  // collision geometry, meshes with their triangles
  for (const auto& b : r.bodies) {
    py::list vertices, triangles;
    if (b.shape.mesh) {
      for (const auto& v : b.shape.mesh->vertices) vertices.append(py::make_tuple(v.x(), v.y(), v.z()));
      for (const auto& t : b.shape.mesh->triangles) triangles.append(py::make_tuple(t[0], t[1], t[2]));
    }
    bodies.append(
        py::dict(py::arg("name") = b.name, py::arg("frame") = b.frame, py::arg("pose") = matrix_list(b.pose.matrix()),
                 py::arg("shape") = util::name_of(b.shape.type),
                 py::arg("size") = py::make_tuple(b.shape.size.x(), b.shape.size.y(), b.shape.size.z()),
                 py::arg("radius") = b.shape.radius, py::arg("length") = b.shape.length, py::arg("vertices") = vertices,
                 py::arg("triangles") = triangles, py::arg("missing") = b.missing));
  }
  return py::dict(py::arg("name") = r.name, py::arg("source") = r.source, py::arg("base_frame") = r.base_frame,
                  py::arg("tool") = matrix_list(r.tool.matrix()), py::arg("joints") = joints, py::arg("dh") = dh,
                  py::arg("bodies") = bodies);
}

robot::Robot robot_from_state(const py::dict& d) {
  robot::Robot r;
  r.name = d["name"].cast<std::string>();
  r.source = d["source"].cast<std::string>();
  r.base_frame = d["base_frame"].cast<std::string>();
  r.tool = frame_of_list(d["tool"]);
  for (const auto& h : d["joints"].cast<py::list>()) {
    const auto j = h.cast<py::dict>();
    robot::Joint x;
    x.name = j["name"].cast<std::string>();
    x.type = util::parse_name<robot::JointType>(j["type"].cast<std::string>(), "type");
    x.placement = frame_of_list(j["placement"]);
    const auto a = j["axis"].cast<std::vector<double>>();
    x.axis = Eigen::Vector3d(a.at(0), a.at(1), a.at(2));
    x.lower = j["lower"].cast<double>();
    x.upper = j["upper"].cast<double>();
    x.max_velocity = j["max_velocity"].cast<double>();
    x.max_acceleration = j["max_acceleration"].cast<std::optional<double>>();
    x.max_jerk = j["max_jerk"].cast<std::optional<double>>();
    if (j.contains("inertial")) x.inertial = inertial_from(j["inertial"], "inertial");
    if (j.contains("max_torque")) x.max_torque = j["max_torque"].cast<std::optional<double>>();
    if (j.contains("friction"))
      std::tie(x.armature, x.viscous, x.coulomb) = j["friction"].cast<std::tuple<double, double, double>>();
    r.joints.push_back(std::move(x));
  }
  if (!d["dh"].is_none()) {
    const auto t = d["dh"].cast<py::tuple>();
    robot::DhTable table;
    table.convention = util::parse_name<robot::DhConvention>(t[0].cast<std::string>(), "convention");
    for (const auto& row : t[1].cast<std::vector<std::vector<double>>>())
      table.rows.push_back({row.at(0), row.at(1), row.at(2), row.at(3)});
    r.dh = table;
  }
  if (d.contains("bodies"))
    for (const auto& h : d["bodies"].cast<py::list>()) {
      const auto b = h.cast<py::dict>();
      robot::Body x;
      x.name = b["name"].cast<std::string>();
      x.frame = b["frame"].cast<std::size_t>();
      x.pose = frame_of_list(b["pose"]);
      x.shape.type = util::parse_name<geometry::ShapeType>(b["shape"].cast<std::string>(), "shape");
      const auto size = b["size"].cast<std::array<double, 3>>();
      x.shape.size = {size[0], size[1], size[2]};
      x.shape.radius = b["radius"].cast<double>();
      x.shape.length = b["length"].cast<double>();
      x.missing = b["missing"].cast<std::string>();
      if (x.shape.type == geometry::ShapeType::Mesh && x.missing.empty()) {
        auto mesh = std::make_shared<geometry::TriangleMesh>();
        for (const auto& v : b["vertices"].cast<std::vector<std::array<double, 3>>>())
          mesh->vertices.emplace_back(v[0], v[1], v[2]);
        for (const auto& t : b["triangles"].cast<std::vector<std::array<std::uint32_t, 3>>>())
          mesh->triangles.push_back(t);
        x.shape.mesh = std::move(mesh);
      }
      r.bodies.push_back(std::move(x));
    }
  r.validate();
  return r;
}

void bind_robot(py::module_& m) {
  py::class_<robot::Kinematics>(m, "Robot", "A serial arm (DH table or URDF chain; lengths in m, angles in rad).")
      .def_static(
          "paper", [] { return robot::Kinematics(robot::paper_robot()); }, "The paper's 6-axis casting-sorting arm.")
      .def_static(
          "from_file",
          [](const std::filesystem::path& path, const std::string& base, const std::string& tip) {
            return robot::Kinematics(io::load_robot(path.string(), {base, tip}));
          },
          py::arg("path"), py::kw_only(), py::arg("base") = "", py::arg("tip") = "",
          "A robot file (str or os.PathLike): DH YAML or URDF (docs/file-formats.md); for a URDF tree, base/tip "
          "choose the chain — any two links, up and down the tree (default: the root and the only leaf). InputError "
          "names the file, line and field or element.")
      .def_property_readonly("name", [](const robot::Kinematics& k) { return k.robot().name; })
      .def_property_readonly("dof", &robot::Kinematics::dof, "number of joints")
      .def_property_readonly(
          "base_frame", [](const robot::Kinematics& k) { return k.robot().base_frame; },
          "the frame positions are given in (URDF: the chain's base link)")
      .def_property_readonly("joint_names",
                             [](const robot::Kinematics& k) {
                               std::vector<std::string> n;
                               for (const auto& j : k.robot().joints) n.push_back(j.name);
                               return n;
                             })
      .def_property_readonly(
          "joint_types",
          [](const robot::Kinematics& k) {
            std::vector<std::string> n;
            for (const auto& j : k.robot().joints) n.push_back(util::name_of(j.type));
            return n;
          },
          "revolute, continuous or prismatic per joint (prismatic values in m, m/s, …)")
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
          [](const robot::Kinematics& k, const Array& q) {
            return per_configuration(k, q, {4, 4}, [&](const auto& qi) { return k.forward(qi).matrix(); });
          },
          py::arg("q"),
          "End-effector pose: a 4×4 homogeneous transform (translation in m) for q of shape (dof,), or (K, 4, 4) for "
          "a batch (K, dof). ValueError for a wrong shape or a NaN/inf joint value.")
      .def(
          "jacobian",
          [](const robot::Kinematics& k, const Array& q) {
            return per_configuration(k, q, {6, static_cast<py::ssize_t>(k.dof())},
                                     [&](const auto& qi) { return Eigen::MatrixXd(k.jacobian(qi)); });
          },
          py::arg("q"),
          "Geometric Jacobian, 6 × dof (or (K, 6, dof) for a batch): rows vx, vy, vz [m/s], ωx, ωy, ωz [rad/s] per "
          "joint rate [rad/s or m/s].")
      .def_property_readonly(
          "has_dynamics", [](const robot::Kinematics& k) { return k.robot().has_dynamics(); },
          "True when the links have mass properties (URDF <inertial>, DH inertial): the dynamics can be computed")
      .def_property_readonly(
          "torque_limits",
          [](const robot::Kinematics& k) {
            std::vector<double> t;
            for (const auto& j : k.robot().joints) t.push_back(j.max_torque.value_or(INFINITY));
            return t;
          },
          "per joint [N m, or N for a prismatic joint] (URDF effort; inf: none)")
      .def_property_readonly(
          "link_inertials",
          [](const robot::Kinematics& k) {
            py::list l;
            for (const auto& j : k.robot().joints) l.append(inertial_dict(j.inertial));
            return l;
          },
          "per joint the link it moves: {mass [kg], com [m], inertia [kg m^2] about the centre of mass}, in the "
          "joint's frame")
      .def(
          "inverse_dynamics",
          [](const robot::Kinematics& k, const Array& q, const Array& qd, const Array& qdd,
             const std::optional<py::dict>& payload, const std::optional<std::array<double, 3>>& gravity) {
            const auto dyn = dynamics_of(k, payload, gravity);
            return per_state(
                k, q, &qd, &qdd, {static_cast<py::ssize_t>(k.dof())},
                [&](const auto& a, const auto& b, const auto& c) { return dyn.inverse_dynamics(a, b, c); });
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), py::kw_only(), py::arg("payload") = py::none(),
          py::arg("gravity") = py::none(),
          "Joint torques tau(q, qd, qdd) [N m, or N for a prismatic joint] by recursive Newton-Euler, friction "
          "included: "
          "shape (dof,), or (K, dof) for a batch. payload: {mass, com, inertia} in the end-effector frame; gravity: "
          "[m/s²] in the base frame (default 9.80665 down z). InputError for a robot without mass properties.")
      .def(
          "mass_matrix",
          [](const robot::Kinematics& k, const Array& q, const std::optional<py::dict>& payload) {
            const auto dyn = dynamics_of(k, payload, std::nullopt);
            const auto n = static_cast<py::ssize_t>(k.dof());
            return per_state(k, q, nullptr, nullptr, {n, n},
                             [&](const auto& a, const auto&, const auto&) { return dyn.mass_matrix(a); });
          },
          py::arg("q"), py::kw_only(), py::arg("payload") = py::none(),
          "Joint-space inertia M(q) [kg m^2], armatures included: (dof, dof), or (K, dof, dof) for a batch.")
      .def(
          "gravity",
          [](const robot::Kinematics& k, const Array& q, const std::optional<py::dict>& payload,
             const std::optional<std::array<double, 3>>& gravity) {
            const auto dyn = dynamics_of(k, payload, gravity);
            return per_state(k, q, nullptr, nullptr, {static_cast<py::ssize_t>(k.dof())},
                             [&](const auto& a, const auto&, const auto&) { return dyn.gravity(a); });
          },
          py::arg("q"), py::kw_only(), py::arg("payload") = py::none(), py::arg("gravity") = py::none(),
          "g(q): the torque that holds the arm still [N m]: (dof,) or (K, dof).")
      .def("ik", &ik, py::arg("pose"), py::kw_only(), py::arg("near") = py::none(),
           "Every inverse-kinematics solution of a 4×4 pose inside the joint ranges, nearest to `near` first. "
           "ValueError when the pose is not a rigid transform or holds NaN.")
      .def(py::pickle([](const robot::Kinematics& k) { return robot_state(k.robot()); },
                      [](const py::dict& d) { return robot::Kinematics(robot_from_state(d)); }))
      .def("__repr__", [](const robot::Kinematics& k) {
        return "<armtraj.Robot '" + k.robot().name + "' with " + std::to_string(k.dof()) + " joints>";
      });
}

}  // namespace armtraj::python
