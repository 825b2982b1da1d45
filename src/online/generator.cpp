#include "armtraj/online/generator.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/online/brake.hpp"

namespace armtraj::online {

namespace {
using trajectory::JerkSegment;
using trajectory::KinState;
using trajectory::Profile;
using trajectory::ProfileStatus;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kPrefixPieces = 10;  // brake (≤ 7 phases) and stop (≤ 3)
constexpr std::size_t kSegmentPieces = 7;
/// Trial moves of one waypoint state, in units of the step: along v, along a.
constexpr double kMoves[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
constexpr int kFirstLevel = 2, kLastLevel = 6;  // steps 1/4 … 1/64 of a coordinate's range

/// Every |x| ≤ bound (false for NaN).
bool within(std::span<const double> x, double bound) {
  return std::all_of(x.begin(), x.end(), [bound](double d) { return std::abs(d) <= bound; });
}
}  // namespace

std::string_view name(Status s) {
  switch (s) {
    case Status::Working:
      return "working";
    case Status::Finished:
      return "finished";
    case Status::Error:
      return "error";
  }
  return "unknown";
}

void GeneratorOptions::validate() const {
  if (!(period > 0) || !std::isfinite(period))
    throw InputError(fmt::format("period: {}, expected a finite control period > 0 s", period), "period");
  if (max_waypoints < 1 || max_waypoints > 1024)
    throw InputError(fmt::format("max_waypoints: {}, expected 1 to 1024", max_waypoints), "max_waypoints");
  if (max_evaluations > 1000000)
    throw InputError(fmt::format("max_evaluations: {}, expected at most 1000000", max_evaluations), "max_evaluations");
}

Generator::Generator(std::vector<trajectory::JointLimits> limits, GeneratorOptions options)
    : limits_(std::move(limits)), options_(options), cap_(options.max_waypoints) {
  options_.validate();
  if (limits_.empty()) throw InputError("limits: no joints, expected at least one", "limits");
  for (std::size_t j = 0; j < limits_.size(); ++j) {
    const auto& L = limits_[j];
    const auto in = [](double x, double hi) { return x >= kMinLimit && x <= hi; };
    if (!in(L.max_velocity, 1e6) || !in(L.max_acceleration, 1e9) ||
        !(in(L.max_jerk, 1e12) || L.max_jerk == std::numeric_limits<double>::infinity()))
      throw InputError(fmt::format("limits[{}]: velocity {}, acceleration {}, jerk {}, expected velocity 1e-6 to 1e6 "
                                   "rad/s (m/s), acceleration 1e-6 to 1e9 rad/s², jerk 1e-6 to 1e12 rad/s³ or "
                                   "infinite",
                                   j, L.max_velocity, L.max_acceleration, L.max_jerk),
                       "limits");
  }
  const std::size_t nj = limits_.size();
  waypoints_.assign(cap_ * nj, 0.0);
  end_v_.assign(nj, 0.0);
  end_a_.assign(nj, 0.0);
  brake_.assign(nj, Profile{});
  stop_.assign(nj, Profile{});
  offset_.assign(nj, 0.0);
  start_.assign(nj, KinState{});
  pass_.assign(nj * (cap_ + 1), Pass::Rest);
  dir_.assign(nj * (cap_ + 1), 0.0);
  xv_.assign(nj * (cap_ + 1), 0.0);
  xa_.assign(nj * (cap_ + 1), 0.0);
  saved_xv_ = saved_xa_ = warm_dir_ = warm_xv_ = warm_xa_ = xv_;
  warm_pass_ = pass_;
  warm_w_ = waypoints_;
  segments_.resize(nj * cap_);
  spare_.resize(nj * cap_);
  spare_T_.assign(cap_, 0.0);
  profiles_.assign(nj * cap_, Profile{});
  trial_.resize(2);
  T_.assign(cap_, 0.0);
  pieces_.assign(nj * (kPrefixPieces + kSegmentPieces * cap_), Piece{});
  count_.assign(nj, 0);
  final_.assign(nj, KinState{});
}

JointState Generator::make_state() const {
  const std::size_t nj = joints();
  return {std::vector<double>(nj, 0.0), std::vector<double>(nj, 0.0), std::vector<double>(nj, 0.0)};
}

void Generator::set_target(std::span<const double> w, std::span<const double> ev, std::span<const double> ea) {
  const std::size_t nj = joints();
  if (w.empty() || w.size() % nj != 0 || w.size() / nj > cap_)
    throw InputError(
        fmt::format("waypoints: {} numbers, expected 1 to {} rows of {} joint positions", w.size(), cap_, nj),
        "waypoints");
  for (std::size_t i = 0; i < w.size(); ++i)
    if (!(std::abs(w[i]) <= kMaxPosition))
      throw InputError(
          fmt::format("waypoints[{}][{}]: {}, expected a position within ±{:g}", i / nj, i % nj, w[i], kMaxPosition),
          "waypoints");
  const auto check_end = [&](std::span<const double> x, const char* what, bool velocity) {
    if (!x.empty() && x.size() != nj)
      throw InputError(fmt::format("{}: {} numbers, expected {} (one per joint) or none (at rest)", what, x.size(), nj),
                       what);
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double lim = velocity ? limits_[j].max_velocity : limits_[j].max_acceleration;
      if (!(std::abs(x[j]) <= lim))
        throw InputError(fmt::format("{}[{}]: {}, expected a finite value within ±{}", what, j, x[j], lim), what);
    }
  };
  check_end(ev, "end_velocity", true);
  check_end(ea, "end_acceleration", false);
  std::copy(w.begin(), w.end(), waypoints_.begin());
  n_ = w.size() / nj;
  for (std::size_t j = 0; j < nj; ++j) {
    end_v_[j] = ev.empty() ? 0.0 : ev[j];
    end_a_[j] = ea.empty() || !std::isfinite(limits_[j].max_jerk) ? 0.0 : ea[j];
  }
  has_target_ = pending_ = true;
}

Status Generator::update(std::span<const double> q, std::span<const double> v, std::span<const double> a,
                         JointState& out) noexcept {
  const std::size_t nj = joints();
  if (!has_target_ || q.size() != nj || v.size() != nj || a.size() != nj || out.q.size() != nj || out.v.size() != nj ||
      out.a.size() != nj || !within(q, kMaxPosition) || !within(v, 1e6) || !within(a, 1e9))
    return Status::Error;
  if (pending_) {
    replan(q, v, a);
    pending_ = false;
  }
  t_ += options_.period;
  at(t_, out);
  return t_ >= duration_ ? Status::Finished : Status::Working;
}

// ---- re-planning ---------------------------------------------------------------------------------------------

/// The brake into the limits and, when the first waypoint cannot be reached monotonically, the stop (step 1, 2).
void Generator::prefix(std::size_t j, const KinState& s) {
  const auto& L = limits_[j];
  brake_[j] = brake(s, L);
  stop_[j] = Profile{};
  stop_[j].start = brake_[j].end();
  KinState e = stop_[j].start;
  const KinState first = n_ == 1 ? state(j, 1) : KinState{waypoints_[j], 0, 0};
  auto& segment = segments_[j * cap_];  // segment 0 at the search's first point (waypoint 1 at rest), kept
  segment.emplace(e, first, L, !options_.wind_up);
  if (segment->status() == ProfileStatus::NoMotion && !options_.wind_up && free_segment(j, 0))
    segment.emplace(e, first, L, false);
  if (segment->status() != ProfileStatus::Ok) {
    segment.reset();
    stop_[j] = stop(e, L);
    e = stop_[j].end();
    e.v = 0;
    if (std::isfinite(L.max_jerk)) e.a = 0;
  }
  start_[j] = e;
  offset_[j] = brake_[j].duration() + stop_[j].duration();
}

/// How each joint passes each interior waypoint without winding up (docs/method.md §12.3).
void Generator::passes() {
  const std::size_t nj = joints();
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t k = 1; k < n_; ++k) {
      const double before = k == 1 ? start_[j].p : waypoints_[(k - 2) * nj + j];
      const double here = waypoints_[(k - 1) * nj + j], after = waypoints_[k * nj + j];
      const double din = here - before, dout = after - here;
      const std::size_t i = at_index(j, k);
      dir_[i] = din > 0 ? 1.0 : -1.0;
      xv_[i] = xa_[i] = 0;
      pass_[i] = din == 0 || dout == 0 ? Pass::Rest : ((din > 0) == (dout > 0) ? Pass::Through : Pass::Turn);
    }
}

/// The state of joint j at point k (0: the pre-trajectory's end; n: the target's end state).
KinState Generator::state(std::size_t j, std::size_t k) const {
  if (k == 0) return start_[j];
  const std::size_t nj = joints();
  const double p = waypoints_[(k - 1) * nj + j];
  if (k == n_) return relaxed_ ? KinState{p, 0, 0} : KinState{p, end_v_[j], end_a_[j]};
  const std::size_t i = at_index(j, k);
  const auto& L = limits_[j];
  const double A = std::isfinite(L.max_jerk) ? L.max_acceleration : 0.0;
  switch (pass_[i]) {
    case Pass::Through:
      return {p, dir_[i] * xv_[i] * L.max_velocity, xa_[i] * A};
    case Pass::Turn:
      return {p, 0, -dir_[i] * xa_[i] * A};
    case Pass::Rest:
      break;
  }
  return {p, 0, 0};
}

/// True when joint j's segment k may move against its direction: with wind-up allowed, or into a moving end state
/// (matching a velocity the way back needs one reversal, as on a conveyor).
bool Generator::free_segment(std::size_t j, std::size_t k) const {
  return options_.wind_up || (k + 1 == n_ && !relaxed_ && (end_v_[j] != 0 || end_a_[j] != 0));
}

bool Generator::solve(std::size_t j, std::size_t k, std::optional<JerkSegment>& out) const {
  const KinState from = state(j, k), to = state(j, k + 1);
  out.emplace(from, to, limits_[j], !options_.wind_up);
  if (out->status() == ProfileStatus::NoMotion && !options_.wind_up && free_segment(j, k))
    out.emplace(from, to, limits_[j], false);
  return out->status() == ProfileStatus::Ok;
}

/// The smallest duration of segment k that every joint admits (segment 0 counted from the plan's start: joint j's
/// part lasts T − offset_j) and is at least `from`; `replaced` stands for joint `joint`'s family when given. +∞ if
/// none.
double Generator::sync(std::size_t k, std::size_t joint, const JerkSegment* replaced, double from) const {
  const auto seg = [&](std::size_t j) -> const JerkSegment& {
    return j == joint && replaced ? *replaced : family(j, k);
  };
  return trajectory::common_duration(
      joints(), seg, [&](std::size_t j) { return offset(j, k); }, from);
}

/// Solves every family at the current waypoint states (`reuse_first`: segment 0 as prefix() left it, when it has a
/// family); the total duration (+∞ if a segment has none).
double Generator::evaluate_all(bool reuse_first) {
  const std::size_t nj = joints();
  double total = 0;
  for (std::size_t k = 0; k < n_; ++k) {
    for (std::size_t j = 0; j < nj; ++j) {
      auto& seg = segments_[j * cap_ + k];
      if (k == 0 && reuse_first && seg && seg->status() == ProfileStatus::Ok) continue;
      if (!solve(j, k, seg)) return kInf;
    }
    T_[k] = sync(k, nj, nullptr);
    total += T_[k];
  }
  return total;
}

/// The analytic first guess: a joint passing through a waypoint does so at the smaller of its mean speeds over
/// the two segments around it (from the stop baseline's durations), its acceleration 0. Kept if it is faster.
double Generator::first_guess(double baseline) {
  const std::size_t nj = joints();
  saved_xv_ = xv_;
  saved_xa_ = xa_;
  bool moved = false;
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t k = 1; k < n_; ++k) {
      const std::size_t i = at_index(j, k);
      if (pass_[i] != Pass::Through) continue;
      const KinState before = state(j, k - 1), here = state(j, k), after = state(j, k + 1);
      const double speed = std::min(std::abs(here.p - before.p) / T_[k - 1], std::abs(after.p - here.p) / T_[k]);
      xv_[i] = std::clamp(speed / limits_[j].max_velocity, 0.0, 1.0);
      moved = moved || xv_[i] > 0;
    }
  return moved ? keep_if_faster(baseline) : baseline;
}

/// The previous plan's waypoint states (options().warm_start): where the target's interior rows are the last
/// plan's rows s … s + n − 2 for some s (the same target, or its tail after s waypoints were passed), each joint
/// whose pass there is the same takes its coordinates; kept if faster than `current`, within the evaluation budget.
double Generator::warm_guess(double current) {
  const std::size_t nj = joints();
  if (!options_.warm_start || n_ < 2 || warm_n_ < n_ || evaluations_ >= options_.max_evaluations) return current;
  const auto rows_match = [&](std::size_t s) {
    return std::equal(waypoints_.begin(), waypoints_.begin() + static_cast<std::ptrdiff_t>((n_ - 1) * nj),
                      warm_w_.begin() + static_cast<std::ptrdiff_t>(s * nj));
  };
  std::size_t s = 0;
  while (s + n_ <= warm_n_ && !rows_match(s)) ++s;
  if (s + n_ > warm_n_) return current;
  if (s != 0) {  // the last search's position counts the passed rows: a search of the tail starts over
    search_level_ = kFirstLevel;
    search_at_ = 0;
  }
  saved_xv_ = xv_;
  saved_xa_ = xa_;
  bool moved = false;
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t k = 1; k < n_; ++k) {
      const std::size_t i = at_index(j, k), w = at_index(j, k + s);
      if (pass_[i] != warm_pass_[w] || dir_[i] != warm_dir_[w]) continue;
      moved = moved || xv_[i] != warm_xv_[w] || xa_[i] != warm_xa_[w];
      xv_[i] = warm_xv_[w];
      xa_[i] = warm_xa_[w];
    }
  if (!moved) return current;
  const double total = keep_if_faster(current);
  report_.warm_started = total < current;
  return total;
}

/// Evaluates every family at the waypoint states just set (one evaluation of the budget) and keeps them if the total
/// is below `current`; else restores the states saved in saved_xv_, saved_xa_ with their families and durations.
double Generator::keep_if_faster(double current) {
  ++evaluations_;
  segments_.swap(spare_);  // the current families and durations stay in the spare storage (no copy)
  std::copy(T_.begin(), T_.end(), spare_T_.begin());
  const double total = evaluate_all();
  if (total < current) return total;
  segments_.swap(spare_);
  std::copy(spare_T_.begin(), spare_T_.end(), T_.begin());
  xv_ = saved_xv_;
  xa_ = saved_xa_;
  return current;
}

/// Keeps the plan's target rows, passes and coordinates for the next re-plan's warm start (no allocation: the
/// storage is reserved at construction).
void Generator::remember() {
  warm_n_ = n_;
  std::copy(waypoints_.begin(), waypoints_.end(), warm_w_.begin());
  std::copy(pass_.begin(), pass_.end(), warm_pass_.begin());
  std::copy(dir_.begin(), dir_.end(), warm_dir_.begin());
  std::copy(xv_.begin(), xv_.end(), warm_xv_.begin());
  std::copy(xa_.begin(), xa_.end(), warm_xa_.begin());
}

/// False when no state of joint j at waypoint k can shorten segments k − 1 and k: each lasts at least every other
/// joint's minimal duration (segment 0: plus its offset), and those already leave no gain. A trial it rejects is
/// rejected without building a family, as the full trial would reject it (its durations are at least these, and the
/// sums round monotonically), and is not counted in the budget: the search follows the same path and goes further
/// along it for the same cost (docs/method.md §12.4).
bool Generator::can_gain(std::size_t j, std::size_t k) const {
  const auto others = [&](std::size_t s) {
    return trajectory::slowest_minimum(
        joints(), [&](std::size_t i) -> const JerkSegment& { return family(i, s); },
        [&](std::size_t i) { return offset(i, s); }, j);
  };
  return others(k - 1) + others(k) < T_[k - 1] + T_[k] - 1e-12 * (T_[k - 1] + T_[k]);
}

int Generator::try_move(std::size_t j, std::size_t k, double dv, double da) {
  const std::size_t i = at_index(j, k);
  const Pass pass = pass_[i];
  if (pass == Pass::Rest) return -1;
  const bool jerk_limited = std::isfinite(limits_[j].max_jerk);
  const double ov = xv_[i], oa = xa_[i];
  const double nv = pass == Pass::Through ? std::clamp(ov + dv, 0.0, 1.0) : 0.0;
  const double na = jerk_limited ? std::clamp(oa + da, pass == Pass::Turn ? 0.0 : -1.0, 1.0) : 0.0;
  if (nv == ov && na == oa) return -1;
  if (!can_gain(j, k)) return 0;
  ++evaluations_;
  xv_[i] = nv;
  xa_[i] = na;
  const bool ok = solve(j, k - 1, trial_[0]) && solve(j, k, trial_[1]);
  const double Ta = ok ? sync(k - 1, j, &*trial_[0]) : kInf, Tb = ok ? sync(k, j, &*trial_[1]) : kInf;
  if (!(Ta + Tb < T_[k - 1] + T_[k] - 1e-12 * (T_[k - 1] + T_[k]))) {
    xv_[i] = ov;
    xa_[i] = oa;
    return 0;
  }
  std::swap(segments_[j * cap_ + k - 1], trial_[0]);
  std::swap(segments_[j * cap_ + k], trial_[1]);
  T_[k - 1] = Ta;
  T_[k] = Tb;
  return 1;
}

/// Pattern search over the interior waypoints' coordinates, steps 1/4 … 1/64, within the evaluation budget: sweeps
/// over (waypoint, joint, move) while one improves, then the next step. A warm start on the same target resumes
/// where the last search ran out of budget (level and sweep position, search_level_ and search_at_; warm_guess()
/// resets them for a tail), so repeated
/// re-plans go on through the search instead of repeating its first moves.
void Generator::search(bool resume) {
  const std::size_t nj = joints(), moves = std::size(kMoves), sweep = (n_ - 1) * nj * moves;
  int level = resume ? std::max(search_level_, kFirstLevel) : kFirstLevel;
  std::size_t at = resume ? search_at_ : 0;
  search_level_ = kFirstLevel;  // a search that runs to its end starts over next time
  search_at_ = 0;
  if (sweep == 0) return;
  for (; level <= kLastLevel; ++level) {
    const double h = std::ldexp(1.0, -level);
    for (bool improved = true; improved;) {
      improved = false;
      for (std::size_t c = 0; c < sweep; ++c) {
        const std::size_t i = (at + c) % sweep, k = 1 + i / (nj * moves), j = i / moves % nj, m = i % moves;
        if (evaluations_ >= options_.max_evaluations) {
          search_level_ = level;
          search_at_ = i;
          return;
        }
        improved = try_move(j, k, kMoves[m][0] * h, kMoves[m][1] * h) == 1 || improved;
      }
    }
    at = 0;
  }
}

/// Appends profile `p`, starting at `t` [s] of the plan, to joint j's pieces.
void Generator::append(std::size_t j, const Profile& p, double t) {
  Piece* base = &pieces_[j * (kPrefixPieces + kSegmentPieces * cap_)];
  for (std::size_t i = 0; i < p.count; ++i) {
    const KinState s = p.after(i);
    base[count_[j]++] = {t, s.p, s.v, p.phases[i].a, p.phases[i].jerk};
    t += p.phases[i].duration;
  }
}

/// Joint j's profile of segment k at the synchronized duration T_k (segment 0: T_0 − o_j); false if the family
/// cannot build it.
bool Generator::profile(std::size_t j, std::size_t k) {
  const JerkSegment& seg = family(j, k);
  const double want = k == 0 ? T_[0] - offset_[j] : T_[k];
  ProfileStatus st = ProfileStatus::Ok;
  Profile& p = profiles_[j * cap_ + k];
  p = want <= seg.min_duration() ? seg.fastest() : seg.with_duration(want, &st);  // the slowest joint: its fastest
  if (st != ProfileStatus::Ok) {  // the synchronized duration minus the offset rounded out of an interval
    st = ProfileStatus::Ok;
    p = seg.with_duration(seg.next_admitted(want), &st);
  }
  return st == ProfileStatus::Ok;
}

/// The plan's pieces from the pre-trajectories and every segment's profile of its synchronized duration. A family
/// that admits a duration but cannot build it (its intervals' ends are rounded) moves the segment's duration on to
/// the next one every joint admits, in steps growing from 1e-9 relative.
bool Generator::build() {
  const std::size_t nj = joints();
  for (std::size_t k = 0; k < n_; ++k) {
    bool built = false;
    for (int attempt = 0; attempt < 12 && !built && std::isfinite(T_[k]); ++attempt) {
      built = true;
      for (std::size_t j = 0; j < nj && built; ++j) built = profile(j, k);
      if (!built) T_[k] = sync(k, nj, nullptr, T_[k] * (1 + 1e-9 * std::ldexp(1.0, 2 * attempt)));
    }
    if (!built) return false;
  }
  duration_ = 0;
  for (std::size_t k = 0; k < n_; ++k) duration_ += T_[k];
  for (std::size_t j = 0; j < nj; ++j) {
    count_[j] = 0;
    append(j, brake_[j], 0);
    append(j, stop_[j], brake_[j].duration());
    double t = offset_[j];
    for (std::size_t k = 0; k < n_; ++k) {
      append(j, profiles_[j * cap_ + k], t);
      t = k == 0 ? T_[0] : t + T_[k];
    }
    final_[j] = state(j, n_);
  }
  return true;
}

void Generator::replan(std::span<const double> q, std::span<const double> v, std::span<const double> a) {
  const std::size_t nj = joints();
  report_ = {};
  relaxed_ = false;
  evaluations_ = 0;
  double total = kInf;
  for (int attempt = 0; attempt < 3 && !std::isfinite(total); ++attempt) {
    // attempt 1: the end state relaxed to rest; attempt 2: every joint stops first (the stop baseline from rest)
    relaxed_ = attempt >= 1;
    for (std::size_t j = 0; j < nj; ++j) {
      prefix(j, {q[j], v[j], a[j]});
      if (attempt == 2 && stop_[j].count == 0) {
        segments_[j * cap_].reset();
        stop_[j] = stop(brake_[j].end(), limits_[j]);
        start_[j] = {stop_[j].end().p, 0, 0};
        offset_[j] = brake_[j].duration() + stop_[j].duration();
      }
    }
    passes();
    total = evaluate_all(attempt == 0);
  }
  if (std::isfinite(total)) {
    total = warm_guess(first_guess(total));
    search(report_.warm_started);
  }
  if (std::isfinite(total) && !build()) {  // the searched states could not be built: the stop baseline's
    std::fill(xv_.begin(), xv_.end(), 0.0);
    std::fill(xa_.begin(), xa_.end(), 0.0);
    total = evaluate_all();
    report_.rebuilt = true;
  }
  const bool planned = std::isfinite(total) && !(report_.rebuilt && !build());
  if (planned) {
    remember();
  } else {  // not expected: brake and stop
    warm_n_ = 0;
    duration_ = 0;
    for (std::size_t j = 0; j < nj; ++j) {
      count_[j] = 0;
      const Profile halt = stop(brake_[j].end(), limits_[j]);
      append(j, brake_[j], 0);
      append(j, halt, brake_[j].duration());
      duration_ = std::max(duration_, brake_[j].duration() + halt.duration());
      final_[j] = {halt.end().p, 0, 0};
    }
  }
  for (std::size_t j = 0; j < nj; ++j) {
    for (std::size_t k = 0; k < n_; ++k)
      report_.cut_short += segments_[j * cap_ + k] && segments_[j * cap_ + k]->cut_short() != 0;
    report_.braked += brake_[j].count > 0;
    report_.stopped += stop_[j].count > 0;
    report_.brake = std::max(report_.brake, brake_[j].duration());
  }
  report_.duration = duration_;
  report_.evaluations = evaluations_;
  report_.end_state_relaxed = relaxed_;
  t_ = 0;
}

// ---- the plan --------------------------------------------------------------------------------------------------

void Generator::at(double t, JointState& out) const {
  const std::size_t nj = joints(), stride = kPrefixPieces + kSegmentPieces * cap_;
  for (std::size_t j = 0; j < nj; ++j) {
    const Piece* base = &pieces_[j * stride];
    const std::size_t n = count_[j];
    if (t >= duration_ || n == 0) {  // after the end: the end state's motion at zero jerk
      const double h = std::max(0.0, t - duration_);
      const auto& e = final_[j];
      out.q[j] = e.p + e.v * h + e.a * h * h / 2;
      out.v[j] = e.v + e.a * h;
      out.a[j] = e.a;
      continue;
    }
    const Piece* it = std::upper_bound(base, base + n, t, [](double x, const Piece& pc) { return x < pc.t0; });
    const Piece& pc = it == base ? base[0] : *(it - 1);
    const double h = std::max(0.0, t - pc.t0);
    out.q[j] = pc.p + pc.v * h + pc.a * h * h / 2 + pc.jerk * h * h * h / 6;
    out.v[j] = pc.v + pc.a * h + pc.jerk * h * h / 2;
    out.a[j] = pc.a + pc.jerk * h;
  }
}

trajectory::Trajectory Generator::trajectory() const {
  const std::size_t nj = joints(), stride = kPrefixPieces + kSegmentPieces * cap_;
  std::vector<trajectory::JointTrack> tracks(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    const Piece* base = &pieces_[j * stride];
    for (std::size_t i = 0; i < count_[j]; ++i) {
      const double end = i + 1 < count_[j] ? base[i + 1].t0 : duration_;
      if (!(end > base[i].t0)) continue;
      trajectory::Segment seg;
      seg.duration = end - base[i].t0;
      seg.c = {base[i].p, base[i].v, base[i].a / 2, base[i].jerk / 6, 0, 0};
      tracks[j].segments.push_back(seg);
    }
    if (tracks[j].segments.empty()) {
      trajectory::Segment hold;
      hold.c[0] = final_[j].p;
      hold.duration = std::max(duration_, options_.period);
      tracks[j].segments.push_back(hold);
    }
  }
  return trajectory::Trajectory(std::move(tracks));
}

}  // namespace armtraj::online
