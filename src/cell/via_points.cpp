#include "armtraj/cell/via_points.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace armtraj::cell {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
/// OMPL's seed is global and fixed by its first random-number generator: every query sets it under this lock.
std::mutex& ompl_lock() {
  static std::mutex m;
  return m;
}

/// The joint space. RRT-Connect and the simplifier use no projection, so none is registered: OMPL's default one is
/// drawn through Eigen's SVD, whose inline code this library (built with other Eigen settings under the sanitizer)
/// would provide to libompl, allocating and freeing across the two builds.
class JointSpace : public ob::RealVectorStateSpace {
 public:
  using ob::RealVectorStateSpace::RealVectorStateSpace;
  void registerProjections() override {}
};

robot::JointVector to_vector(const ob::State* s, std::size_t n) {
  robot::JointVector q(static_cast<Eigen::Index>(n));
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  for (std::size_t j = 0; j < n; ++j) q[static_cast<Eigen::Index>(j)] = v->values[j];
  return q;
}
}  // namespace

std::optional<std::vector<robot::JointVector>> find_via_points(const CollisionModel& model,
                                                               const robot::JointVector& from,
                                                               const robot::JointVector& to, const ViaOptions& o) {
  const auto& joints = model.kinematics().robot().joints;
  const std::size_t n = joints.size();
  std::lock_guard<std::mutex> lock(ompl_lock());
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // the library prints nothing
  ompl::RNG::setSeed(o.seed ? o.seed : 1);
  auto space = std::make_shared<JointSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (std::size_t j = 0; j < n; ++j) {
    const auto [lo, hi] = joints[j].sampling_range();
    const double a = from[static_cast<Eigen::Index>(j)], b = to[static_cast<Eigen::Index>(j)];
    bounds.setLow(static_cast<unsigned>(j), std::min({lo, a, b}));
    bounds.setHigh(static_cast<unsigned>(j), std::max({hi, a, b}));
  }
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  const double keep = o.clearance + geometry::kDistanceTolerance +
                      std::max(0.0, std::min({o.margin, model.min_distance(from).first - o.clearance,
                                              model.min_distance(to).first - o.clearance}) -
                                        2 * geometry::kDistanceTolerance);
  setup.setStateValidityChecker([&](const ob::State* s) { return model.min_distance(to_vector(s, n)).first >= keep; });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(o.resolution);
  ob::ScopedState<> start(space), goal(space);
  for (std::size_t j = 0; j < n; ++j) {
    start[static_cast<unsigned>(j)] = from[static_cast<Eigen::Index>(j)];
    goal[static_cast<unsigned>(j)] = to[static_cast<Eigen::Index>(j)];
  }
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
  setup.setup();
  std::size_t calls = 0;
  const ob::PlannerTerminationCondition budget([&] { return ++calls > o.iterations; });
  if (setup.solve(budget) != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  og::PathGeometric path = setup.getSolutionPath();
  og::PathSimplifier simplifier(setup.getSpaceInformation());
  simplifier.reduceVertices(path);
  simplifier.shortcutPath(path);
  std::vector<robot::JointVector> via;
  for (unsigned k = 1; k + 1 < path.getStateCount(); ++k) via.push_back(to_vector(path.getState(k), n));
  return via;
}

}  // namespace armtraj::cell
