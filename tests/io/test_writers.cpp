// The writers in SI units: random chains with prismatic joints written to CSV, ROS YAML and summary.json, every
// number read back against the values the test itself wrote into the URDF and the task (metres, radians) and
// against an independent KDL chain built from the same XML; the ROS file's points, interpolated as a controller does
// (cubic Hermite), against the 1-ms trajectory and the limits.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <nlohmann/json.hpp>

#include "armtraj/io/results.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/plan/planner.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;

namespace {
/// One random joint as the test writes it: the numbers are the truth the outputs are checked against.
struct RandomJoint {
  bool prismatic = false;
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;  // origin [m], [rad]
  double ax = 0, ay = 0, az = 1;                             // axis
  double lower = 0, upper = 0, velocity = 0;                 // [m or rad], [m/s or rad/s]
};

struct RandomChain {
  std::vector<RandomJoint> joints;
  std::string xml;
};

RandomChain random_chain(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  RandomChain c;
  const int n = std::uniform_int_distribution<int>(2, 6)(g);
  const int rail = std::uniform_int_distribution<int>(0, n - 1)(g);  // at least one prismatic joint
  std::ostringstream x;
  x.precision(17);
  x << "<robot name=\"chain\">\n<link name=\"ground\"/>\n";
  for (int i = 0; i < n; ++i) {
    RandomJoint j;
    j.prismatic = i == rail || u(g) > 0.4;
    j.x = 0.4 * u(g), j.y = 0.4 * u(g), j.z = 0.4 * u(g);
    j.roll = 3 * u(g), j.pitch = 1.5 * u(g), j.yaw = 3 * u(g);
    j.ax = u(g), j.ay = u(g), j.az = u(g) + 2;
    j.lower = j.prismatic ? 0.5 * u(g) - 0.6 : -1.5 - u(g);
    j.upper = j.prismatic ? j.lower + 0.3 + 1.5 * (u(g) + 1) : 1.5 + u(g);
    j.velocity = j.prismatic ? 0.3 + 0.2 * u(g) : 2 + u(g);
    x << "<link name=\"l" << i << "\"/>\n<joint name=\"j" << i << "\" type=\""
      << (j.prismatic ? "prismatic" : "revolute") << "\"><parent link=\""
      << (i ? fmt::format("l{}", i - 1) : std::string("ground")) << "\"/><child link=\"l" << i << "\"/><origin xyz=\""
      << j.x << " " << j.y << " " << j.z << "\" rpy=\"" << j.roll << " " << j.pitch << " " << j.yaw
      << "\"/><axis xyz=\"" << j.ax << " " << j.ay << " " << j.az << "\"/><limit lower=\"" << j.lower << "\" upper=\""
      << j.upper << "\" velocity=\"" << j.velocity << "\" effort=\"1\"/></joint>\n";
    c.joints.push_back(j);
  }
  x << "</robot>\n";
  c.xml = x.str();
  return c;
}

/// The independent oracle: the chain as KDL segments from the test's own numbers (metres), as kdl_parser builds them.
KDL::Chain kdl_of(const RandomChain& c) {
  KDL::Chain ch;
  for (std::size_t i = 0; i < c.joints.size(); ++i) {
    const auto& j = c.joints[i];
    const KDL::Frame F(KDL::Rotation::RPY(j.roll, j.pitch, j.yaw), KDL::Vector(j.x, j.y, j.z));
    KDL::Vector axis(j.ax, j.ay, j.az);
    axis.Normalize();
    const KDL::Joint kj(fmt::format("j{}", i), F.p, F.M * axis,
                        j.prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
    ch.addSegment(KDL::Segment(fmt::format("l{}", i), kj, F));
  }
  return ch;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) out.push_back(c);
  return out;
}

/// Data rows of a CSV file (comment lines and the header skipped; the header and the comments returned).
std::vector<std::vector<double>> csv_rows(const fs::path& p, std::string& header, std::vector<std::string>& comments) {
  std::ifstream f(p);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    if (line.rfind("#", 0) == 0) {
      comments.push_back(line);
    } else if (header.empty()) {
      header = line;
    } else {
      std::vector<double> r;
      for (const auto& c : split(line)) r.push_back(std::stod(c));
      rows.push_back(r);
    }
  }
  return rows;
}

/// The cubic Hermite interpolant through (t0, q0, v0), (t1, q1, v1) at t: position, velocity, acceleration.
std::array<double, 3> hermite(double t0, double q0, double v0, double t1, double q1, double v1, double t) {
  const double h = t1 - t0, s = (t - t0) / h;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s,
               h11 = s * s * s - s * s;
  const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -6 * s * s + 6 * s, d11 = 3 * s * s - 2 * s;
  const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -12 * s + 6, e11 = 6 * s - 2;
  return {h00 * q0 + h10 * h * v0 + h01 * q1 + h11 * h * v1, (d00 * q0 + d01 * q1) / h + d10 * v0 + d11 * v1,
          (e00 * q0 + e01 * q1) / (h * h) + (e10 * v0 + e11 * v1) / h};
}
}  // namespace

// 200 random chains with prismatic joints (seeded): the files hold the URDF's own SI numbers, checked against the
// test's values and an independent KDL chain — a factor 1000 anywhere fails.
TEST(SiUnits, RandomChainsWithPrismaticJointsWriteSiNumbersInEveryFile) {
  std::mt19937_64 g(20261216);
  test::TempDir tmp("armtraj_writers_");
  for (int n = 0; n < test::cases(200); ++n) {
    const RandomChain c = random_chain(g);
    const std::size_t nj = c.joints.size();
    const auto dir = tmp.path / std::to_string(n);
    fs::create_directories(dir);
    std::ofstream(dir / "chain.urdf") << c.xml;
    // three joint-space waypoints inside the ranges, in the joints' own units
    std::vector<std::vector<double>> wp(3, std::vector<double>(nj));
    std::uniform_real_distribution<double> s(0.05, 0.95);
    for (auto& w : wp)
      for (std::size_t j = 0; j < nj; ++j) w[j] = c.joints[j].lower + s(g) * (c.joints[j].upper - c.joints[j].lower);
    std::ostringstream task;
    task.precision(17);
    task << "name: chain\nrobot: chain.urdf\nwaypoints:\n  joint:\n";
    for (const auto& w : wp) {
      task << "    - [";
      for (std::size_t j = 0; j < nj; ++j) task << (j ? ", " : "") << w[j];
      task << "]\n";
    }
    task << "limits: {from_robot: true, acceleration: [";
    for (std::size_t j = 0; j < nj; ++j) task << (j ? ", " : "") << (c.joints[j].prismatic ? 0.8 : 2.0);
    task << "], jerk: [";
    for (std::size_t j = 0; j < nj; ++j) task << (j ? ", " : "") << (c.joints[j].prismatic ? 4.0 : 20.0);
    task << "]}\nmethod: " << (n % 2 ? "stop" : "smooth") << "\nros_period: knots\n";
    std::ofstream(dir / "task.yaml") << task.str();
    const auto out = plan::run_plan(io::load_task((dir / "task.yaml").string()));
    {
      io::OutputFolder folder((dir / "out").string(), "--out out");
      io::WriteOptions wo;
      wo.outputs = {"csv", "ros", "json"};
      (void)io::write_plan(out, folder, wo);
      folder.commit();
    }
    const std::string method = out.results.front().optimizer;
    // CSV: joint-named columns, the unit of each from the joint's type, the waypoints and limits in SI
    std::string header;
    std::vector<std::string> comments;
    const auto rows = csv_rows(dir / "out" / ("trajectory_" + method + ".csv"), header, comments);
    std::string want_header = "t", want_units = "# units: t [s]";
    for (const char* p : {"q", "qd", "qdd"}) {
      for (std::size_t j = 0; j < nj; ++j) want_header += fmt::format(",{}_j{}", p, j);
      const char* suffix = p == std::string("q") ? "" : p == std::string("qd") ? "/s" : "/s^2";
      const bool all_slide = std::all_of(c.joints.begin(), c.joints.end(), [](auto& j) { return j.prismatic; });
      if (all_slide) {
        want_units += fmt::format(", {}_<joint> [m{}]", p, suffix);
        continue;
      }
      want_units += fmt::format(", {}_<joint> [", p);
      for (std::size_t j = 0; j < nj; ++j)
        want_units += fmt::format("{}{}{}", j ? " " : "", c.joints[j].prismatic ? "m" : "rad", suffix);
      want_units += "]";
    }
    ASSERT_EQ(header, want_header);
    ASSERT_EQ(comments.back(), want_units);
    for (std::size_t j = 0; j < nj; ++j) {
      ASSERT_NEAR(rows.front()[1 + j], wp[0][j], 1e-12) << "start [m or rad]";
      ASSERT_NEAR(rows.back()[1 + j], wp[2][j], 1e-9) << "end [m or rad]";
    }
    for (const auto& r : rows)
      for (std::size_t j = 0; j < nj; ++j) {
        ASSERT_GE(r[1 + j], c.joints[j].lower - 1e-12);
        ASSERT_LE(r[1 + j], c.joints[j].upper + 1e-12);
        ASSERT_LE(std::abs(r[1 + nj + j]), c.joints[j].velocity * (1 + 1e-9)) << "URDF velocity [m/s or rad/s]";
      }
    // the end-effector path against KDL from the test's numbers, in metres
    header.clear();
    comments.clear();
    const auto ee = csv_rows(dir / "out" / ("ee_path_" + method + ".csv"), header, comments);
    ASSERT_EQ(ee.size(), rows.size());
    const KDL::Chain chain = kdl_of(c);  // the solver keeps a reference
    KDL::ChainFkSolverPos_recursive fk(chain);
    for (std::size_t k = 0; k < rows.size(); k += std::max<std::size_t>(1, rows.size() / 7)) {
      KDL::JntArray q(nj);
      for (std::size_t j = 0; j < nj; ++j) q(j) = rows[k][1 + j];
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(q, F), 0);
      for (int i = 0; i < 3; ++i) ASSERT_NEAR(ee[k][1 + i], F.p[i], 1e-12) << "ee path [m] at row " << k;
    }
    // ROS YAML: frame, names, the waypoints at their instants (knots include them), in SI
    const YAML::Node ros = YAML::LoadFile((dir / "out" / ("ros_joint_trajectory_" + method + ".yaml")).string());
    ASSERT_EQ(ros["header"]["frame_id"].as<std::string>(), "ground");
    ASSERT_EQ(ros["joint_names"].size(), nj);
    const auto& pts = ros["points"];
    const auto& seg = out.results.front().joints[0].segment_times;
    const double t1 = seg[0], t_end = seg[0] + seg[1];
    std::size_t at_waypoints = 0;
    for (const auto& p : pts) {
      const double t = p["time_from_start"]["sec"].as<double>() + 1e-9 * p["time_from_start"]["nanosec"].as<double>();
      const auto q = p["positions"].as<std::vector<double>>();
      for (const auto& [tw, w] : {std::pair{0.0, wp[0]}, std::pair{t1, wp[1]}, std::pair{t_end, wp[2]}})
        if (std::abs(t - tw) < 1e-9) {
          ++at_waypoints;
          for (std::size_t j = 0; j < nj; ++j) ASSERT_NEAR(q[j], w[j], 1e-6) << "ROS position at a waypoint [m/rad]";
        }
    }
    ASSERT_EQ(at_waypoints, 3u);
    // summary.json: the limits exactly as the URDF gives them
    const auto sj = nlohmann::json::parse(test::slurp(dir / "out" / "summary.json"));
    for (std::size_t j = 0; j < nj; ++j) {
      ASSERT_EQ(sj["limits"][j]["range"][0].get<double>(), c.joints[j].lower);
      ASSERT_EQ(sj["limits"][j]["range"][1].get<double>(), c.joints[j].upper);
      ASSERT_EQ(sj["limits"][j]["velocity"].get<double>(), c.joints[j].velocity);
      ASSERT_EQ(sj["waypoints"][1][j].get<double>(), wp[1][j]);
    }
  }
}

// The ROS file at the default 8-ms period, interpolated by a cubic Hermite through its points (positions and
// velocities, as joint_trajectory_controller does), stays within 1e-4 rad of the trajectory sampled at 0.1 ms and
// within the limits; at "knots" the interpolation of the piecewise-cubic methods is exact.
TEST(RosFile, HermiteThroughItsPointsFollowsTheTrajectoryWithinTheLimits) {
  for (const std::string method : {"smooth", "stop", "bspline", "spline353"}) {
    auto task = plan::paper_task();
    task.method = method;
    task.optimizers = {"gkso"};
    task.certify = false;
    const auto out = plan::run_plan(task);
    const auto& r = out.results.front();
    for (const double period : {task.ros_period, 0.0}) {
      const auto pts = io::ros_points(r.trajectory, period);
      double worst = 0, over_v = 0, over_a = 0;
      std::size_t k = 0;
      for (double t = 0; t <= r.trajectory.duration(); t += 1e-4) {
        while (k + 2 < pts.size() && pts[k + 1].t <= t) ++k;
        const auto exact = r.trajectory.at(t);
        for (std::size_t j = 0; j < exact.q.size(); ++j) {
          const auto h =
              hermite(pts[k].t, pts[k].q[j], pts[k].qd[j], pts[k + 1].t, pts[k + 1].q[j], pts[k + 1].qd[j], t);
          worst = std::max(worst, std::abs(h[0] - exact.q[j]));
          over_v = std::max(over_v, std::abs(h[1]) / out.limits[j].max_velocity - 1);
          over_a = std::max(over_a, std::abs(h[2]) / out.limits[j].max_acceleration - 1);
        }
      }
      const bool cubic = method == "smooth" || method == "stop";
      SCOPED_TRACE(method + (period > 0 ? " at 8 ms and the knots" : " at the knots only"));
      if (period == 0 && !cubic) continue;  // knots alone suit piecewise-cubic methods only (docs/file-formats.md)
      std::printf("%s, %s: %zu points, Hermite off by %.3g rad, velocity %.3g and acceleration %.3g over (relative)\n",
                  method.c_str(), period > 0 ? "8 ms" : "knots", pts.size(), worst, over_v, over_a);
      EXPECT_LT(worst, cubic ? 1e-9 : 1e-4) << "[rad], " << pts.size() << " points";
      EXPECT_LE(over_v, 1e-9) << "velocity over its limit (relative)";
      EXPECT_LE(over_a, cubic ? 1e-5 : 1e-4) << "acceleration over its limit (relative)";
      EXPECT_LE(pts.size(), r.trajectory.knots().size() + (period > 0 ? r.trajectory.duration() / period + 1 : 0));
    }
  }
}
