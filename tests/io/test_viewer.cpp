// The viewer's scene document against the plan it describes: every result's segments rebuild the same trajectory
// (bitwise, at seeded random instants), the chain in the document composes to the library's forward kinematics (a
// second implementation of the composition, in this test), the torque samples are the plan's; odd names cannot leave
// the page's script element; a document that is not a scene is refused.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "armtraj/error.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/io/viewer.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;
using nlohmann::json;

namespace {
Eigen::Matrix4d matrix_of(const json& m) {
  Eigen::Matrix4d a;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a(r, c) = m.at(4 * r + c).get<double>();
  return a;
}

/// The end effector of the document's chain at q: placement · motion per joint, then the tool.
Eigen::Matrix4d chain_fk(const json& robot, const std::vector<double>& q) {
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& j = robot["joints"][i];
    const Eigen::Vector3d u(j["axis"][0].get<double>(), j["axis"][1].get<double>(), j["axis"][2].get<double>());
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (j["type"] == "prismatic")
      m.block<3, 1>(0, 3) = u * q[i];
    else
      m.block<3, 3>(0, 0) = Eigen::AngleAxisd(q[i], u).toRotationMatrix();
    f = f * matrix_of(j["placement"]) * m;
  }
  return f * matrix_of(robot["tool"]);
}

/// The trajectory the document's segments describe.
trajectory::Trajectory rebuilt(const json& segments) {
  std::vector<trajectory::JointTrack> tracks;
  for (const auto& joint : segments) {
    trajectory::JointTrack t;
    for (const auto& s : joint) {
      trajectory::Segment seg;
      seg.duration = s[0].get<double>();
      for (int k = 0; k < 6; ++k) seg.c[static_cast<std::size_t>(k)] = s[static_cast<std::size_t>(k) + 1].get<double>();
      t.segments.push_back(seg);
    }
    tracks.push_back(std::move(t));
  }
  return trajectory::Trajectory(std::move(tracks));
}

/// The paper task with one small optimizer run (the scene's content, not the cycle, is under test).
plan::Task quick_task() {
  auto t = plan::paper_task();
  t.optimizers = {"gkso"};
  t.settings.iterations = 10;
  t.settings.population = 10;
  return t;
}

void expect_scene_describes(const plan::PlanOutput& out, std::mt19937_64& g) {
  const json scene = json::parse(io::viewer_scene(out));
  ASSERT_EQ(scene["format"], io::kViewerFormat);
  const auto all = out.all_results();
  ASSERT_EQ(scene["results"].size(), all.size());
  for (std::size_t r = 0; r < all.size(); ++r) {
    const auto& res = *all[r];
    const json& doc = scene["results"][r];
    EXPECT_EQ(doc["name"], res.optimizer);
    EXPECT_EQ(doc["cycle_s"].get<double>(), res.total_time);
    const auto traj = rebuilt(doc["segments"]);
    ASSERT_EQ(traj.joints(), res.trajectory.joints());
    std::uniform_real_distribution<double> t(-0.1, res.trajectory.duration() + 0.1);
    std::vector<double> instants = res.trajectory.knots();
    for (int k = 0; k < 500; ++k) instants.push_back(t(g));
    for (const double x : instants)
      for (std::size_t j = 0; j < traj.joints(); ++j)
        for (int order = 0; order <= 3; ++order)
          ASSERT_EQ(traj.derivative(j, x, order), res.trajectory.derivative(j, x, order))
              << res.optimizer << " joint " << j << " order " << order << " t " << x;
    if (!res.torques.empty()) {
      const auto& tq = doc["torque"];
      ASSERT_TRUE(tq.is_object());
      EXPECT_LE(tq["t"].size(), io::kViewerTorqueSamples);
      EXPECT_EQ(tq["t"].back().get<double>(), res.samples.back().t);  // the last sample kept
      for (std::size_t j = 0; j < res.torques.back().size(); ++j)     // 6 significant digits
        EXPECT_NEAR(tq["tau"].back()[j].get<double>(), res.torques.back()[j], 1e-5 * std::abs(res.torques.back()[j]));
    }
  }
  const robot::Kinematics kin(out.task.robot);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 200; ++k) {
    std::vector<double> q(out.task.robot.dof());
    for (auto& x : q) x = u(g);
    const Eigen::Matrix4d doc = chain_fk(scene["robot"], q);
    const auto lib = kin.forward(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
    EXPECT_LT((doc - lib.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
  ASSERT_EQ(scene["waypoints"].size(), out.task.waypoints.size());
  for (std::size_t k = 0; k < out.task.waypoints.size(); ++k) {
    EXPECT_EQ(scene["waypoints"][k]["q"].get<std::vector<double>>(), out.task.waypoints[k]);
    EXPECT_EQ(scene["waypoints"][k]["name"], std::string(1, static_cast<char>('A' + k)));
  }
}
}  // namespace

TEST(Viewer, SceneHoldsEveryResultExactlyForEveryMethod) {
  std::mt19937_64 g(20261217);
  for (const char* method : {"spline353", "smooth", "stop", "bspline", "topp"}) {
    auto task = quick_task();
    task.method = method;
    if (std::string(method) == "topp")
      for (auto& j : task.robot.joints) j.max_jerk.reset();
    SCOPED_TRACE(method);
    const auto out = plan::run_plan(task);
    expect_scene_describes(out, g);
  }
}

TEST(Viewer, OddNamesStayInsideTheScriptElement) {
  auto task = quick_task();
  const std::string odd = "</script><script>alert(1)</script><!--<script> \"q's\" & ✓ Grüße \\u003c";
  task.name = "odd <!--<script> \"q's\" & ✓";
  task.robot.name = odd + " robot";
  for (std::size_t j = 0; j < task.robot.joints.size(); ++j) task.robot.joints[j].name = odd + std::to_string(j);
  for (auto& b : task.robot.bodies) b.name = odd + b.name;
  const auto out = plan::run_plan(task);
  const std::string page = io::viewer_page(io::viewer_scene(out));
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = page.find(what); at != std::string::npos; at = page.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<script"), 5u);  // three libraries, the data, the viewer
  EXPECT_EQ(count("</script"), 5u);
  EXPECT_EQ(count("<!--"), 0u);
  const std::string open = "<script type=\"application/json\" id=\"scene-data\">";
  const auto from = page.find(open) + open.size(), to = page.find("</script>", from);
  const json data = json::parse(page.substr(from, to - from));
  EXPECT_EQ(data["task"], task.name);
  EXPECT_EQ(data["robot"]["name"], odd + " robot");
  for (std::size_t j = 0; j < task.robot.joints.size(); ++j)
    EXPECT_EQ(data["robot"]["joints"][j]["name"], odd + std::to_string(j));
}

TEST(Viewer, PageRefusesADocumentThatIsNotAScene) {
  const auto refused = [](const std::string& text, const std::string& says) {
    try {
      (void)io::viewer_page(text, "dir/viewer_scene.json");
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("dir/viewer_scene.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("", "not a JSON object");
  refused("[1, 2]", "not a JSON object");
  refused("{\"format\": \"armtraj viewer scene 0\"}", "expected \"armtraj viewer scene 1\"");
  refused("{}", "format is missing");
  refused(
      "{\"format\": \"armtraj viewer scene 1\", \"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}",
      "nested deeper than 64 levels");
  EXPECT_NO_THROW((void)io::viewer_page(io::viewer_scene(plan::run_plan(quick_task()))));
}

TEST(Viewer, UrdfVisualsAreDrawnAndABrokenOneOnlyLeftOut) {
  test::TempDir tmp("armtraj_viewer_");
  const auto urdf = tmp.path / "arm.urdf";
  std::ofstream(urdf) << R"(<robot name="arm">
  <link name="base"><visual><geometry><box size="0.2 0.2 0.1"/></geometry></visual>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="upper">
    <visual><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></visual>
    <visual><geometry><mesh filename="missing.stl"/></geometry></visual>
    <visual><geometry><sphere radius="0"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1" effort="0"/></joint>
</robot>)";
  const auto robot = io::load_robot(urdf.string());
  ASSERT_EQ(robot.bodies.size(), 1u);   // the collision box
  ASSERT_EQ(robot.visuals.size(), 3u);  // box, cylinder, the unread mesh (its file kept); the zero sphere left out
  EXPECT_EQ(robot.visuals[1].frame, 1u);
  EXPECT_NEAR(robot.visuals[1].pose.translation().z(), 0.15, 1e-15);
  EXPECT_FALSE(robot.visuals[2].missing.empty());
  plan::Task task;
  task.robot = robot;
  task.waypoints = {{0.0}, {1.0}};
  task.limits = {trajectory::JointLimits{-2, 2, 1, 2}};
  task.optimizers = {"gkso"};
  task.settings.iterations = 5;
  task.settings.population = 5;
  const auto out = plan::run_plan(task);
  const json scene = json::parse(io::viewer_scene(out));
  EXPECT_EQ(scene["robot"]["geometry"], "visual");
  ASSERT_EQ(scene["robot"]["bodies"].size(), 2u);  // the unread mesh is not drawn
  EXPECT_EQ(scene["robot"]["bodies"][1]["shape"]["type"], "cylinder");
}
