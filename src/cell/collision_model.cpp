#include "armtraj/cell/collision_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include <fmt/format.h>

#include "armtraj/error.hpp"

namespace armtraj::cell {

namespace {
bool listed(const std::vector<std::array<std::string, 2>>& pairs, const std::string& a, const std::string& b) {
  return std::any_of(pairs.begin(), pairs.end(),
                     [&](const auto& p) { return (p[0] == a && p[1] == b) || (p[0] == b && p[1] == a); });
}

/// A uniform number in [0, 1) from 53 random bits (the same on every platform).
double unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
}  // namespace

CollisionModel::CollisionModel(const robot::Robot& robot, const Cell& cell, std::uint64_t seed)
    : kin_(attach_tool(robot, cell)) {
  for (const auto& b : kin_.robot().bodies) {
    if (!b.missing.empty())
      throw InputError(fmt::format("robot body '{}': its mesh '{}' could not be read, and the clearance check needs "
                                   "it (give the file, or --package-path for package:// names)",
                                   b.name, b.missing),
                       "cell");
    bodies_.push_back({b.name, b.frame, b.pose, geometry::Collider(b.shape)});
  }
  if (cell.part)
    bodies_.push_back(
        {cell.part->body.name, kin_.dof() + 1, cell.part->body.pose, geometry::Collider(cell.part->body.shape), true});
  for (const auto& o : cell.objects) objects_.push_back({o.name, 0, o.pose, geometry::Collider(o.shape)});
  add_world_pairs(cell);
  add_self_pairs(cell, seed);
}

std::vector<double> CollisionModel::lever(const Placed& body, std::size_t from) const {
  const auto& joints = kin_.robot().joints;
  const std::size_t n = joints.size();
  std::vector<double> w(n, 0.0);
  // Reach of the body from frame k's origin: the chain's offsets (and prismatic travels) between, its own offset.
  double reach = body.pose.translation().norm() + body.collider.bounding_radius();
  if (body.frame == n + 1) reach += kin_.robot().tool.translation().norm();
  for (std::size_t j = std::min(body.frame, n); j-- > from;) {  // joint j moves frame j + 1 (1-based numbering)
    w[j] = joints[j].rotates() ? reach : 1.0;
    reach += joints[j].placement.translation().norm();
    if (!joints[j].rotates()) reach += std::max(std::abs(joints[j].lower), std::abs(joints[j].upper));
  }
  return w;
}

void CollisionModel::add_world_pairs(const Cell& cell) {
  std::vector<robot::Frame> frames(kin_.dof() + 2);
  kin_.body_frames(robot::JointVector::Zero(static_cast<Eigen::Index>(kin_.dof())), frames);
  for (std::uint32_t a = 0; a < bodies_.size(); ++a)
    for (std::uint32_t o = 0; o < objects_.size(); ++o) {
      if (listed(cell.allowed_contacts, bodies_[a].name, objects_[o].name)) continue;
      Pair p{a, o, false, bodies_[a].held, lever(bodies_[a], 0)};
      if (bodies_[a].frame == 0 && distance(p, frames) <= 0)
        throw InputError(fmt::format("cell: robot body '{}' and object '{}' overlap whatever the robot does (the body "
                                     "does not move); move the object or add [{}, {}] to allowed_contacts",
                                     bodies_[a].name, objects_[o].name, bodies_[a].name, objects_[o].name),
                         "cell");
      pairs_.push_back(std::move(p));
    }
}

void CollisionModel::add_self_pairs(const Cell& cell, std::uint64_t seed) {
  std::vector<Pair> candidates;
  for (std::uint32_t a = 0; a < bodies_.size(); ++a)
    for (std::uint32_t b = a + 1; b < bodies_.size(); ++b) {
      const Placed *lo = &bodies_[a], *hi = &bodies_[b];
      if (lo->frame > hi->frame) std::swap(lo, hi);
      const std::string &na = lo->name, &nb = hi->name;
      if (na == nb || hi->frame - lo->frame <= 1) {
        if (na != nb) exclude(na, nb, SelfPairReason::Adjacent);
        continue;
      }
      if (listed(cell.ignored_self_pairs, na, nb) || listed(cell.allowed_contacts, na, nb)) {
        exclude(na, nb, SelfPairReason::Declared);
        continue;
      }
      const auto ia = static_cast<std::uint32_t>(lo - bodies_.data()),
                 ib = static_cast<std::uint32_t>(hi - bodies_.data());
      candidates.push_back({ia, ib, true, lo->held || hi->held, lever(*hi, lo->frame)});
    }
  if (candidates.empty()) return;
  // Classify by sampling, as MoveIt's setup assistant does: pairs never near or always touching are left out.
  std::mt19937_64 rng(seed);
  std::vector<double> nearest(candidates.size(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> touching(candidates.size(), 0);
  std::vector<robot::Frame> frames(kin_.dof() + 2);
  robot::JointVector q(static_cast<Eigen::Index>(kin_.dof()));
  for (std::size_t s = 0; s < kSelfSamples; ++s) {
    for (std::size_t j = 0; j < kin_.dof(); ++j) {
      const auto [lo, hi] = kin_.robot().joints[j].sampling_range();
      q[static_cast<Eigen::Index>(j)] = lo + (hi - lo) * unit(rng);
    }
    kin_.body_frames(q, frames);
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const double d = distance(candidates[c], frames);
      nearest[c] = std::min(nearest[c], d);
      touching[c] += d <= 0;
    }
  }
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const auto nm = names(candidates[c]);
    if (nearest[c] > kNeverMargin)
      exclude(nm[0], nm[1], SelfPairReason::Never);
    else if (touching[c] == kSelfSamples)
      exclude(nm[0], nm[1], SelfPairReason::Always);
    else
      pairs_.push_back(std::move(candidates[c]));
  }
}

void CollisionModel::exclude(const std::string& a, const std::string& b, SelfPairReason why) {
  for (const auto& e : excluded_)
    if (e.a == a && e.b == b && e.reason == why) return;  // links with several solids: listed once
  excluded_.push_back({a, b, why});
}

std::array<std::string, 2> CollisionModel::names(const Pair& p) const {
  return {bodies_[p.a].name, p.self ? bodies_[p.b].name : objects_[p.b].name};
}

double CollisionModel::distance(const Pair& p, const std::vector<robot::Frame>& frames, bool lower_bound) const {
  const Placed& a = bodies_[p.a];
  const Placed& b = p.self ? bodies_[p.b] : objects_[p.b];
  const geometry::Pose Ta = frames[a.frame] * a.pose;
  const geometry::Pose Tb = p.self ? frames[b.frame] * b.pose : b.pose;
  return lower_bound ? geometry::distance_lower_bound(a.collider, Ta, b.collider, Tb)
                     : geometry::distance(a.collider, Ta, b.collider, Tb);
}

std::pair<double, std::size_t> CollisionModel::min_distance(const robot::JointVector& q) const {
  std::vector<robot::Frame> frames(kin_.dof() + 2);
  kin_.body_frames(q, frames);
  std::pair<double, std::size_t> best{std::numeric_limits<double>::infinity(), pairs_.size()};
  for (std::size_t i = 0; i < pairs_.size(); ++i)
    if (const double d = distance(pairs_[i], frames); d < best.first) best = {d, i};
  return best;
}

}  // namespace armtraj::cell
