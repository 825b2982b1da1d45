#pragma once
/// @file collision_model.hpp
/// The robot's bodies and the cell's objects ready for distance queries (FCL geometry built once), the pairs to check
/// and, per pair, the weights of a certified bound on how fast their distance can change (docs/method.md §14).
#include <cstdint>
#include <string>
#include <vector>

#include "armtraj/cell/cell.hpp"
#include "armtraj/geometry/distance.hpp"
#include "armtraj/robot/kinematics.hpp"

namespace armtraj::cell {

/// Why a pair of the robot's own bodies is not checked.
enum class SelfPairReason {
  Adjacent,  ///< on the same frame or on frames one joint apart
  Never,     ///< never closer than kNeverMargin in kSelfSamples random configurations within the ranges
  Always,    ///< in contact in every sampled configuration (overlapping geometry at a joint)
  Declared,  ///< listed in Cell::ignored_self_pairs or allowed_contacts
};

inline constexpr std::size_t kSelfSamples = 5000;  ///< configurations sampled to classify self pairs
inline constexpr double kNeverMargin = 0.005;      ///< [m] a "never" pair stayed at least this far apart

struct ExcludedPair {
  std::string a, b;
  SelfPairReason reason;
};

/// One pair to check: robot body `a` with robot body `b` (self) or with object `b`.
struct Pair {
  std::uint32_t a = 0, b = 0;
  bool self = false;
  bool held = false;  ///< involves the held part: checked only while it is held (ClearanceOptions::held)
  /// |d/dt distance| ≤ Σ_j weight[j]·|q̇_j| (m per rad, or m per m of joint j): lever arms of the joints that move
  /// one body relative to the other (docs/method.md §14). All zero: the distance never changes.
  std::vector<double> weight;
};

class CollisionModel {
 public:
  /// Builds the model of `robot` in `cell` (the cell's tool attached to it, attach_tool). The self pairs are classified
  /// by kSelfSamples configurations drawn with `seed`. Throws InputError naming the body and the file when a body
  /// needs a mesh that could not be read, and naming both when a pair that never moves overlaps (add it to
  /// allowed_contacts).
  CollisionModel(const robot::Robot& robot, const Cell& cell, std::uint64_t seed = 1);

  [[nodiscard]] const robot::Kinematics& kinematics() const { return kin_; }
  [[nodiscard]] const std::vector<Pair>& pairs() const { return pairs_; }
  [[nodiscard]] const std::vector<ExcludedPair>& excluded() const { return excluded_; }
  [[nodiscard]] std::size_t bodies() const { return bodies_.size(); }
  [[nodiscard]] std::size_t objects() const { return objects_.size(); }
  /// The two names of a pair (body, body or object).
  [[nodiscard]] std::array<std::string, 2> names(const Pair& p) const;
  /// Distance of pair p [m] with the robot's frames `frames` (Kinematics::body_frames); lower_bound: the bounding
  /// spheres' (geometry::distance_lower_bound) instead of FCL's.
  [[nodiscard]] double distance(const Pair& p, const std::vector<robot::Frame>& frames, bool lower_bound = false) const;
  /// The smallest distance over every pair at configuration q [m] and the pair's index (pairs().size() if none).
  [[nodiscard]] std::pair<double, std::size_t> min_distance(const robot::JointVector& q) const;

 private:
  struct Placed {
    std::string name;
    std::size_t frame = 0;  ///< robot frame (bodies); objects: unused
    geometry::Pose pose;
    geometry::Collider collider;
    bool held = false;  ///< the held part
  };
  void add_world_pairs(const Cell& cell);
  void add_self_pairs(const Cell& cell, std::uint64_t seed);
  void exclude(const std::string& a, const std::string& b, SelfPairReason why);
  [[nodiscard]] std::vector<double> lever(const Placed& body, std::size_t from) const;

  robot::Kinematics kin_;
  std::vector<Placed> bodies_, objects_;
  std::vector<Pair> pairs_;
  std::vector<ExcludedPair> excluded_;
};

}  // namespace armtraj::cell

template <>
struct armtraj::util::EnumNames<armtraj::cell::SelfPairReason> {
  static constexpr std::string_view what = "a self-pair reason";
  static constexpr std::array<std::pair<cell::SelfPairReason, std::string_view>, 4> table{
      {{cell::SelfPairReason::Adjacent, "adjacent"},
       {cell::SelfPairReason::Never, "never"},
       {cell::SelfPairReason::Always, "always"},
       {cell::SelfPairReason::Declared, "declared"}}};
};
