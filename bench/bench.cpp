// armtraj_bench — Google Benchmark programs for the hot paths and the issue targets.
// Run: make bench   (or build/release/bench/armtraj_bench --benchmark_repetitions=5)
#include <cmath>
#include <numbers>
#include <random>

#include <benchmark/benchmark.h>

#include "armtraj/cell/clearance.hpp"
#include "armtraj/io/cell_file.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/io/urdf_file.hpp"
#include "armtraj/online/generator.hpp"
#include "armtraj/optim/certify.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/plan/velocity_bound.hpp"
#include "armtraj/robot/dynamics.hpp"
#include "armtraj/robot/inverse_kinematics.hpp"
#include "armtraj/scheme/scheme.hpp"
#include "armtraj/scheme/smooth.hpp"
#include "armtraj/scheme/topp.hpp"
#include "armtraj/trajectory/jerk_profile.hpp"
#include "armtraj/trajectory/polynomial.hpp"

using namespace armtraj;

namespace {
const plan::Task& paper() {
  static const plan::Task t = plan::paper_task();
  return t;
}
trajectory::TimeObjective joint_objective(std::size_t j) {
  return plan::time_objective(paper(), {j}, paper().limits);
}
trajectory::TimeObjective sync_objective() {
  return plan::time_objective(paper(), {}, paper().limits);
}
/// 1024 duration triples around joint j's certified optimum, scaled by U(lo, hi) per entry, keeping
/// only feasible ones when asked.
std::vector<double> durations_near_optimum(const trajectory::TimeObjective& obj, std::uint64_t seed, double lo,
                                           double hi, bool feasible_only) {
  const auto box = optim::default_duration_box(obj);
  const auto c = optim::certify_optimum(obj, box.lower, box.upper);
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> T;
  while (T.size() < 3 * 1024) {
    const double t[3] = {c.x[0] * u(g), c.x[1] * u(g), c.x[2] * u(g)};
    if (!feasible_only || obj.feasible(t)) T.insert(T.end(), t, t + 3);
  }
  return T;
}
}  // namespace

/// One objective evaluation for one joint: build the 3-5-3 from (t1, t2, t3) and check every limit
/// exactly. Durations drawn within ±20 % of the joint's optimum (the region an optimizer spends its
/// time in), cycling through 1024 precomputed triples.
static void BM_Objective353(benchmark::State& st) {
  const auto obj = joint_objective(static_cast<std::size_t>(st.range(0)));
  const auto T = durations_near_optimum(obj, 1, 0.8, 1.2, false);
  std::size_t i = 0, feasible = 0;
  for (auto _ : st) {
    const double f = obj(&T[3 * (i++ & 1023)]);
    feasible += std::isfinite(f);
    benchmark::DoNotOptimize(f);
  }
  st.counters["feasible_fraction"] = static_cast<double>(feasible) / static_cast<double>(st.iterations());
}
BENCHMARK(BM_Objective353)->DenseRange(0, 5);

/// The same at feasible points only: every check runs to the end (no early exit).
static void BM_Objective353Feasible(benchmark::State& st) {
  const auto obj = joint_objective(static_cast<std::size_t>(st.range(0)));
  const auto T = durations_near_optimum(obj, 2, 1.0, 1.3, true);
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(obj(&T[3 * (i++ & 1023)]));
}
BENCHMARK(BM_Objective353Feasible)->DenseRange(0, 5);

static void BM_Extrema(benchmark::State& st) {
  const auto s = trajectory::quintic(0.1, 1.3, 0.4, -0.2, 1.0, 0.5, 1.7);
  for (auto _ : st) benchmark::DoNotOptimize(trajectory::extrema(s));
}
BENCHMARK(BM_Extrema);

static void BM_GKSO_Joint(benchmark::State& st) {
  const auto obj = joint_objective(static_cast<std::size_t>(st.range(0)));
  const auto box = optim::default_duration_box(obj);
  optim::TimeProblem p(obj, box.lower, box.upper);
  optim::Settings s;
  auto gk = optim::make_optimizer("gkso", s);
  for (auto _ : st) benchmark::DoNotOptimize(gk->run(p));
  st.SetLabel("population 50 x 50 iterations");
}
BENCHMARK(BM_GKSO_Joint)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

static void BM_AllJointsAllOptimizers(benchmark::State& st) {
  std::vector<optim::TimeProblem> problems;
  for (std::size_t j = 0; j < 6; ++j) {
    const auto obj = joint_objective(j);
    const auto box = optim::default_duration_box(obj);
    problems.emplace_back(obj, box.lower, box.upper);
  }
  optim::Settings s;
  for (auto _ : st)
    for (const auto& name : optim::optimizer_names())
      for (const auto& p : problems) benchmark::DoNotOptimize(optim::make_optimizer(name, s)->run(p));
  st.SetLabel("6 joints x {gkso, pso, ipso}, 50 x 50");
}
BENCHMARK(BM_AllJointsAllOptimizers)->Unit(benchmark::kMillisecond);

static void BM_CertifyJoint(benchmark::State& st) {
  const auto obj = joint_objective(static_cast<std::size_t>(st.range(0)));
  const auto box = optim::default_duration_box(obj);
  for (auto _ : st) benchmark::DoNotOptimize(optim::certify_optimum(obj, box.lower, box.upper));
  st.SetLabel("tolerance 1e-6 s");
}
BENCHMARK(BM_CertifyJoint)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

static void BM_CertifySynchronized(benchmark::State& st) {
  const auto obj = sync_objective();
  const auto box = optim::default_duration_box(obj);
  for (auto _ : st) benchmark::DoNotOptimize(optim::certify_optimum(obj, box.lower, box.upper));
  st.SetLabel("6 joints, tolerance 1e-6 s");
}
BENCHMARK(BM_CertifySynchronized)->Unit(benchmark::kMillisecond);

/// The paper task with n waypoints × 6 joints drawn uniformly in 80 % of the ranges (seed 5), its limits kept.
static plan::Task paper_with_waypoints(std::int64_t n) {
  auto t = paper();
  std::mt19937_64 g(5);
  t.waypoints.clear();
  for (std::int64_t k = 0; k < n; ++k) {
    std::vector<double> w;
    for (const auto& j : t.robot.joints)
      w.push_back(std::uniform_real_distribution<double>(0.8 * j.lower, 0.8 * j.upper)(g));
    t.waypoints.push_back(w);
  }
  return t;
}

/// Plans task t with the smooth scheme (search options o) in every iteration; the cycle as a counter.
static void run_smooth(benchmark::State& st, const plan::Task& t, const scheme::SmoothOptions& o = {}) {
  const scheme::Smooth s(plan::scheme_input(t, {}, plan::effective_limits(t)), o);
  double cycle = 0;
  for (auto _ : st) {
    const auto r = s.solve({t.settings, t.certify_tolerance});
    cycle = r.trajectory.duration();
    benchmark::DoNotOptimize(r);
  }
  st.counters["cycle_s"] = cycle;
}

/// The smooth scheme on the paper task (jerk ≤ 20 rad/s³): the issue target for planning time. Argument 1: wind-up
/// allowed (task key wind_up: allow); 2: wind-up allowed with every joint's range ±2π rad (as a UR arm's), out of
/// every free family's reach (docs/method.md §19.4); 3: wind-up allowed without scattered starts (wind_up_starts: 0,
/// the fastest setting); 4: as 3 without the final polish (SmoothOptions::polish_level past `levels`, C++ only); 5: as
/// 1 with every scattered start descended in full (SmoothOptions::start_checkpoint 0, C++ only); 6: as 1 on the calling
/// thread alone (SmoothOptions::threads 1; the others run the wind-up searches on one thread per core). Wall time.
static void BM_SmoothPaperTask(benchmark::State& st) {
  auto t = paper();
  t.method = "smooth";
  t.allow_wind_up = st.range(0) >= 1;
  if (st.range(0) >= 3) t.wind_up_starts = 0;
  if (st.range(0) == 2)
    for (std::size_t j = 0; j < t.limits.size(); ++j) {
      t.limits[j].lower = t.robot.joints[j].lower = -2 * std::numbers::pi;
      t.limits[j].upper = t.robot.joints[j].upper = 2 * std::numbers::pi;
    }
  scheme::SmoothOptions o;
  if (st.range(0) == 4) o.polish_level = o.levels + 1;
  if (st.range(0) == 5) {
    t.wind_up_starts = plan::kDefaultWindUpStarts;
    o.start_checkpoint = 0;
  }
  if (st.range(0) == 6) {
    t.wind_up_starts = plan::kDefaultWindUpStarts;
    o.threads = 1;
  }
  run_smooth(st, t, o);
}
BENCHMARK(BM_SmoothPaperTask)->DenseRange(0, 6)->UseRealTime()->Unit(benchmark::kMillisecond);

/// The smooth scheme on the paper task with wind-up allowed and N slots of the search's segment cache (0: every family
/// built anew; the default is 512, docs/method.md §12.4): the same cycle at every N, the time the reuse saves.
static void BM_SmoothSegmentCache(benchmark::State& st) {
  auto t = paper();
  t.method = "smooth";
  t.allow_wind_up = true;
  scheme::SmoothOptions options;
  options.segment_cache = static_cast<std::size_t>(st.range(0));
  run_smooth(st, t, options);
}
BENCHMARK(BM_SmoothSegmentCache)
    ->Arg(0)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Arg(1024)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

/// The smooth scheme on N waypoints × 6 joints of the paper arm (waypoints uniform in 80 % of the ranges, seed 5,
/// the paper task's limits): cost growth in N.
static void BM_SmoothWaypoints(benchmark::State& st) {
  auto t = paper_with_waypoints(st.range(0));
  t.method = "smooth";
  run_smooth(st, t);
}
BENCHMARK(BM_SmoothWaypoints)->Arg(4)->Arg(12)->Arg(50)->Unit(benchmark::kMillisecond);

/// The jerk-aware lower bound with wind-up allowed (per joint, shared arrival times, shared waypoint velocities on
/// 512 cells per joint, docs/method.md §11.1) on N waypoints × 6 joints of the paper arm (N = 4: the paper task).
static void BM_JerkAwareBound(benchmark::State& st) {
  auto t = st.range(0) == 4 ? paper() : paper_with_waypoints(st.range(0));
  t.method = "smooth";
  t.allow_wind_up = true;
  double cycle = 0;
  for (auto _ : st) {
    cycle = plan::jerk_aware_lower_bound(t).cycle;
    benchmark::DoNotOptimize(cycle);
  }
  st.counters["bound_s"] = cycle;
}
BENCHMARK(BM_JerkAwareBound)->Arg(4)->Arg(12)->Unit(benchmark::kMillisecond);

/// The waypoint-velocity bound alone on the paper task (wind-up allowed) with N velocity cells per joint: its cost
/// and, as a counter, its value — fewer cells only weaken it (docs/method.md §11.1).
static void BM_WaypointVelocityBound(benchmark::State& st) {
  auto t = paper();
  t.method = "smooth";
  t.allow_wind_up = true;
  const auto limits = plan::effective_limits(t);
  double bound = 0;
  for (auto _ : st) {
    bound = plan::waypoint_velocity_bound(t, limits, static_cast<int>(st.range(0)));
    benchmark::DoNotOptimize(bound);
  }
  st.counters["bound_s"] = bound;
}
BENCHMARK(BM_WaypointVelocityBound)->Arg(64)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

/// The core solver: one segment's family (minimal duration and duration intervals) for 256 random state pairs of
/// the paper task's limits (ends within ±1 rad); argument 1 = monotone mode, 0 = free with the position range
/// ±3 rad, 2 = free with ±10 rad, 3 = free with ±1.5 rad. The members' reach (docs/method.md §19.4) is 1.16 rad:
/// ranges 0 and 2 are out of it (evaluated as without a range; 0 was within the first, looser reach of 3.15 rad),
/// range 3 is within it (the full grid with the members' positions checked).
static void BM_JerkSegment(benchmark::State& st) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  const bool monotone = st.range(0) == 1;
  trajectory::JointLimits L;
  L.max_velocity = 1.5;
  L.max_acceleration = 2;
  L.max_jerk = 20;
  const double range = st.range(0) == 2 ? 10.0 : (st.range(0) == 3 ? 1.5 : 3.0);
  L.lower = -range;
  L.upper = range;
  std::vector<std::array<trajectory::KinState, 2>> cases;
  for (int i = 0; i < 256; ++i) {
    const double D = 2 * u(g) - 1, s = D < 0 ? -1 : 1;
    cases.push_back({trajectory::KinState{0, monotone ? s * u(g) : 2 * u(g) - 1, 2 * u(g) - 1},
                     trajectory::KinState{D, monotone ? s * u(g) : 2 * u(g) - 1, 2 * u(g) - 1}});
  }
  for (auto _ : st)
    for (const auto& c : cases)
      benchmark::DoNotOptimize(trajectory::JerkSegment(c[0], c[1], L, monotone).min_duration());
  st.SetItemsProcessed(st.iterations() * 256);
}
BENCHMARK(BM_JerkSegment)->Arg(1)->Arg(0)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

/// Every registered scheme: the planner end to end on the paper task (synchronized; no baseline, no
/// certificate, GKSO 50 × 50 where the scheme is searched by optimizers). Registered from the scheme registry.
static void BM_PlanScheme(benchmark::State& st, const std::string& name) {
  auto t = paper();
  t.method = name;
  t.optimizers = {"gkso"};
  t.baseline_durations.clear();
  t.certify = false;
  double cycle = 0;
  for (auto _ : st) {
    const auto out = plan::run_plan(t);
    cycle = out.results.front().total_time;
    benchmark::DoNotOptimize(out);
  }
  st.counters["cycle_s"] = cycle;
}

/// One objective evaluation of every scheme searched by optimizers (synchronized paper task), at 1024
/// points drawn in the scheme's search box.
static void BM_SchemeObjective(benchmark::State& st, const std::string& name) {
  auto t = paper();
  t.method = name;
  const auto s = scheme::find_scheme(name)->make(plan::scheme_input(t, {}, plan::effective_limits(t)));
  const auto& p = *s->problem();
  std::mt19937_64 g(3);
  std::vector<double> X;
  for (std::size_t i = 0; i < 1024; ++i)
    for (std::size_t d = 0; d < p.dimension(); ++d)
      X.push_back(std::uniform_real_distribution<double>(p.lower()[d], std::min(p.upper()[d], 3 * p.lower()[d]))(g));
  std::size_t i = 0;
  double f = 0;
  for (auto _ : st) {
    p.evaluate(&X[p.dimension() * (i++ & 1023)], 1, &f);
    benchmark::DoNotOptimize(f);
  }
}

[[maybe_unused]] static const bool kSchemeBenchmarks = [] {
  for (const auto& e : scheme::schemes()) {
    benchmark::RegisterBenchmark(("BM_PlanScheme/" + e.name).c_str(), BM_PlanScheme, e.name)
        ->Unit(benchmark::kMillisecond);
    if (!e.own_solver)
      benchmark::RegisterBenchmark(("BM_SchemeObjective/" + e.name).c_str(), BM_SchemeObjective, e.name);
  }
  return true;
}();

namespace {
/// 0: the paper arm (DH), 1: the UR5e URDF, 2: the IRB 120 URDF (examples/robots/).
robot::Robot bench_arm(std::int64_t which) {
  if (which == 0) return robot::paper_robot();
  return io::load_robot(std::string(ARMTRAJ_SOURCE_DIR) +
                        (which == 1 ? "/examples/robots/ur5e.urdf" : "/examples/robots/irb120.urdf"));
}
}  // namespace

static void BM_ForwardKinematics(benchmark::State& st) {
  robot::Kinematics kin(bench_arm(st.range(0)));
  robot::JointVector q(6);
  q << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  for (auto _ : st) benchmark::DoNotOptimize(kin.forward(q));
}
BENCHMARK(BM_ForwardKinematics)->DenseRange(0, 2);

static void BM_Jacobian(benchmark::State& st) {
  robot::Kinematics kin(bench_arm(st.range(0)));
  robot::JointVector q(6);
  q << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  for (auto _ : st) benchmark::DoNotOptimize(kin.jacobian(q));
}
BENCHMARK(BM_Jacobian)->DenseRange(0, 1);

/// τ(q, q̇, q̈) by recursive Newton–Euler, 6 joints (0 the paper arm, 1 the UR5e): target ≤ 1 µs.
static void BM_InverseDynamics(benchmark::State& st) {
  const robot::Kinematics kin(bench_arm(st.range(0)));
  const robot::Dynamics dyn(kin);
  const double q[6] = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6}, qd[6] = {0.5, -0.4, 0.3, 0.2, -0.1, 0.6},
               qdd[6] = {1.0, -0.8, 0.6, -0.4, 0.2, 0.1};
  double tau[6];
  for (auto _ : st) {
    dyn.inverse_dynamics(q, qd, qdd, tau);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_InverseDynamics)->DenseRange(0, 1)->Unit(benchmark::kNanosecond);

/// M(q) by composite rigid bodies, 6 joints: target ≤ 2 µs.
static void BM_MassMatrix(benchmark::State& st) {
  const robot::Kinematics kin(bench_arm(st.range(0)));
  const robot::Dynamics dyn(kin);
  const double q[6] = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6};
  Eigen::MatrixXd M(6, 6);
  for (auto _ : st) {
    dyn.mass_matrix(q, M);
    benchmark::DoNotOptimize(M.data());
  }
}
BENCHMARK(BM_MassMatrix)->DenseRange(0, 1)->Unit(benchmark::kNanosecond);

/// The interval enclosure of τ over a box of states (the torque certificate's step), 6 joints.
static void BM_TorqueBounds(benchmark::State& st) {
  const robot::Kinematics kin(bench_arm(1));
  const robot::Dynamics dyn(kin);
  double lo[6], hi[6], dlo[6], dhi[6], alo[6], ahi[6], tlo[6], thi[6];
  for (int i = 0; i < 6; ++i) {
    lo[i] = 0.1 * i - 1e-3, hi[i] = 0.1 * i + 1e-3, dlo[i] = 0.2 - 1e-3, dhi[i] = 0.2 + 1e-3;
    alo[i] = -0.5 - 1e-2, ahi[i] = -0.5 + 1e-2;
  }
  for (auto _ : st) {
    dyn.torque_bounds({lo, hi}, {dlo, dhi}, {alo, ahi}, tlo, thi);
    benchmark::DoNotOptimize(thi);
  }
}
BENCHMARK(BM_TorqueBounds)->Unit(benchmark::kNanosecond);

/// The torque certificate of the smooth result of the paper task (3.60 s, paper arm with its assumed masses).
static void BM_CertifyTorque(benchmark::State& st) {
  auto t = paper();
  t.method = "smooth";
  t.optimizers.clear();
  const auto out = plan::run_plan(t);
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics dyn(kin, t.gravity, t.payload);
  const std::vector<plan::TorquePhase> phases{{0.0, &dyn}};
  const auto limits = t.torque_limit();
  std::size_t boxes = 0;
  for (auto _ : st) {
    const auto rep = plan::certify_torque(phases, out.results.front().trajectory, limits);
    boxes = rep.boxes;
    benchmark::DoNotOptimize(rep.joints.data());
  }
  st.counters["boxes"] = static_cast<double>(boxes);
}
BENCHMARK(BM_CertifyTorque)->Unit(benchmark::kMillisecond);

/// The topp method's grid solution on the paper path with 1,000 stages (range(0) = 1: with the torque limits of the
/// paper arm and a 2.5-kg payload): the path, its torque coefficients (three recursions per grid point), the backward
/// reachability pass and the forward pass. BM_ToppSolve adds the quintics, the exact checks and the torque
/// certificate of the result (everything plan_own does).
scheme::Input topp_input(const plan::Task& t, const robot::Dynamics* dyn) {
  auto in = plan::scheme_input(t, {}, plan::effective_limits(t));
  if (dyn) in.model.dynamics = dyn, in.model.torque_limits = t.torque_limit();
  return in;
}
plan::Task topp_task() {
  auto t = paper();
  t.payload.mass = 2.5;
  t.payload.inertia = robot::cylinder_inertia(2.5, 0.04, 0.1, Eigen::Vector3d::UnitZ());
  return t;
}
static void BM_Topp(benchmark::State& st) {
  const auto t = topp_task();
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics dyn(kin, t.gravity, t.payload);
  const auto in = topp_input(t, st.range(0) ? &dyn : nullptr);
  double cycle = 0;
  for (auto _ : st) {
    const scheme::Topp topp(in);
    cycle = topp.profile().duration;
    benchmark::DoNotOptimize(cycle);
  }
  st.counters["cycle_s"] = cycle;
}
BENCHMARK(BM_Topp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_ToppSolve(benchmark::State& st) {
  const auto t = topp_task();
  const robot::Kinematics kin(t.robot);
  const robot::Dynamics dyn(kin, t.gravity, t.payload);
  auto in = topp_input(t, &dyn);
  const std::vector<plan::TorquePhase> phases{{0.0, &dyn}};
  in.model.violations = [&](const trajectory::Trajectory& traj, const std::vector<double>&) {
    return plan::certify_torque(phases, traj, in.model.torque_limits).spans;
  };
  double cycle = 0;
  for (auto _ : st) {
    cycle = scheme::Topp(in).solve({}).trajectory.duration();
    benchmark::DoNotOptimize(cycle);
  }
  st.counters["cycle_s"] = cycle;
}
BENCHMARK(BM_ToppSolve)->Unit(benchmark::kMillisecond);

/// Every solution of one UR5e pose by the multi-start numeric solver (default options: ≤ 97 starts, patience 48).
static void BM_NumericIK(benchmark::State& st) {
  robot::Kinematics kin(bench_arm(1));
  robot::JointVector q(6);
  q << 0.1, -1.2, 1.3, -1.4, -1.5, 0.6;
  const auto T = kin.forward(q);
  std::size_t found = 0;
  for (auto _ : st) {
    const auto s = robot::numeric_ik(kin, T, robot::JointVector::Zero(6));
    found = s.size();
    benchmark::DoNotOptimize(s);
  }
  st.counters["solutions"] = static_cast<double>(found);
}
BENCHMARK(BM_NumericIK)->Unit(benchmark::kMillisecond);

static void BM_AnalyticIK(benchmark::State& st) {
  robot::Kinematics kin(robot::paper_robot());
  robot::JointVector q(6);
  q << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  const auto T = kin.forward(q);
  for (auto _ : st) benchmark::DoNotOptimize(robot::analytic_ik(kin, T));
}
BENCHMARK(BM_AnalyticIK)->Unit(benchmark::kMicrosecond);

// URDF import of a chain of N revolute joints (parse, outline checks, urdfdom, chain): linear in N since the loop
// check walks each link once (robustness class 8: 20,000 joints took 55 s before). Compare the ratio of N = 20,000
// to N = 2,000 (≈ 10 when linear).
static void BM_UrdfLongChain(benchmark::State& st) {
  const auto n = static_cast<int>(st.range(0));
  std::string xml = "<robot name=\"r\"><link name=\"l0\"/>";
  for (int i = 0; i < n; ++i)
    xml += "<link name=\"l" + std::to_string(i + 1) + "\"/><joint name=\"j" + std::to_string(i + 1) +
           "\" type=\"revolute\"><parent link=\"l" + std::to_string(i) + "\"/><child link=\"l" + std::to_string(i + 1) +
           "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>";
  xml += "</robot>";
  for (auto _ : st) benchmark::DoNotOptimize(io::load_urdf_text(xml, "chain.urdf"));
}
BENCHMARK(BM_UrdfLongChain)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);

// The whole-trajectory clearance certificate against the foundry cell plus self-collision (arg 0: the paper task with
// the smooth method, arg 1: the UR5e pick-and-place of examples/ur5e_cell_task.yaml). Model and trajectory built once.
static void BM_Clearance(benchmark::State& st) {
  const std::string src = ARMTRAJ_SOURCE_DIR;
  plan::Task task = st.range(0) == 0 ? plan::paper_task() : io::load_task(src + "/examples/ur5e_cell_task.yaml");
  task.method = "smooth";
  task.baseline_durations.clear();
  task.cell = io::load_cell(src + "/examples/cells/foundry.yaml", task.robot);
  const auto out = plan::run_plan(task);
  const cell::CollisionModel model(out.task.robot, *out.task.cell, 1);
  cell::ClearanceOptions o;
  o.clearance = out.task.clearance;
  cell::ClearanceReport r;
  for (auto _ : st) {
    r = cell::certify_clearance(model, out.results.front().trajectory, o);
    benchmark::DoNotOptimize(r);
  }
  st.counters["pairs"] = static_cast<double>(r.pairs);
  st.counters["fcl_queries"] = static_cast<double>(r.queries);
  st.counters["free"] = r.free() ? 1 : 0;
}
BENCHMARK(BM_Clearance)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One FCL distance query per shape pair (arg: 0 sphere-sphere, 1 capsule-capsule, 2 box-capsule, 3 box-box), posed
// apart.
static void BM_Distance(benchmark::State& st) {
  using namespace geometry;
  const Shape shapes[4][2] = {{sphere(0.05), sphere(0.05)},
                              {capsule(0.05, 0.3), capsule(0.04, 0.2)},
                              {box(0.3, 0.2, 0.1), capsule(0.04, 0.2)},
                              {box(0.3, 0.2, 0.1), box(0.1, 0.1, 0.4)}};
  const Collider a(shapes[st.range(0)][0]), b(shapes[st.range(0)][1]);
  Pose Ta = Pose::Identity(), Tb = Pose::Identity();
  Tb.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  double x = 0.6, sum = 0;
  for (auto _ : st) {
    Tb.translation() = Eigen::Vector3d(x, 0.1, 0.05);
    x = x > 0.7 ? 0.6 : x + 1e-6;
    sum += distance(a, Ta, b, Tb);
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_Distance)->DenseRange(0, 3)->Unit(benchmark::kNanosecond);

// One 0.3-m LIN move of the UR5e (straight down, gripper vertical, 0.25 m/s): following the line, timing, the
// quintic joint trajectory and its exact limit check (arg 1: and its certificate of the line).
static void BM_LinMove(benchmark::State& st) {
  const auto robot = io::load_robot(std::string(ARMTRAJ_SOURCE_DIR) + "/examples/robots/ur5e.urdf");
  const robot::Kinematics kin(robot);
  const std::vector<double> q0 = {0.5688, -1.6865, 1.776, -1.6603, -1.5708, 0.5688};
  const auto from = kin.forward(Eigen::Map<const Eigen::VectorXd>(q0.data(), 6));
  auto to = from;
  to.translation().z() -= 0.3;
  const auto L =
      plan::joint_limits(robot, std::vector<double>(6, 3.14), std::vector<double>(6, 2.5), std::vector<double>(6, 25));
  plan::LinMove m;
  for (auto _ : st) {
    m = plan::plan_lin(kin, q0, to, L, {}, "bench");
    if (st.range(0) == 1) benchmark::DoNotOptimize(plan::lin_deviation(kin, m.trajectory, from, to, 2.5e-7, 1.25e-3));
    benchmark::DoNotOptimize(m);
  }
  st.counters["duration_s"] = m.trajectory.duration();
  st.counters["knots"] = static_cast<double>(m.knots);
}
BENCHMARK(BM_LinMove)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The whole example program examples/ur5e_pick_place.yaml (4 LIN moves, 2 dwells, 2 fly-by zones): run_plan with its
// certificate and the comparison without zones (arg 0), or a program of the paper task with zones (arg 1).
static void BM_Program(benchmark::State& st) {
  const std::string src = ARMTRAJ_SOURCE_DIR;
  const auto task =
      io::load_task(src + (st.range(0) == 0 ? "/examples/ur5e_pick_place.yaml" : "/examples/paper_task_zones.yaml"));
  plan::PlanOutput out;
  for (auto _ : st) {
    out = plan::run_plan(task);
    benchmark::DoNotOptimize(out);
  }
  st.counters["cycle_s"] = out.results.empty() ? 0.0 : out.results.front().total_time;
}
BENCHMARK(BM_Program)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// The online generator (online/generator.hpp): one state-to-state re-plan of 6 joints (a moving start, one
/// target, synchronized) and the first setpoint; 64 random cases of the paper arm's limits, one per iteration.
static std::vector<trajectory::JointLimits> online_limits() {
  std::vector<trajectory::JointLimits> L(6);
  const double V[6] = {2.0, 1.5, 2.5, 3.0, 3.0, 4.0};
  for (std::size_t j = 0; j < 6; ++j) {
    L[j].max_velocity = V[j];
    L[j].max_acceleration = 2 * V[j];
    L[j].max_jerk = 20 * V[j];
  }
  return L;
}

static void run_online(benchmark::State& st, std::size_t rows, bool toward = false) {
  const auto L = online_limits();
  online::GeneratorOptions opt;
  opt.max_waypoints = std::max<std::size_t>(rows, 1);
  online::Generator g(L, opt);
  std::mt19937_64 gen(21);
  std::uniform_real_distribution<double> u(-1, 1);
  struct Case {
    online::JointState s;
    std::vector<double> w;
  };
  std::vector<Case> cases(64);
  for (auto& c : cases) {
    c.s = g.make_state();
    for (std::size_t j = 0; j < 6; ++j) {
      c.s.q[j] = u(gen);
      c.s.v[j] = 0.5 * L[j].max_velocity * u(gen);
      c.s.a[j] = 0.5 * L[j].max_acceleration * u(gen);
    }
    c.w.resize(rows * 6);
    for (auto& x : c.w) x = 2 * u(gen);
    if (toward)  // every joint already moving towards its (first) target: no stop before the motion
      for (std::size_t j = 0; j < 6; ++j) c.s.v[j] = std::copysign(c.s.v[j], c.w[j] - c.s.q[j]);
  }
  auto out = g.make_state();
  std::size_t i = 0;
  for (auto _ : st) {  // one re-plan per iteration, cycling through the cases
    const auto& c = cases[i++ % cases.size()];
    g.set_target(c.w);
    benchmark::DoNotOptimize(g.update(c.s, out));
  }
  double planned = 0;  // the cases' mean planned duration [s]: what the search's budget buys
  for (const auto& c : cases) {
    g.set_target(c.w);
    (void)g.update(c.s, out);
    planned += g.duration() / static_cast<double>(cases.size());
  }
  st.counters["plan_s"] = planned;
}

static void BM_OnlineStateToState(benchmark::State& st) {
  run_online(st, 1);
}
BENCHMARK(BM_OnlineStateToState)->Unit(benchmark::kMicrosecond);

/// The same with every joint's start velocity towards its target (no joint stops first: six general families).
static void BM_OnlineStateToStateToward(benchmark::State& st) {
  run_online(st, 1, true);
}
BENCHMARK(BM_OnlineStateToStateToward)->Unit(benchmark::kMicrosecond);

/// A re-plan through `rows` remaining waypoints (no wind-up) from a moving start, with the default search budget.
static void BM_OnlineReplan(benchmark::State& st) {
  run_online(st, static_cast<std::size_t>(st.range(0)));
}
BENCHMARK(BM_OnlineReplan)->Arg(4)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
