#include "armtraj/scheme/spline353.hpp"

#include "armtraj/trajectory/multipoint.hpp"

namespace armtraj::scheme {

namespace {
optim::TimeProblem make_problem(const Input& in) {
  trajectory::TimeObjective obj(in.waypoints, in.limits);
  auto box = optim::default_duration_box(obj, in.min_duration, in.max_duration);
  return optim::TimeProblem(std::move(obj), std::move(box.lower), std::move(box.upper));
}
}  // namespace

Spline353::Spline353(const Input& input) : problem_(make_problem(input)) {}

std::vector<double> Spline353::durations(const double* x) const {
  return {x, x + problem_.dimension()};
}

trajectory::Trajectory Spline353::build(const double* x) const {
  const auto& obj = problem_.objective();
  const std::size_t n = obj.waypoints();
  std::vector<trajectory::JointTrack> tracks(obj.joints());
  for (std::size_t j = 0; j < obj.joints(); ++j)
    for (std::size_t k = 0; k + 1 < n; ++k)
      tracks[j].segments.push_back(trajectory::multipoint_segment(obj.joint_waypoints(j), x, n, k));
  return trajectory::Trajectory(std::move(tracks));
}

optim::Certificate Spline353::certify(const optim::CertifyOptions& options) const {
  return optim::certify_optimum(problem_.objective(), problem_.lower(), problem_.upper(), options);
}

trajectory::Trajectory build_multipoint(const std::vector<std::vector<double>>& waypoints,
                                        const std::vector<std::vector<double>>& durations) {
  std::vector<trajectory::JointTrack> tracks(waypoints.size());
  for (std::size_t j = 0; j < waypoints.size(); ++j) {
    const std::size_t n = waypoints[j].size();
    for (std::size_t k = 0; k + 1 < n; ++k)
      tracks[j].segments.push_back(trajectory::multipoint_segment(waypoints[j].data(), durations[j].data(), n, k));
  }
  return trajectory::Trajectory(std::move(tracks));
}

}  // namespace armtraj::scheme
