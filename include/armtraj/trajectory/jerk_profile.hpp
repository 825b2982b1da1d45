#pragma once
/// @file jerk_profile.hpp
/// The third-order state-to-state motion of one joint (docs/method.md §12.1): from (p0, v0, a0) to (p1, v1, a1)
/// under |q̇| ≤ V, |q̈| ≤ A, |jerk| ≤ J (J = +∞: the acceleration may jump), as at most seven constant-jerk
/// phases.
///
/// Two families (time-optimal profiles are jerk bang-bang with at most two switches plus arcs at ±A or ±V):
///  A. the acceleration passes through zero: a time-optimal velocity change from (v0, a0) to (vp, 0) (eq. 12.1), a
///     cruise at the peak velocity vp, and a time-optimal velocity change from (vp, 0) to (v1, a1);
///  B. one sign: a velocity change to (vm, am), the acceleration turning at am without reaching zero, then one ramp
///     at the jerk limit to a1 (isolated durations);
///  B′. B in reversed time: one ramp a0 → am, then a velocity change from (vm, am) to (v1, a1) (isolated
///     durations).
///     B holds the acceleration only at its first extreme, B′ only at its second (docs/method.md §12.1); a hold at
///     the other one, am, extends either member to the durations just above its own (traced when needed).
/// For each vp (am) the no-cruise distance d and time t are closed forms. The solver evaluates family A on a
/// fixed grid plus the roots d = D (Illinois method), splitting a cell where bounds of d′ (no_cruise_slope) allow d
/// to cross D inside it and dropping the grid above both kinks, where d rises (docs/method.md §19.4); families B
/// and B′ from the real roots of quartics in am (their distance in closed form, one per branch: docs/method.md
/// §12.1, "Families B and B′ in closed form"), each root checked on its swept member. Which gives
///  - the minimal duration (the fastest member), and
///  - every duration the family can take, as a union of intervals: between two valid members of A the duration is
///    continuous in vp, so a duration T between theirs is met by the vp solving d(vp) + vp·(T − t(vp)) = D.
/// In monotone mode (the default) vp and the velocity throughout keep the sign of D: the joint never moves
/// against its direction, so it cannot wind up and stays between its end positions. Every profile returned has
/// been checked against the limits phase by phase; its end state is the target up to rounding.
#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

#include <boost/container/static_vector.hpp>

#include "armtraj/trajectory/polynomial.hpp"

namespace armtraj::trajectory {

/// Position [rad], velocity [rad/s], acceleration [rad/s²] of one joint.
struct KinState {
  double p = 0, v = 0, a = 0;
};

/// One constant-jerk phase; `a` is its starting acceleration (a jump from the previous phase's end only when J = ∞).
struct Phase {
  double duration = 0, jerk = 0, a = 0;
};

/// A motion of one joint as consecutive constant-jerk phases from `start`.
struct Profile {
  KinState start;
  std::array<Phase, 7> phases{};
  std::size_t count = 0;
  std::size_t departure = 0;  ///< phases before the cruise (the velocity change to the peak velocity)
  [[nodiscard]] double duration() const;
  /// The state after the first `phases` phases (exact integration of the cubic pieces).
  [[nodiscard]] KinState after(std::size_t phases) const;
  /// The state after every phase.
  [[nodiscard]] KinState end() const { return after(count); }
  /// The phases as cubic segments (zero-length phases dropped), appended to `out`.
  void append_segments(std::vector<Segment>& out) const;
};

/// Appends to `p` the time-optimal velocity change (v0, a0) → (vt, at) under |q̈| ≤ A, |jerk| ≤ J (eq. 12.1):
/// the acceleration ramps at the jerk limit to a peak b and back to at, holding at A if b would pass it
/// (b = √(J·w + (b0² + bt²)/2), hold (w − (2A² − b0² − bt²)/(2J))/A, with w = dir·(vt − v0),
/// b0 = dir·a0, bt = dir·at, dir = +1 when vt − v0 is at least the change of a direct ramp a0 → at). No jerk
/// limit (J = ∞): one phase at ±A. The values are given in mirrored coordinates; `s` = ±1 maps them to the real
/// ones (phases × s).
/// The velocity stays between v0's and vt's side only if the start can ramp its acceleration to 0 within ±V.
void append_velocity_change(Profile& p, double s, double v0, double a0, double vt, double at, double A, double J);

/// The derivatives with respect to the peak velocity vp [rad/s] of family A's no-cruise time t [s] and distance
/// d [rad] — dt in s per rad/s, dd in s (docs/method.md §19.4; mirrored coordinates, velocity changes
/// (v0, a0) → (vp, 0) → (v1, a1)): t′ = σ1/b1 + σ2/b2, d′ = vp·t′ + (b1 + b2)/(2J), where b is a velocity
/// change's peak acceleration and σ = +1 where it runs towards vp (vp above its kink), −1 below. One-sided at a
/// kink (the side of the branch velocity_change() takes); J = ∞: b = A.
struct NoCruiseSlope {
  double dt = 0, dd = 0;
};
NoCruiseSlope no_cruise_slope(double v0, double a0, double vp, double v1, double a1, double A, double J);

enum class ProfileStatus {
  Ok,
  InvalidLimits,   ///< a limit is NaN or not positive
  InvalidState,    ///< a boundary state is not finite, or its |v| > V or |a| > A
  NoMotion,        ///< no profile of the family joins the states (monotone mode: not without moving backwards)
  DurationBlocked  ///< the family cannot take the requested duration
};
std::string_view name(ProfileStatus s);

/// How far [rad or m] a valid member of a free-mode JerkSegment under `limits` (velocity, acceleration, jerk) can get
/// beyond the interval between its two end positions (docs/method.md §19.4, "A range out of reach", proved there):
/// V·(V/(2A) + 4A/J), raised by 1e-9 relative. A position range that holds both ends with this much room on each
/// side cannot bind.
double member_reach(const JointLimits& limits);

/// The minimal-duration profile and the durations the family can take, for one pair of states.
class JerkSegment {
 public:
  /// Evaluates the family (about 15–90 closed-form members) under `limits` (velocity, acceleration, jerk; outside
  /// monotone mode also the position range [lower, upper]). `monotone`: vp and q̇ keep the sign of p1 − p0.
  JerkSegment(const KinState& from, const KinState& to, const JointLimits& limits, bool monotone = true);
  [[nodiscard]] ProfileStatus status() const { return status_; }
  /// The minimal duration [s] (+∞ unless status() is Ok).
  [[nodiscard]] double min_duration() const { return t_min_; }
  /// True when the family contains a member lasting exactly `duration` (up to the intervals' end rounding).
  [[nodiscard]] bool admits(double duration) const;
  /// The smallest duration ≥ `duration` the family can take (+∞ if none).
  [[nodiscard]] double next_admitted(double duration) const;
  /// The intervals of durations [s] the family can take, sorted and disjoint: [lower, upper] for i < intervals().
  [[nodiscard]] std::size_t intervals() const {
    traced();
    return intervals_.size();
  }
  [[nodiscard]] std::array<double, 2> interval(std::size_t i) const {
    traced();
    return intervals_[i];
  }
  /// The minimal-duration profile (status must be Ok).
  [[nodiscard]] Profile fastest() const;
  /// A profile lasting exactly `duration`; `status` (if given) says why none was found (then the profile is empty).
  [[nodiscard]] Profile with_duration(double duration, ProfileStatus* status = nullptr) const;
  /// The duration [s] of this family's fastest member carried to other end states `from`, `to` under the same limits
  /// and mode (docs/method.md §12.4): a member of family A with a cruise keeps its peak velocity; one without (a root
  /// of d = D) and a member of B or B′ have their root re-solved from theirs (Newton steps on d′, secant steps). A
  /// few members instead of a family: where the member stays the fastest, its duration is the other pair's minimal
  /// one (to the solves' rounding), so differences of it are slopes of min_duration(). NaN where the member leaves its
  /// limits, the re-solve does not converge, the pair's status or this family's is not Ok.
  [[nodiscard]] double fastest_at(const KinState& from, const KinState& to) const;

  /// Capacity of the family's grid (members evaluated) and of the duration intervals: no allocation per segment.
  static constexpr std::size_t kMembers = 128;

  /// Why the evaluation was cut short (bits; 0: complete): the member or interval slots were full, so members
  /// were dropped (the result may be slower than the family's fastest or refuse a duration it has), or a cell's
  /// refinement reached its depth (features narrower than 2^-13 of a grid cell are not resolved).
  static constexpr unsigned kSlotsFull = 1, kDepthLimit = 2;
  [[nodiscard]] unsigned cut_short() const { return cut_short_; }

 private:
  struct Member {
    double vp = 0, d = 0, t = 0;  // parameter (A: peak velocity, B: turning acceleration), no-cruise distance and
                                  // time (mirrored: D ≥ 0)
    double T = 0;                 // duration with the cruise that completes D (+∞ at vp = 0 when d < D)
    bool shape_ok = false;        // velocity within the limits (and of one sign in monotone mode)
    bool valid = false;           // shape_ok and cruise ≥ 0 (B: and d = D)
    bool one_sign = false;        // a member of family B
    bool ramp_first = false;      // family B′: the ramp a0 → am first, then the velocity change (B reversed)
    double hold = 0;              // B, B′: seconds held at am (0: the isolated member; > 0: its extension)
  };
  struct Unevaluated {};
  /// The checks and the mirrored problem of the public constructor, no member evaluated (fastest_at()).
  JerkSegment(const KinState& from, const KinState& to, const JointLimits& limits, bool monotone, Unevaluated);
  [[nodiscard]] double root_near(double vp) const;
  [[nodiscard]] double one_sign_root_near(double am, bool ramp_first) const;
  void change(Profile& p, double v0, double a0, double vt, double at) const;
  [[nodiscard]] Profile build(double vp, double cruise) const;
  [[nodiscard]] Profile build_one_sign(double am, bool ramp_first, double hold = 0) const;
  [[nodiscard]] bool reaches(const Profile& p) const;
  void shape(const Profile& p, Member& m) const;
  template <class Rebuild>
  void band(double t, double d, double lo, double hi, Member& m, const Rebuild& rebuild) const;
  [[nodiscard]] bool clear_of_range(double t) const;
  [[nodiscard]] Member member(double vp) const;
  [[nodiscard]] Member member_one_sign(double am, bool ramp_first, double hold = 0) const;
  void add_one_sign(bool ramp_first);
  void settle_one_sign();
  [[nodiscard]] Member hold_root(double near, double hold, bool ramp_first) const;
  void extend_one_sign(std::size_t i, std::size_t merged) const;
  void traced() const;
  [[nodiscard]] bool may_trace(double lo, double hi) const;
  [[nodiscard]] bool with_hold(double T, Profile& out) const;
  [[nodiscard]] double root(Member lo, Member hi) const;
  [[nodiscard]] bool crosses(const Member& a, const Member& b) const;  ///< straddles, both shapes valid
  /// d − D changes sign strictly between a and b, whatever their shapes (family B: a valid root may lie between
  /// members whose velocity leaves the band).
  [[nodiscard]] bool straddles(const Member& a, const Member& b) const;
  /// Bounds [lo, hi] of d′ over the members strictly between a and b (no kink inside: kinks are grid members).
  [[nodiscard]] std::array<double, 2> slope_bounds(double x0, double x1) const;
  void refine(const Member& a, const Member& b, int depth);
  void add_interval(double lo, double hi) const;
  void merge_intervals() const;
  void evaluate();
  bool rest_to_rest();

  KinState from_, to_;
  // mirrored problem: D_ = sign_·(p1 − p0) ≥ 0
  double V_, A_, J_, lower_, upper_, sign_ = 1, D_ = 0;
  double v0_ = 0, a0_ = 0, v1_ = 0, a1_ = 0;                      // mirrored boundary velocities and accelerations
  double inv_a_ = 0, inv_j_ = 0;                                  // 1/A, 1/J (0 for J = ∞)
  double rising_from_ = std::numeric_limits<double>::infinity();  // d(vp) rises for vp ≥ this (evaluate())
  bool ranged_ = false;                                           // a finite position range
  bool rest_ = false;  // rest to rest, solved in closed form (rest_to_rest())
  bool monotone_;
  ProfileStatus status_ = ProfileStatus::Ok;
  double t_min_ = 0;
  std::size_t best_ = 0;
  boost::container::static_vector<Member, kMembers> members_;  // sorted by vp
  boost::container::static_vector<Member, 16> one_sign_;  // family B and B′ members that reach the target (isolated),
                                                          // fastest first
  /// The first kTracks one-sign members extended by a hold at am (extend_one_sign()): members of growing hold, each
  /// with its duration; the durations between two consecutive ones are taken by the holds between (with_hold()).
  /// They are traced when first needed (traced()): by a query for a duration a track may hold, by interval(), by
  /// with_duration() for a duration no other member has; a track's durations lie within kHolds·kHoldStep of its
  /// member's. Where their intervals might not fit the slots they are traced at once (cut_short() is final). The
  /// results are the same as tracing at once, but a JerkSegment is not to be queried from two threads at a time.
  static constexpr std::size_t kTracks = 4, kHolds = 10;
  static constexpr double kHoldStep = 0.01;
  struct Track {
    boost::container::static_vector<Member, kHolds + 1> m;
  };
  mutable std::array<Track, kTracks> tracks_{};
  mutable bool tracks_pending_ = false;
  bool best_one_sign_ = false;
  mutable boost::container::static_vector<std::array<double, 2>, 3 * kMembers> intervals_;
  mutable unsigned cut_short_ = 0;
};

/// The largest offset_at(i) + minimal duration [s] over the families i < n other than `except` (+∞ if one of them has
/// no motion; 0 if there are none): a lower bound of common_duration() whatever family `except` is (§12.4).
template <class Family, class Offset>
double slowest_minimum(std::size_t n, const Family& segment_at, const Offset& offset_at, std::size_t except) {
  double T = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == except) continue;
    const JerkSegment& s = segment_at(i);
    if (s.status() != ProfileStatus::Ok) return std::numeric_limits<double>::infinity();
    T = std::max(T, offset_at(i) + s.min_duration());
  }
  return T;
}

/// The smallest duration T ≥ `from` [s] such that every family i < n admits T − offset_at(i): the slowest family's
/// minimum, then a fixed-point iteration over next_admitted (§12.2); +∞ if a family has no motion or no common
/// duration is found in 256 rounds. `segment_at(i)` returns a `const JerkSegment&`; `offset_at(i)` [s] is the time
/// before family i starts (0 for segments that start together).
template <class Family, class Offset>
double common_duration(std::size_t n, const Family& segment_at, const Offset& offset_at, double from = 0) {
  double T = std::max(from, slowest_minimum(n, segment_at, offset_at, n));
  for (int round = 0; round < 256 && T < std::numeric_limits<double>::infinity(); ++round) {
    bool moved = false;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = offset_at(i) + segment_at(i).next_admitted(T - offset_at(i));
      if (t > T) {
        T = t;
        moved = true;
      }
    }
    if (!moved) return T;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace armtraj::trajectory
