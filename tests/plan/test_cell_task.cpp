// Planning in a cell (plan/ with cell/): the UR5e pick-and-place in the foundry cell takes collision-free IK branches
// where the plain nearest-solution rule picks one that hits the cell, and its result is certified free.
#include <gtest/gtest.h>

#include <filesystem>

#include "armtraj/cell/collision_model.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/robot/configuration.hpp"

namespace armtraj::plan {
namespace {

const std::string kTask = std::string(ARMTRAJ_SOURCE_DIR) + "/examples/ur5e_cell_task.yaml";

TEST(CellTask, Ur5eTakesCollisionFreeBranchesAndIsCertifiedFree) {
  const Task task = io::load_task(kTask);
  ASSERT_TRUE(task.cell);
  const cell::CollisionModel model(task.robot, *task.cell, task.settings.seed);
  // Without the cell the nearest-solution rule (from zeros) takes a branch that collides at some waypoint.
  Task blind = task;
  blind.cell.reset();
  blind.clearance = 0;
  (void)solve_waypoints(blind);
  double blind_worst = INFINITY;
  for (const auto& w : blind.waypoints)
    blind_worst = std::min(blind_worst, model.min_distance(Eigen::Map<const Eigen::VectorXd>(w.data(), 6)).first);
  EXPECT_LT(blind_worst, task.clearance) << "the cell-blind choice should hit the cell here";
  // With the cell: every waypoint keeps the clearance, and the whole motion is proven to.
  const PlanOutput out = run_plan(task);
  for (const auto& w : out.task.waypoints)
    EXPECT_GE(model.min_distance(Eigen::Map<const Eigen::VectorXd>(w.data(), 6)).first, task.clearance);
  ASSERT_FALSE(out.results.empty());
  for (const auto& r : out.results) {
    ASSERT_TRUE(r.clearance);
    EXPECT_EQ(r.clearance->status, cell::ClearanceStatus::Free) << r.optimizer;
    EXPECT_GE(r.clearance->certified, task.clearance);
    EXPECT_TRUE(r.within_limits);
  }
  // The unoptimized baseline (a 3-5-3 spline with long segments) swings lower: its certificate says so.
  ASSERT_TRUE(out.baseline.clearance);
  if (!out.baseline.clearance->free()) {
    EXPECT_FALSE(out.baseline.within_limits);
  }
  EXPECT_GT(out.clearance_pairs, 100u);
}

// A pillar in the way: the same motion is reported colliding, and the result is not within limits.
TEST(CellTask, ObjectInThePathIsReportedAndFailsTheLimits) {
  Task task = io::load_task(kTask);
  task.baseline_durations.clear();
  (void)solve_waypoints(task);
  const auto tool =
      robot::Kinematics(task.robot).forward(Eigen::Map<const Eigen::VectorXd>(task.waypoints[1].data(), 6));
  cell::Object post;
  post.name = "post";
  post.shape = geometry::cylinder(0.03, 0.2);
  // Between the pick and the place, where the tool passes.
  post.pose.translation() = 0.5 * (tool.translation() + Eigen::Vector3d(0.25, -0.45, 0.40));
  task.cell->objects.push_back(post);
  task.cartesian.clear();  // keep the solved branches
  const PlanOutput out = run_plan(task);
  for (const auto& r : out.results) {
    ASSERT_TRUE(r.clearance);
    EXPECT_NE(r.clearance->status, cell::ClearanceStatus::Free);
    EXPECT_FALSE(r.within_limits);
  }
}

// --avoid: the same post in the way; OMPL via points lead around it, the result is certified free and still passes
// every waypoint the task gives, at its own instant.
TEST(CellTask, AvoidGoesAroundThePostThroughEveryWaypoint) {
  Task task = io::load_task(kTask);
  task.baseline_durations.clear();
  cell::Object post;
  post.name = "post";
  post.shape = geometry::cylinder(0.03, 0.2);
  post.pose.translation() = Eigen::Vector3d(-0.025, -0.4, 0.39);
  task.cell->objects.push_back(post);
  task.avoid = true;
  Task solved = task;
  (void)solve_waypoints(solved);
  const PlanOutput out = run_plan(task);
  EXPECT_EQ(out.avoid_status, "clear");
  EXPECT_GE(out.avoid_rounds, 1u);
  ASSERT_EQ(out.user_waypoints.size(), solved.waypoints.size());
  EXPECT_GT(out.task.waypoints.size(), solved.waypoints.size());
  for (const auto& r : out.results) {
    ASSERT_TRUE(r.clearance);
    EXPECT_EQ(r.clearance->status, cell::ClearanceStatus::Free);
    EXPECT_TRUE(r.within_limits);
    // Each user waypoint is passed: at the end of its segment the trajectory is at its configuration.
    const auto& times = r.joints.front().segment_times;
    for (std::size_t u = 0; u < out.user_waypoints.size(); ++u) {
      double t = 0;
      for (std::size_t k = 0; k < out.user_waypoints[u]; ++k) t += times[k];
      for (std::size_t j = 0; j < 6; ++j)
        EXPECT_NEAR(r.trajectory.derivative(j, t, 0), solved.waypoints[u][j], 1e-9) << "waypoint " << u;
    }
  }
}

// Pinned configurations: every waypoint takes the branch asked for; a branch that only collides is an input error.
TEST(CellTask, PinnedConfigurationsAreHonoured) {
  Task task = io::load_task(kTask);
  const robot::Kinematics kin(task.robot);
  for (const bool up : {true, false}) {
    Task t = task;
    t.cell.reset();
    t.clearance = 0;
    for (auto& c : t.cartesian) c.config = {true, up, std::nullopt};
    (void)solve_waypoints(t);
    for (const auto& w : t.waypoints) {
      const auto c = robot::configuration_of(kin, Eigen::Map<const Eigen::VectorXd>(w.data(), 6));
      EXPECT_TRUE(*c.front);
      EXPECT_EQ(*c.elbow_up, up);
    }
  }
  Task down = task;  // in the cell, the shoulder-back elbow-down branches put the arm into the floor or the conveyor
  for (auto& c : down.cartesian) c.config = {false, false, std::nullopt};
  try {
    (void)solve_waypoints(down);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("collides"), std::string::npos) << e.what();
    return;
  }
  // Reachable and clear: then the branch is the one asked for.
  for (const auto& w : down.waypoints)
    EXPECT_FALSE(*robot::configuration_of(kin, Eigen::Map<const Eigen::VectorXd>(w.data(), 6)).front);
}

}  // namespace
}  // namespace armtraj::plan
