#include "armtraj/scheme/smooth.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/optim/minimax.hpp"
#include "armtraj/scheme/stop.hpp"
#include "armtraj/trajectory/jerk_profile.hpp"
#include "armtraj/trajectory/objective.hpp"
#include "armtraj/util/interrupt.hpp"
#include "armtraj/util/parallel.hpp"

namespace armtraj::scheme {

namespace {
/// Moves of one waypoint state per trial, in units of the step: along v, along a, and the diagonals (the minimal
/// durations have kinks where a profile changes its kind; a diagonal step passes where axis steps stall).
/// In a fly-by zone also the pass point's position (third entry, in units of the zone radius), alone and with v.
constexpr double kMoves[18][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0}, {0, -1, 0},  {1, 1, 0},  {-1, -1, 0},
                                  {1, -1, 0}, {-1, 1, 0}, {0, 0, 1}, {0, 0, -1},  {1, 0, 1},  {-1, 0, -1},
                                  {1, 0, -1}, {-1, 0, 1}, {0, 1, 1}, {0, -1, -1}, {0, 1, -1}, {0, -1, 1}};
constexpr double kInside = 4e-12;  // relative margin of the planned limits
using trajectory::JerkSegment;
using trajectory::KinState;

double sign_of(double x) {
  return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0);
}

/// How a joint may pass an interior waypoint without winding up (docs/method.md §12.3).
enum class Pass {
  Through,  ///< both neighbouring segments go the same way s: s·v ∈ [0, V], a free
  Turn,     ///< the joint reverses here: v = 0, a points back (s_in·a ≤ 0)
  Rest,     ///< a neighbouring segment does not move: v = a = 0
  Free      ///< wind-up allowed: v ∈ [−V, V], a ∈ [−A, A]
};

/// The search's view of one joint: its waypoint states, free coordinates and segment families.
struct JointPlan {
  std::vector<double> q;         // per waypoint: the given position
  std::vector<KinState> states;  // per waypoint (in a zone the pass point)
  std::vector<Pass> pass;        // per waypoint (ends: Rest, unused)
  std::vector<double> dir;       // per waypoint: s_in for Through/Turn
  std::vector<char> zone_turn;   // per waypoint: reverses in a fly-by zone (passes Free, within the zone's radius)
  std::vector<JerkSegment> segments;
  trajectory::JointLimits lim;
  /// Wind-up allowed (free passes, jerk limited): x_v is relative to the velocity room V − a²/(2J) of the state's
  /// acceleration, so the box [−1, 1]² holds exactly the states a jerk-limited motion can pass (§12.4).
  bool velocity_room = false;
};

/// The largest |v| [rad/s] a jerk-limited motion can pass with acceleration a: from a state with |v| + a²/(2J) > V the
/// velocity overshoots V before the acceleration can reach 0 (forward if v·a > 0, backward in time if v·a < 0).
double velocity_room(const trajectory::JointLimits& L, double a) {
  return std::max(0.0, L.max_velocity - a * a / (2 * L.max_jerk));
}

/// The state of waypoint k from its coordinates x = (x_v, x_a) ∈ [0, 1] × [−1, 1] (Turn: x_a ∈ [0, 1]).
KinState state_of(const JointPlan& jp, std::size_t k, double p, double xv, double xa) {
  const auto& L = jp.lim;
  const double A = std::isfinite(L.max_jerk) ? L.max_acceleration : 0.0;  // no jerk limit: a is irrelevant, 0
  switch (jp.pass[k]) {
    case Pass::Through:
      return {p, jp.dir[k] * xv * L.max_velocity, xa * A};
    case Pass::Turn:
      return {p, 0, -jp.dir[k] * xa * A};
    case Pass::Free:
      return {p, xv * (jp.velocity_room ? velocity_room(L, xa * A) : L.max_velocity), xa * A};
    case Pass::Rest:
      break;
  }
  return {p, 0, 0};
}

/// Builds the family from a to b into `out` (in place: a family is about 12 KB).
void family(std::optional<JerkSegment>& out, const KinState& a, const KinState& b, const trajectory::JointLimits& L,
            bool free_ends, bool monotone) {
  out.emplace(a, b, L, monotone);
  if (free_ends && out->status() == trajectory::ProfileStatus::NoMotion)  // a given end state that must reverse
    out.emplace(a, b, L, false);
}

/// The segment families the search built last, for reuse (SmoothOptions::segment_cache, docs/method.md §12.4): a
/// family is a pure function of its joint, its segment, its two states and the mode (free, a zone's reversal), so
/// a hit returns bit for bit what building it again would. Direct-mapped: a family replaces the one in its slot.
/// Shared by every search of one solve (the scattered starts revisit each other's states); allocated once.
class SegmentCache {
 public:
  explicit SegmentCache(std::size_t slots) : slots_(slots) {}

  /// The family of `key`, built into its slot by `build(std::optional<JerkSegment>&)` unless kept.
  template <class Build>
  const JerkSegment& get(const std::array<double, 8>& key, const Build& build) {
    if (slots_.empty()) {
      build(scratch_);
      return *scratch_;
    }
    Slot& s = slots_[slot_of(key)];
    if (!s.family || s.key != key) {
      build(s.family);
      s.key = key;
    }
    return *s.family;
  }

 private:
  struct Slot {
    std::array<double, 8> key{};
    std::optional<JerkSegment> family;
  };
  [[nodiscard]] std::size_t slot_of(const std::array<double, 8>& key) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (const double x : key) {
      std::uint64_t b = 0;
      std::memcpy(&b, &x, sizeof b);
      h = (h ^ b) * 0x100000001b3ULL;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h % slots_.size());
  }
  std::vector<Slot> slots_;
  std::optional<JerkSegment> scratch_;
};

/// The threads for n jobs: `threads` (0: one per core), at most n, at least 1.
std::size_t thread_count(int threads, std::size_t n) {
  const std::size_t T = threads > 0 ? static_cast<std::size_t>(threads) : util::cores();
  return std::max<std::size_t>(1, std::min(T, n));
}

/// Runs first(i, cache) for i < n1 and then, once every one of those has ended, second(i, cache) for i < n2, on T
/// threads (util::run_workers), each taking the next item not yet taken: the calling thread with `cache`, each other
/// thread with a cache of its own of `slots` slots, kept for both rounds (a cache is not shared between threads). The
/// first exception ends both rounds' items not yet taken and is rethrown after every thread has ended.
template <class First, class Second>
void in_two_rounds(std::size_t T, SegmentCache& cache, std::size_t slots, std::size_t n1, const First& first,
                   std::size_t n2, const Second& second) {
  std::atomic<std::size_t> next1{0}, next2{0}, done1{0};
  std::mutex mu;
  std::exception_ptr error;
  const auto fail = [&] {
    const std::lock_guard<std::mutex> lock(mu);
    if (!error) error = std::current_exception();
    next1 = n1;
    next2 = n2;
    done1 = n1;  // no thread waits for the first round any longer
    done1.notify_all();
  };
  const auto caller = std::this_thread::get_id();
  util::run_workers(static_cast<unsigned>(T), [&] {
    std::optional<SegmentCache> own;
    SegmentCache& c = std::this_thread::get_id() == caller ? cache : own.emplace(slots);
    try {
      for (std::size_t i = next1++; i < n1; i = next1++) {
        first(i, c);
        ++done1;
        done1.notify_all();
      }
      for (std::size_t d = done1.load(); d < n1; d = done1.load()) done1.wait(d);
      for (std::size_t i = next2++; i < n2; i = next2++) second(i, c);
    } catch (...) {
      fail();
    }
  });
  if (error) std::rethrow_exception(error);
}

/// The smallest duration ≥ max(from, the slowest joint's minimum) that every joint's family admits (+∞ if none).
double synchronized(const std::vector<const JerkSegment*>& segs, double from = 0) {
  return trajectory::common_duration(
      segs.size(), [&](std::size_t i) -> const JerkSegment& { return *segs[i]; }, [](std::size_t) { return 0.0; },
      from);
}

/// `s` time-scaled by `k` ≥ 1: durations ×k, c_i ÷ k^i (velocity, acceleration, jerk peaks shrink by k, k², k³).
Solved time_scaled(const Solved& s, double k) {
  std::vector<trajectory::JointTrack> tracks;
  for (std::size_t j = 0; j < s.trajectory.joints(); ++j) {
    trajectory::JointTrack tr = s.trajectory.joint(j);
    for (auto& seg : tr.segments) {
      double f = 1;
      for (auto& c : seg.c) {
        c /= f;
        f *= k;
      }
      seg.duration *= k;
    }
    tracks.push_back(std::move(tr));
  }
  Solved out = s;
  out.trajectory = trajectory::Trajectory(std::move(tracks));
  for (auto& d : out.durations) d *= k;
  return out;
}

bool within(const Solved& x, const std::vector<trajectory::JointLimits>& limits) {
  for (std::size_t j = 0; j < x.trajectory.joints(); ++j)
    for (const auto& seg : x.trajectory.joint(j).segments)
      if (!trajectory::within_limits(seg, limits[j])) return false;
  return true;
}

/// Peaks of profiles that sit on a limit may be an ulp over after conversion to polynomials: the result is slowed
/// by 1e-12 relative steps until the exact check passes with no tolerance (time scaling keeps the path). A result
/// still over after 20 steps is a defect, reported (std::logic_error), never returned.
Solved strictly_within(const Solved& s, const std::vector<trajectory::JointLimits>& limits) {
  Solved out = s;
  for (int attempt = 1; attempt <= 20; ++attempt) {
    if (within(out, limits)) return out;
    out = time_scaled(s, 1 + 1e-12 * attempt * attempt);
  }
  if (within(out, limits)) return out;
  throw std::logic_error("smooth: the trajectory exceeds a limit after time scaling by 1 + 4e-10");
}

class Search {
 public:
  Search(const Input& in, const SmoothOptions& opt, SegmentCache& cache)
      : in_(&in), opt_(&opt), cache_(&cache), n_(in.points()), nj_(in.joints()) {
    plans_.resize(nj_);
    coords_.assign(nj_ * n_ * 3, 0.0);
    for (std::size_t j = 0; j < nj_; ++j) setup(j);
    T_.resize(n_ - 1);
    resynchronize();
  }

  /// Pattern search over the waypoint coordinates with steps 2^-first_level … 2^-last_level; returns the
  /// evaluations spent.
  std::size_t run(int first_level, int last_level) {
    std::size_t evals = 0;
    for (int level = first_level; level <= last_level; ++level) {
      const double h = std::ldexp(1.0, -level);
      for (int sweep = 0; sweep < opt_->sweeps; ++sweep) {
        util::interruption_point();
        bool improved = false;
        for (std::size_t k = 1; k + 1 < n_; ++k)
          for (std::size_t j = 0; j < nj_; ++j)
            for (const auto& m : kMoves) {
              if (evals >= opt_->max_evaluations) return evals;
              if (m[2] != 0 && !(zones_ && in_->zone(k) > 0)) break;  // the position moves come last
              const int r = try_move(j, k, m[0] * h, m[1] * h, m[2] * h);
              evals += r >= 0;
              improved = improved || r == 1;
            }
        // The holding joints' coordinates at once: joints with equal motions block each other's single steps.
        for (std::size_t k = 1; k + 1 < n_ && !improved; ++k)
          for (const auto& m : kMoves) {
            if (m[2] != 0) break;
            if (evals >= opt_->max_evaluations) return evals;
            const int r = try_group(k, m[0] * h, m[1] * h);
            evals += r >= 0;
            improved = improved || r == 1;
          }
        if (!improved) break;
      }
    }
    return evals;
  }

  /// Opens the fly-by zones: the pass points may move within their zones' balls, and a joint reversing in a zone may
  /// turn anywhere within the zone's radius of its waypoint (free mode between bounds, §15.1). The same states in
  /// the new coordinates; the families are supersets, so no duration gets longer.
  void open_zones() {
    zones_ = true;
    if (free_) return;
    for (std::size_t j = 0; j < nj_; ++j) {
      auto& jp = plans_[j];
      for (std::size_t k = 1; k + 1 < n_; ++k) {
        if (!(jp.pass[k] == Pass::Turn && in_->zone(k) > 0)) continue;
        double* x = &coords_[(j * n_ + k) * 3];
        x[1] *= -jp.dir[k];
        jp.pass[k] = Pass::Free;
        jp.zone_turn[k] = 1;
      }
      for (std::size_t k = 0; k + 1 < n_; ++k) jp.segments[k] = segment(j, k, jp.states[k], jp.states[k + 1]);
    }
    resynchronize();
  }

  /// Lets every joint pass its interior waypoints in any state (wind-up allowed): the same states in the free
  /// coordinates, every segment's family re-evaluated in free mode (a superset: no duration gets longer).
  void allow_wind_up() {
    free_ = true;
    for (std::size_t j = 0; j < nj_; ++j) {
      auto& jp = plans_[j];
      jp.velocity_room = std::isfinite(jp.lim.max_jerk);
      for (std::size_t k = 1; k + 1 < n_; ++k) {
        double* x = &coords_[(j * n_ + k) * 3];
        if (jp.pass[k] == Pass::Through) x[0] *= jp.dir[k];
        if (jp.pass[k] == Pass::Turn) x[1] *= -jp.dir[k];
        if (jp.velocity_room) {  // the same state, its velocity relative to its room
          const double room = velocity_room(jp.lim, jp.states[k].a);
          x[0] = room > 0 ? std::clamp(jp.states[k].v / room, -1.0, 1.0) : 0.0;
        }
        jp.pass[k] = Pass::Free;
        jp.zone_turn[k] = 0;  // every segment free within the joint's range
      }
      for (std::size_t k = 0; k + 1 < n_; ++k) jp.segments[k] = segment(j, k, jp.states[k], jp.states[k + 1]);
    }
    resynchronize();
  }

  /// Free mode: a random point of every interior state's range, drawn from g in (joint, waypoint, {v, a}) order
  /// (a = 0 without a jerk limit), for scatter().
  [[nodiscard]] std::vector<double> draw_scatter(std::mt19937_64& g) const {
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> x;
    for (std::size_t j = 0; j < nj_; ++j)
      for (std::size_t k = 1; k + 1 < n_; ++k) {
        x.push_back(u(g));
        x.push_back(std::isfinite(plans_[j].lim.max_jerk) ? u(g) : 0.0);
      }
    return x;
  }

  /// Free mode: moves every interior state to its point of `drawn` (from draw_scatter()); false when the new states
  /// cannot be synchronized (the caller drops this search then).
  bool scatter(const std::vector<double>& drawn) {
    auto next = drawn.begin();
    for (std::size_t j = 0; j < nj_; ++j) {
      auto& jp = plans_[j];
      for (std::size_t k = 1; k + 1 < n_; ++k) {
        double* x = &coords_[(j * n_ + k) * 3];
        x[0] = *next++;
        x[1] = *next++;
        jp.states[k] = state_of(jp, k, jp.states[k].p, x[0], x[1]);
      }
      for (std::size_t k = 0; k + 1 < n_; ++k) jp.segments[k] = segment(j, k, jp.states[k], jp.states[k + 1]);
    }
    resynchronize();
    return std::isfinite(cycle());
  }

  /// The families' cache this search uses from now on (a thread's own: the cache is not shared between threads).
  void use(SegmentCache& cache) { cache_ = &cache; }

  [[nodiscard]] double cycle() const { return std::accumulate(T_.begin(), T_.end(), 0.0); }

  /// Wind-up allowed: the cycle's descent by sequential linear programs over every joint's (v, a) coordinates at once
  /// (optim::minimize_sum_of_maxima, docs/method.md §12.4); returns the families built. Never lengthens the cycle.
  std::size_t descend(const optim::TrustRegionOptions& opt) {
    CycleModel model(*this);
    (void)optim::minimize_sum_of_maxima(model, opt);
    return model.evaluations;
  }
  /// The given state that cannot be joined to its neighbouring waypoint when cycle() is infinite: the start's when
  /// the first segment has no duration, else the end's.
  [[nodiscard]] const char* unjoinable() const {
    return T_.empty() || !std::isfinite(T_.front()) ? "start_state" : "end_state";
  }

  /// The trajectory of the current states. A duration a joint's family admits but its exact-duration solve refuses
  /// (an interval end off by rounding) is moved to the next duration all admit, 1e-9, 4e-9, … relative later;
  /// false when that fails 8 times.
  bool build(Solved& out) {
    std::vector<trajectory::JointTrack> tracks(nj_);
    for (std::size_t k = 0; k + 1 < n_; ++k) {
      std::vector<trajectory::Profile> ps(nj_);
      bool ok = false;
      for (int attempt = 0; attempt < 8 && !ok; ++attempt) {
        ok = true;
        for (std::size_t j = 0; j < nj_ && ok; ++j) {
          trajectory::ProfileStatus st{};
          ps[j] = plans_[j].segments[k].with_duration(T_[k], &st);
          ok = st == trajectory::ProfileStatus::Ok;
        }
        if (!ok) {
          scratch_.clear();
          for (const auto& jp : plans_) scratch_.push_back(&jp.segments[k]);
          T_[k] = synchronized(scratch_, T_[k] * (1 + 1e-9 * std::pow(4.0, attempt)));
          if (!std::isfinite(T_[k])) return false;
        }
      }
      if (!ok) return false;
      for (std::size_t j = 0; j < nj_; ++j) ps[j].append_segments(tracks[j].segments);
    }
    out.trajectory = trajectory::Trajectory(std::move(tracks));
    out.durations = T_;
    return true;
  }

 private:
  void setup(std::size_t j) {
    auto& jp = plans_[j];
    const auto& q = in_->waypoints[j];
    // Planned a hair inside the limits, so that rounding in the polynomial pieces never puts a peak over one.
    jp.lim = in_->limits[j];
    jp.lim.max_velocity *= 1 - kInside;
    jp.lim.max_acceleration *= 1 - kInside;
    jp.lim.max_jerk *= 1 - kInside;
    // The range by 1e-9 of its span (never past a waypoint): a wind-up that touches it is planned just inside (the
    // position peaks of the cubic pieces round by ~1e-12 rad).
    const double span = jp.lim.upper - jp.lim.lower;
    if (std::isfinite(span)) {
      const auto [lowest, highest] = std::minmax_element(q.begin(), q.end());
      jp.lim.lower = std::min(jp.lim.lower + 1e-9 * span, *lowest);
      jp.lim.upper = std::max(jp.lim.upper - 1e-9 * span, *highest);
    }
    jp.q = q;
    jp.states.resize(n_);
    jp.pass.assign(n_, Pass::Rest);
    jp.dir.assign(n_, 0.0);
    jp.zone_turn.assign(n_, 0);
    for (std::size_t k = 0; k < n_; ++k) {
      jp.states[k] = {q[k], 0, 0};
      if (k == 0 || k + 1 == n_) continue;
      const double si = sign_of(q[k] - q[k - 1]), so = sign_of(q[k + 1] - q[k]);
      if (si != 0 && si == so) jp.pass[k] = Pass::Through;
      if (si != 0 && so == -si) jp.pass[k] = Pass::Turn;
      jp.dir[k] = si;
    }
    if (!in_->start.empty()) jp.states[0] = {q[0], in_->start[j][0], in_->start[j][1]};
    if (!in_->end.empty()) jp.states[n_ - 1] = {q[n_ - 1], in_->end[j][0], in_->end[j][1]};
    for (std::size_t k = 0; k + 1 < n_; ++k) jp.segments.push_back(segment(j, k, jp.states[k], jp.states[k + 1]));
  }

  /// The family of joint j's segment k from state a to b (from the cache when built before in the same mode). The
  /// reference holds until the next call: a family kept beyond it is copied.
  [[nodiscard]] const JerkSegment& segment(std::size_t j, std::size_t k, const KinState& a, const KinState& b) const {
    const auto& jp = plans_[j];
    const double mode = free_ ? 1.0 : (jp.zone_turn[k] ? 2.0 : 0.0) + (jp.zone_turn[k + 1] ? 4.0 : 0.0);
    const std::array<double, 8> key{static_cast<double>(j * n_ + k), mode, a.p, a.v, a.a, b.p, b.v, b.a};
    return cache_->get(key, [&](std::optional<JerkSegment>& out) { build_segment(out, j, k, a, b); });
  }

  void build_segment(std::optional<JerkSegment>& out, std::size_t j, std::size_t k, const KinState& a,
                     const KinState& b) const {
    const bool free_ends = (k == 0 && !in_->start.empty()) || (k + 2 == n_ && !in_->end.empty());
    const auto& jp = plans_[j];
    if (free_ || !(jp.zone_turn[k] || jp.zone_turn[k + 1])) return family(out, a, b, jp.lim, free_ends, !free_);
    // A joint reversing in a zone: free mode, kept between the segment's ends and within the zone's radius of the
    // waypoint where it reverses (its wind-up is bounded by the zone).
    trajectory::JointLimits L = jp.lim;
    double lo = std::min(a.p, b.p), hi = std::max(a.p, b.p);
    for (const std::size_t t : {k, k + 1})
      if (jp.zone_turn[t]) {
        lo = std::min(lo, jp.q[t] - in_->zone(t));
        hi = std::max(hi, jp.q[t] + in_->zone(t));
      }
    L.lower = std::max(L.lower, lo);
    L.upper = std::min(L.upper, hi);
    family(out, a, b, L, free_ends, false);
  }

  /// Every segment's synchronized duration T_k [s] from the current families.
  void resynchronize() {
    for (std::size_t k = 0; k + 1 < n_; ++k) T_[k] = duration_of(k, nj_, nullptr);
  }

  /// The largest minimal duration [s] of segment k over the joints other than `jx`: a floor of its synchronized
  /// duration whatever joint jx's state.
  [[nodiscard]] double others_minimum(std::size_t k, std::size_t jx) const {
    return trajectory::slowest_minimum(
        nj_, [&](std::size_t j) -> const JerkSegment& { return plans_[j].segments[k]; },
        [](std::size_t) { return 0.0; }, jx);
  }

  /// Duration of segment k with joint `jx`'s family replaced by `alt` (jx = nj_: none replaced).
  [[nodiscard]] double duration_of(std::size_t k, std::size_t jx, const JerkSegment* alt) const {
    std::vector<const JerkSegment*>& segs = scratch_;
    segs.clear();
    for (std::size_t j = 0; j < nj_; ++j) segs.push_back(j == jx ? alt : &plans_[j].segments[k]);
    return synchronized(segs);
  }

  /// Tries the coordinates of joint j at waypoint k moved by (dv, da, dp): velocity, acceleration, and in a zone the
  /// pass point (dp in zone radii; the group's pass point stays in the zone's ball). Returns 1 when kept, 0 when tried
  /// and dropped, −1 when there was nothing to try (fixed coordinate or at its bound).
  int try_move(std::size_t j, std::size_t k, double dv, double da, double dp) {
    auto& jp = plans_[j];
    if (jp.pass[k] == Pass::Rest && (dv != 0 || da != 0)) return -1;
    if (dv != 0 && jp.pass[k] == Pass::Turn) return -1;
    if (da != 0 && !std::isfinite(jp.lim.max_jerk)) return -1;
    double* x = &coords_[(j * n_ + k) * 3];
    const double vlo = jp.pass[k] == Pass::Free ? -1.0 : 0.0, alo = jp.pass[k] == Pass::Turn ? 0.0 : -1.0;
    const double nv = std::clamp(x[0] + dv, vlo, 1.0), na = std::clamp(x[1] + da, alo, 1.0);
    double np = x[2];
    if (dp != 0) {
      double others = 0;  // Σ of the other joints' squared offsets (in zone radii)
      for (std::size_t i = 0; i < nj_; ++i)
        if (i != j) others += coords_[(i * n_ + k) * 3 + 2] * coords_[(i * n_ + k) * 3 + 2];
      const double room = std::sqrt(std::max(0.0, 1 - others)) * (1 - 1e-9);  // strictly inside: rounding
      np = std::clamp(x[2] + dp, -room, room);
    }
    if (nv == x[0] && na == x[1] && np == x[2]) return -1;
    const double p = jp.q[k] + np * in_->zone(k);
    const KinState s = state_of(jp, k, p, nv, na);
    const double now = T_[k - 1] + T_[k];
    // Each segment lasts at least the other joints' minimal durations (a synchronized duration is at least every
    // joint's): when those leave no gain, no state of joint j can — rejected before a family is built. Where another
    // joint holds both segments (most joints, most trials) this saves both families; the rejection is the one the
    // checks below would reach (t0 ≥ others0, t1 ≥ others1, and the subtractions round monotonically).
    const double others0 = others_minimum(k - 1, j), others1 = others_minimum(k, j);
    if (!(now - others0 - others1 > 1e-13 * now)) return 0;
    const JerkSegment& before = segment(j, k - 1, jp.states[k - 1], s);
    if (before.status() != trajectory::ProfileStatus::Ok) return 0;
    const double t0 = duration_of(k - 1, j, &before);   // `before` is not used after the next segment()
    if (!(now - t0 - others1 > 1e-13 * now)) return 0;  // segment k cannot make up for it: not solved
    const JerkSegment& after = segment(j, k, s, jp.states[k + 1]);
    if (after.status() != trajectory::ProfileStatus::Ok) return 0;
    const double t1 = duration_of(k, j, &after);
    if (!std::isfinite(t0 + t1)) return 0;
    if (!(now - t0 - t1 > 1e-13 * now)) return 0;
    x[0] = nv;
    x[1] = na;
    x[2] = np;
    jp.segments[k] = after;
    jp.segments[k - 1] = segment(j, k - 1, jp.states[k - 1], s);  // the same family again (kept or rebuilt)
    jp.states[k] = s;
    T_[k - 1] = t0;
    T_[k] = t1;
    return 1;
  }

  /// True when joint j's minimal duration holds segment k − 1 or k at its synchronized duration.
  [[nodiscard]] bool holds(std::size_t j, std::size_t k) const {
    const auto& jp = plans_[j];
    return jp.segments[k - 1].min_duration() >= T_[k - 1] * (1 - 1e-9) ||
           jp.segments[k].min_duration() >= T_[k] * (1 - 1e-9);
  }

  /// Moves the velocity and acceleration coordinates at waypoint k by (dv, da) together for every joint that holds
  /// one of its segments (each clamped to its bounds; joints that cannot move keep theirs): where two joints hold a
  /// segment, neither can shorten it alone. The other joints keep their states (moving them gains nothing and may
  /// make one of them the new holder). Returns as try_move.
  int try_group(std::size_t k, double dv, double da) {
    std::size_t holding = 0;  // only where two joints or more hold: otherwise the single steps see every gain
    for (std::size_t j = 0; j < nj_; ++j) holding += holds(j, k);
    if (holding < 2) return -1;
    group_.clear();
    for (std::size_t j = 0; j < nj_; ++j) {
      auto& jp = plans_[j];
      if (!holds(j, k)) continue;
      const double* x = &coords_[(j * n_ + k) * 3];
      double nv = x[0], na = x[1];
      if (jp.pass[k] != Pass::Rest && jp.pass[k] != Pass::Turn) {
        const double vlo = jp.pass[k] == Pass::Free ? -1.0 : 0.0;
        nv = std::clamp(x[0] + dv, vlo, 1.0);
      }
      if (jp.pass[k] != Pass::Rest && std::isfinite(jp.lim.max_jerk))
        na = std::clamp(x[1] + da, jp.pass[k] == Pass::Turn ? 0.0 : -1.0, 1.0);
      if (nv == x[0] && na == x[1]) continue;
      const KinState st = state_of(jp, k, jp.states[k].p, nv, na);
      group_.push_back({j, nv, na, st, segment(j, k - 1, jp.states[k - 1], st), std::nullopt});
      if (group_.back().before.status() != trajectory::ProfileStatus::Ok) return 0;
    }
    if (group_.size() < 2) return -1;  // one joint: a single step, tried already
    const double now = T_[k - 1] + T_[k];
    const auto moved = [&](std::size_t j) -> const GroupMove* {
      for (const auto& g : group_)
        if (g.joint == j) return &g;
      return nullptr;
    };
    const auto durations = [&](std::size_t seg, bool after) {
      scratch_.clear();
      for (std::size_t j = 0; j < nj_; ++j) {
        const GroupMove* g = moved(j);
        scratch_.push_back(g ? (after ? &*g->after : &g->before) : &plans_[j].segments[seg]);
      }
      return synchronized(scratch_);
    };
    const double t0 = durations(k - 1, false);
    // Segment k lasts at least the joints' that keep their state: when that leaves no gain, its families are not
    // built (the rejection the check below would reach).
    double kept = 0;
    for (std::size_t j = 0; j < nj_; ++j)
      if (!moved(j)) kept = std::max(kept, plans_[j].segments[k].min_duration());
    if (!std::isfinite(t0) || !(now - t0 - kept > 1e-13 * now)) return 0;
    for (auto& g : group_) {
      g.after = segment(g.joint, k, g.state, plans_[g.joint].states[k + 1]);
      if (g.after->status() != trajectory::ProfileStatus::Ok) return 0;
    }
    const double t1 = durations(k, true);
    if (!std::isfinite(t0 + t1) || !(now - t0 - t1 > 1e-13 * now)) return 0;
    for (const auto& g : group_) {
      double* x = &coords_[(g.joint * n_ + k) * 3];
      x[0] = g.v;
      x[1] = g.a;
      plans_[g.joint].states[k] = g.state;
      plans_[g.joint].segments[k - 1] = g.before;
      plans_[g.joint].segments[k] = *g.after;
    }
    T_[k - 1] = t0;
    T_[k] = t1;
    return 1;
  }

  /// The cycle as a sum of maxima for optim::minimize_sum_of_maxima: variables (joint, interior waypoint, v or a)
  /// in coordinates, groups the segments, T_k the synchronized duration (exact), rows the minimal durations of the
  /// joints within kNear of their segment's slowest, gradients by forward differences of kStep.
  class CycleModel {
   public:
    explicit CycleModel(Search& s) : s_(&s), inner_(s.n_ - 2) {}
    [[nodiscard]] std::size_t variables() const { return s_->nj_ * inner_ * 2; }
    [[nodiscard]] std::size_t groups() const { return s_->n_ - 1; }
    [[nodiscard]] double value() const { return s_->cycle(); }

    void linearize(std::vector<optim::MinimaxRow>& rows) {
      rows.clear();
      used_.assign(variables(), 0);
      for (std::size_t k = 0; k + 1 < s_->n_; ++k) {
        double slowest = 0;
        for (const auto& jp : s_->plans_) slowest = std::max(slowest, jp.segments[k].min_duration());
        for (std::size_t j = 0; j < s_->nj_; ++j) {
          const double t = s_->plans_[j].segments[k].min_duration();
          if (t >= slowest * (1 - kNear)) rows.push_back(row(j, k, t));
        }
      }
    }
    void room(std::vector<double>& lower, std::vector<double>& upper) const {
      for (std::size_t j = 0; j < s_->nj_; ++j)
        for (std::size_t k = 1; k + 1 < s_->n_; ++k)
          for (int c = 0; c < 2; ++c) {
            const std::size_t i = index(j, k, c);
            const double x = s_->coords_[(j * s_->n_ + k) * 3 + c];
            lower[i] = used_[i] ? -1 - x : 0.0;
            upper[i] = used_[i] ? 1 - x : 0.0;
          }
    }
    void move(std::span<const double> d) {
      saved_.clear();
      saved_T_ = s_->T_;
      for (std::size_t j = 0; j < s_->nj_; ++j) {
        bool moved = false;
        for (std::size_t i = index(j, 1, 0); i < index(j + 1, 1, 0); ++i) moved = moved || d[i] != 0;
        if (!moved) continue;
        auto& jp = s_->plans_[j];
        saved_.push_back({j,
                          jp.states,
                          jp.segments,
                          {s_->coords_.begin() + static_cast<std::ptrdiff_t>(j * s_->n_ * 3),
                           s_->coords_.begin() + static_cast<std::ptrdiff_t>((j + 1) * s_->n_ * 3)}});
        for (std::size_t k = 1; k + 1 < s_->n_; ++k) {
          double* x = &s_->coords_[(j * s_->n_ + k) * 3];
          x[0] = std::clamp(x[0] + d[index(j, k, 0)], -1.0, 1.0);
          x[1] = std::clamp(x[1] + d[index(j, k, 1)], -1.0, 1.0);
          jp.states[k] = state_of(jp, k, jp.states[k].p, x[0], x[1]);
        }
        for (std::size_t k = 0; k + 1 < s_->n_; ++k) {
          if (same(jp.states[k], saved_.back().states[k]) && same(jp.states[k + 1], saved_.back().states[k + 1]))
            continue;
          jp.segments[k] = s_->segment(j, k, jp.states[k], jp.states[k + 1]);
          ++evaluations;
        }
      }
      s_->resynchronize();
    }
    void undo() {
      for (auto& m : saved_) {
        auto& jp = s_->plans_[m.joint];
        jp.states = std::move(m.states);
        jp.segments = std::move(m.segments);
        std::copy(m.coords.begin(), m.coords.end(),
                  s_->coords_.begin() + static_cast<std::ptrdiff_t>(m.joint * s_->n_ * 3));
      }
      saved_.clear();
      s_->T_ = saved_T_;
    }
    std::size_t evaluations = 0;

   private:
    static constexpr double kNear = 0.05;  // rows: within 5 % of the segment's slowest minimal duration
    static constexpr double kStep = 1e-6;  // forward-difference step [coordinate units]
    static bool same(const KinState& a, const KinState& b) { return a.p == b.p && a.v == b.v && a.a == b.a; }
    [[nodiscard]] std::size_t index(std::size_t j, std::size_t k, int c) const {
      return (j * inner_ + (k - 1)) * 2 + static_cast<std::size_t>(c);
    }
    /// Joint j's minimal duration t of segment k and its slopes in the coordinates of the segment's inner ends.
    optim::MinimaxRow row(std::size_t j, std::size_t k, double t) {
      optim::MinimaxRow r{k, t, {}};
      const auto& jp = s_->plans_[j];
      for (const std::size_t w : {k, k + 1}) {
        if (w == 0 || w + 1 == s_->n_) continue;
        for (int c = 0; c < (std::isfinite(jp.lim.max_jerk) ? 2 : 1); ++c) {
          const double* x = &s_->coords_[(j * s_->n_ + w) * 3];
          const double h = x[c] + kStep > 1 ? -kStep : kStep;
          const KinState st = state_of(jp, w, jp.states[w].p, c == 0 ? x[0] + h : x[0], c == 1 ? x[1] + h : x[1]);
          const KinState& from = w == k ? st : jp.states[k];
          const KinState& to = w == k ? jp.states[k + 1] : st;
          // The fastest member carried to the probe's states; a family only where it leaves its limits.
          double tp = jp.segments[k].fastest_at(from, to);
          if (std::isnan(tp)) {
            s_->build_segment(probe_, j, k, from, to);
            ++evaluations;
            if (probe_->status() != trajectory::ProfileStatus::Ok) continue;  // a slope into the infeasible: none
            tp = probe_->min_duration();
          }
          const double slope = (tp - t) / h;
          if (slope == 0) continue;  // a coordinate the model cannot see stays (no arbitrary moves)
          r.gradient.emplace_back(index(j, w, c), slope);
          used_[index(j, w, c)] = 1;
        }
      }
      return r;
    }
    struct Saved {
      std::size_t joint;
      std::vector<KinState> states;
      std::vector<JerkSegment> segments;
      std::vector<double> coords;
    };
    Search* s_;
    std::size_t inner_;
    std::vector<char> used_;
    std::vector<Saved> saved_;
    std::vector<double> saved_T_;
    std::optional<JerkSegment> probe_;
  };

  struct GroupMove {
    std::size_t joint;
    double v, a;
    KinState state;
    JerkSegment before;
    std::optional<JerkSegment> after;  // built only where segment k can still gain
  };

  const Input* in_;
  const SmoothOptions* opt_;
  SegmentCache* cache_;
  std::vector<GroupMove> group_;
  std::size_t n_, nj_;
  std::vector<JointPlan> plans_;
  std::vector<double> coords_;  // (joint, waypoint, {v, a})
  std::vector<double> T_;
  bool zones_ = false;  // fly-by zones open (open_zones)
  bool free_ = false;   // wind-up allowed: every segment's family in free mode (with the position range)
  mutable std::vector<const JerkSegment*> scratch_;
};

/// Wind-up allowed (docs/method.md §12.4): the best of the first descent (from `search`, the best motion without
/// wind-up) and the scattered starts from the states `drawn`, each a coarse pattern search and a descent by linear
/// programs, a scattered start given up when still longer than the first descent after its first `start_checkpoint`
/// programs; the first of the shortest (as one thread in order). Two rounds on `options.threads` threads: the first
/// descent beside the scattered starts' coarse phases, then their descents; the same result with any number of threads.
/// Adds the families built to `evaluations`; the result uses `cache`.
Search wind_up_best(const Search& search, const std::vector<std::vector<double>>& drawn, const SmoothOptions& options,
                    SegmentCache& cache, std::size_t& evaluations) {
  const int coarse = std::min(options.levels, options.coarse_levels);
  optim::TrustRegionOptions descent;
  descent.max_iterations = options.descent_iterations;
  const std::size_t n = drawn.size() + 1;  // 0: the first descent's search
  std::vector<std::optional<Search>> runs(n);
  std::vector<std::size_t> evals(n, 0);
  const auto coarse_phase = [&](std::size_t i, SegmentCache& c) {
    Search s = search;
    s.use(c);
    if (i > 0 && !s.scatter(drawn[i - 1])) return;  // states that cannot be synchronized: dropped
    evals[i] = s.run(1, coarse);
    if (i == 0) evals[i] += s.descend(descent);
    runs[i] = std::move(s);
  };
  // A scattered start still longer than the first descent after its first programs is given up (SmoothOptions).
  const auto descent_phase = [&](std::size_t i, SegmentCache& c) {
    if (!runs[i + 1]) return;
    optim::TrustRegionOptions checked = descent;
    checked.checkpoint = options.start_checkpoint;
    checked.checkpoint_value = runs[0]->cycle();  // known: the first round has ended
    runs[i + 1]->use(c);
    evals[i + 1] += runs[i + 1]->descend(checked);
  };
  in_two_rounds(thread_count(options.threads, n), cache, options.segment_cache, n, coarse_phase, n - 1, descent_phase);
  std::size_t best = 0;
  for (std::size_t i = 0; i < n; ++i) {
    evaluations += evals[i];
    if (runs[i] && runs[i]->cycle() < runs[best]->cycle()) best = i;
  }
  runs[best]->use(cache);  // it may point to another thread's cache, which ends here
  return std::move(*runs[best]);
}
}  // namespace

Smooth::Smooth(Input input, SmoothOptions options) : input_(std::move(input)), options_(options) {
  (void)trajectory::TimeObjective(input_.waypoints, input_.limits);  // validates waypoints and limits
  const auto check = [&](const std::vector<std::array<double, 2>>& s, const char* what) {
    if (s.empty()) return;
    if (s.size() != input_.joints())
      throw std::invalid_argument(fmt::format("{}: {} joints given, expected {}", what, s.size(), input_.joints()));
    for (std::size_t j = 0; j < s.size(); ++j) {
      const auto& L = input_.limits[j];
      if (!(std::abs(s[j][0]) <= L.max_velocity) || !(std::abs(s[j][1]) <= L.max_acceleration))
        throw std::invalid_argument(fmt::format("{}: joint {} state ({}, {}) outside |v| <= {}, |a| <= {}", what, j + 1,
                                                s[j][0], s[j][1], L.max_velocity, L.max_acceleration));
    }
  };
  check(input_.start, "start_state");
  check(input_.end, "end_state");
}

Solved Smooth::solve(const SolveContext& context) const {
  // The cache pays where families repeat: the wind-up search's scattered starts and free states. Without wind-up the
  // search rejects most trials before building a family, and the slots would cost more than they save.
  SegmentCache cache(input_.allow_wind_up ? options_.segment_cache : 0);
  Search search(input_, options_, cache);
  if (!std::isfinite(search.cycle()))
    throw InputError(
        fmt::format("{}: a joint cannot join its given {} state to the neighbouring waypoint", search.unjoinable(),
                    search.unjoinable() == std::string("start_state") ? "start" : "end"),
        search.unjoinable());
  Solved out;
  const int levels = options_.levels;
  out.evaluations = search.run(1, levels);
  if (std::any_of(input_.zones.begin(), input_.zones.end(), [](double r) { return r > 0; })) {
    // From the best exact pass: the zones' freedom is a superset, so the result is never slower than without.
    search.open_zones();
    out.evaluations += search.run(1, levels);
  }
  if (input_.allow_wind_up) {
    // From the best motion without wind-up and from scattered states (seeded): a coarse pattern search, then the
    // descent by linear programs; the best is polished by the pattern search's fine steps (docs/method.md §12.4).
    search.allow_wind_up();
    std::mt19937_64 g(context.settings.seed);
    std::vector<std::vector<double>> drawn;
    for (int start = 0; start < input_.wind_up_starts; ++start) drawn.push_back(search.draw_scatter(g));
    Search best = wind_up_best(search, drawn, options_, cache, out.evaluations);
    out.evaluations += best.run(std::min(levels, options_.polish_level), levels);
    if (best.cycle() < search.cycle()) search = std::move(best);
  }
  const bool built = search.build(out);
  if (!input_.start.empty() || !input_.end.empty()) {  // moving ends: no stop baseline, no time scaling
    if (!built) throw std::logic_error("smooth: a synchronized duration was admitted but not built");
    // Time scaling would change the given end velocities: the exact check must pass as built.
    if (!within(out, input_.limits))
      throw std::logic_error("smooth: the trajectory between moving ends exceeds a limit as built");
    return out;
  }
  // Never slower than stopping at every waypoint (the search starts there; this guards rounding in the families,
  // and answers should their intervals ever disagree with their exact solves — not seen in 10,000-task studies).
  const Solved stop = Stop(input_).solve(context);
  const std::size_t evals = out.evaluations;
  if (built) out = strictly_within(out, input_.limits);
  if (!built || stop.trajectory.duration() < out.trajectory.duration()) out = strictly_within(stop, input_.limits);
  out.evaluations = evals;
  out.reference = stop.trajectory.duration();  // what passing the waypoints at speed buys
  return out;
}

}  // namespace armtraj::scheme
