#include "armtraj/scheme/stop.hpp"

#include <algorithm>
#include <stdexcept>

#include "armtraj/trajectory/objective.hpp"
#include "armtraj/trajectory/scurve.hpp"

namespace armtraj::scheme {

Stop::Stop(Input input) : input_(std::move(input)) {
  (void)trajectory::TimeObjective(input_.waypoints, input_.limits);  // validates waypoints and limits
}

Solved Stop::solve(const SolveContext&) const {
  const auto& W = input_.waypoints;
  const auto& L = input_.limits;
  Solved s;
  for (std::size_t k = 0; k + 1 < input_.points(); ++k) {
    double T = 0;
    for (std::size_t j = 0; j < W.size(); ++j)
      T = std::max(T, trajectory::rest_to_rest_time(W[j][k + 1] - W[j][k], L[j].max_velocity, L[j].max_acceleration,
                                                    L[j].max_jerk));
    s.durations.push_back(std::max(T, 1e-9));
  }
  std::vector<trajectory::JointTrack> tracks(W.size());
  for (std::size_t j = 0; j < W.size(); ++j)
    for (std::size_t k = 0; k + 1 < input_.points(); ++k)
      for (const auto& seg : trajectory::rest_to_rest(W[j][k], W[j][k + 1] - W[j][k], s.durations[k], L[j].max_velocity,
                                                      L[j].max_acceleration, L[j].max_jerk))
        tracks[j].segments.push_back(seg);
  s.trajectory = trajectory::Trajectory(std::move(tracks));
  return s;
}

}  // namespace armtraj::scheme
