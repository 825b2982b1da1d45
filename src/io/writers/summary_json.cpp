// The json output: summary.json, every figure of the plan (the file list last).
#include <cmath>

#include <nlohmann/json.hpp>

#include "armtraj/scheme/scheme.hpp"
#include "armtraj/version.hpp"
#include "io/writers/writers.hpp"

namespace armtraj::io {

namespace {
nlohmann::json num(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

std::vector<std::string> joint_names(const plan::Task& t) {
  std::vector<std::string> n;
  for (const auto& j : t.robot.joints) n.push_back(j.name);
  return n;
}

/// A result's clearance certificate (cell/clearance.hpp), distances in m, time in s.
nlohmann::json clearance_json(const cell::ClearanceReport& c) {
  return {{"status", util::name_of(c.status)},
          {"collision_free", c.free()},
          {"required_m", c.clearance},
          {"certified_m", num(c.certified)},
          {"min_distance_m", num(c.min_distance)},
          {"between", c.a.empty() ? nlohmann::json(nullptr) : nlohmann::json::array({c.a, c.b})},
          {"time_s", c.time},
          {"pairs", c.pairs},
          {"distance_queries", c.queries},
          {"bound_queries", c.bound_queries}};
}

/// A motion program's certificate (plan/program.hpp): times in s, deviations in rad (joint waypoints) or m.
nlohmann::json program_json(const plan::ProgramReport& p, const plan::Task& t) {
  nlohmann::json w = nlohmann::json::array(), lin = nlohmann::json::array();
  const char* unit = t.cartesian.empty() ? "rad" : "m";
  for (std::size_t k = 0; k < p.waypoints.size(); ++k) {
    const auto& x = p.waypoints[k];
    nlohmann::json e = {{"waypoint", k}, {"time_s", x.time}, {"deviation", x.deviation}, {"zone", x.zone},
                        {"unit", unit},  {"stop", x.stop},   {"dwell_s", x.dwell}};
    if (x.stop) {
      e["rest_speed"] = x.rest_speed;
      e["rest_acceleration"] = x.rest_acceleration;
    }
    w.push_back(e);
  }
  for (const auto& l : p.lin)
    lin.push_back({{"to", l.to},
                   {"start_s", l.start},
                   {"duration_s", l.duration},
                   {"length_m", l.length},
                   {"angle_rad", l.angle},
                   {"lower_bound_s", l.lower_bound},
                   {"deviation_m", l.deviation.position},
                   {"sampled_deviation_m", l.deviation.sampled_position},
                   {"orientation_deviation_rad", l.deviation.orientation},
                   {"peak_tcp_speed_m_s", l.deviation.peak_speed},
                   {"samples", l.deviation.samples}});
  return {{"waypoints", w},
          {"lin", lin},
          {"exact_cycle_s", num(p.exact_cycle)},
          {"within", p.within},
          {"violation", p.violation.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.violation)}};
}

/// A result's torque certificate (plan/torque.hpp): N·m (N for prismatic joints), s.
nlohmann::json torque_json(const plan::TorqueReport& q, const plan::Task& t) {
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t k = 0; k < q.joints.size(); ++k) {
    const auto& x = q.joints[k];
    joints.push_back({{"joint", t.robot.joints[k].name},
                      {"unit", t.robot.joints[k].rotates() ? "N m" : "N"},
                      {"limit", num(x.limit)},
                      {"peak", x.peak},
                      {"peak_time_s", x.peak_time},
                      {"certified_bound", x.bound},
                      {"ratio", std::isfinite(x.limit) ? num(x.bound / x.limit) : nlohmann::json(nullptr)}});
  }
  return {{"joints", joints},
          {"within", q.within},
          {"violation", q.violation.empty() ? nlohmann::json(nullptr) : nlohmann::json(q.violation)},
          {"boxes", q.boxes},
          {"sample_step_s", q.sample_step}};
}

/// One result; `jerk_bound` is the jerk-aware lower bound of the cycle under the effective limits [s].
nlohmann::json result_json(const plan::MethodResult& r, const plan::Task& t, double jerk_bound) {
  nlohmann::json j;
  j["optimizer"] = r.optimizer;
  j["method"] = r.method;
  j["mode"] = plan::to_string(r.mode);
  j["total_time"] = r.total_time;
  j["optimum"] = num(r.optimum);
  j["gap"] = num(r.gap);
  j["optimum_lower_bound"] = num(r.optimum_lower);
  j["optimum_interval"] = {num(r.optimum_lower), num(r.optimum_upper)};
  j["lower_bound"] = r.lower_bound;
  const auto* s = scheme::find_scheme(r.method);
  if (s && s->own_solver && r.optimizer == s->name) j["stop_cycle"] = num(r.reference);
  j["bound_ratio"] = r.lower_bound > 0 ? num(r.total_time / r.lower_bound) : nlohmann::json(nullptr);
  j["jerk_bound_ratio"] = jerk_bound > 0 ? num(r.total_time / jerk_bound) : nlohmann::json(nullptr);
  j["evaluations"] = r.evaluations;
  j["runtime_ms"] = r.runtime_ms;
  j["within_limits"] = r.within_limits;
  j["path_length_m"] = r.path_length_m;
  if (r.clearance) j["clearance"] = clearance_json(*r.clearance);
  if (r.torque) {
    j["torque"] = torque_json(*r.torque, t);
    j["torque"]["slowdown"] = r.torque_slowdown;
  }
  if (r.program) {
    j["program"] = program_json(*r.program, t);
    j["program"]["zone_gain_s"] = num(r.program->exact_cycle - r.total_time);
  }
  j["joints"] = nlohmann::json::array();
  double wind_up = 0;  // the largest over joints
  for (std::size_t k = 0; k < r.joints.size(); ++k) {
    const auto& jr = r.joints[k];
    nlohmann::json x;
    x["joint"] = t.robot.joints[k].name;
    x["segment_times"] = jr.segment_times;
    x["total_time"] = jr.total_time;
    x["optimum"] = num(jr.optimum);
    x["gap"] = num(jr.gap);
    x["optimum_interval"] = {num(jr.optimum_lower), num(jr.optimum_upper)};
    x["peaks"] = {{"velocity", jr.peaks.v_abs},
                  {"acceleration", jr.peaks.a_abs},
                  {"jerk", jr.peaks.j_abs},
                  {"position_min", jr.peaks.q_min},
                  {"position_max", jr.peaks.q_max}};
    x["wind_up"] = jr.wind_up;
    wind_up = std::max(wind_up, jr.wind_up);
    j["joints"].push_back(x);
  }
  j["wind_up"] = wind_up;
  j["convergence"] = r.convergence;
  j["first_iteration_best"] = r.first_iteration_best;
  return j;
}

nlohmann::json summary_json(const plan::PlanOutput& out) {
  const auto& t = out.task;
  nlohmann::json j;
  j["program"] = "armtraj";
  j["version"] = kVersion;
  j["task"] = t.name;
  j["seed"] = t.settings.seed;
  j["mode"] = plan::to_string(t.mode);
  j["method"] = t.method;
  j["settings"] = {{"population", t.settings.population},
                   {"iterations", t.settings.iterations},
                   {"max_evaluations",
                    t.settings.max_evaluations ? nlohmann::json(*t.settings.max_evaluations) : nlohmann::json(nullptr)},
                   {"init", util::name_of(t.settings.init)},
                   {"optimizers", t.optimizers},
                   {"control_period", t.control_period},
                   {"ros_period", t.ros_period > 0 ? nlohmann::json(t.ros_period) : nlohmann::json("knots")},
                   {"search_box", {t.min_duration, t.max_duration}},
                   {"certify_tolerance", t.certify_tolerance}};
  j["robot"] = {{"name", t.robot.name}, {"convention", t.robot.source}, {"joints", joint_names(t)}};
  j["waypoints"] = t.waypoints;
  if (t.has_program()) {
    nlohmann::json prog = nlohmann::json::array();
    for (std::size_t k = 0; k < t.waypoints.size(); ++k) {
      const auto w = t.spec(k);
      prog.push_back({{"move", util::name_of(w.move)}, {"stop", w.stop}, {"dwell_s", w.dwell}, {"zone", w.zone}});
    }
    j["motion_program"] = prog;
    const auto& L = t.tcp_limits;
    j["tcp_limits"] = {{"velocity", L.velocity},
                       {"acceleration", L.acceleration},
                       {"jerk", L.jerk},
                       {"angular_velocity", L.angular_velocity},
                       {"angular_acceleration", L.angular_acceleration},
                       {"angular_jerk", L.angular_jerk}};
  }
  if (const auto* s = scheme::find_scheme(t.method); s && s->no_wind_up)
    j["wind_up"] = t.allow_wind_up ? "allow" : "forbid";
  if (t.checks_torque()) {
    const auto& p = t.payload;
    j["dynamics"] = {
        {"gravity_m_s2", {t.gravity.x(), t.gravity.y(), t.gravity.z()}},
        {"payload",
         {{"mass_kg", p.mass},
          {"com_m", {p.com.x(), p.com.y(), p.com.z()}},
          {"inertia_kg_m2",
           {p.inertia(0, 0), p.inertia(0, 1), p.inertia(0, 2), p.inertia(1, 1), p.inertia(1, 2), p.inertia(2, 2)}}}}};
    nlohmann::json lim = nlohmann::json::array();
    for (const double l : t.torque_limit()) lim.push_back(num(l));
    j["dynamics"]["torque_limits"] = lim;
    j["dynamics"]["torque_policy"] = t.torque_slow_down ? "slow_down" : "report";
    if (t.payload_from > 0) j["dynamics"]["payload"]["from_waypoint"] = t.payload_from;
    if (t.payload_to) j["dynamics"]["payload"]["to_waypoint"] = *t.payload_to;
  }
  if (!t.start_state.empty()) j["start_state"] = t.start_state;  // per joint [velocity, acceleration]
  if (!t.end_state.empty()) j["end_state"] = t.end_state;
  if (!t.cartesian.empty()) {
    nlohmann::json c = nlohmann::json::array();
    // The poses given (task.cartesian also holds the via points avoid inserted, at the same indices as waypoints).
    for (std::size_t i = 0; i < out.user_waypoints.size(); ++i) {
      const std::size_t k = out.user_waypoints[i];
      c.push_back({{"xyz", {t.cartesian[k].xyz.x(), t.cartesian[k].xyz.y(), t.cartesian[k].xyz.z()}},
                   {"rpy", {t.cartesian[k].rpy.x(), t.cartesian[k].rpy.y(), t.cartesian[k].rpy.z()}},
                   {"ik_solutions", i < out.ik_solutions.size() ? out.ik_solutions[i] : 0},
                   {"selected", t.waypoints[k]}});
    }
    j["cartesian_waypoints"] = c;
  }
  if (t.cell) {
    nlohmann::json objects = nlohmann::json::array(), excluded = nlohmann::json::array();
    for (const auto& o : t.cell->objects) objects.push_back({{"name", o.name}, {"shape", util::name_of(o.shape.type)}});
    for (const auto& e : out.excluded_pairs)
      excluded.push_back({{"pair", {e.a, e.b}}, {"reason", util::name_of(e.reason)}});
    nlohmann::json allowed = nlohmann::json::array();
    for (const auto& a : t.cell->allowed_contacts) allowed.push_back({a[0], a[1]});
    nlohmann::json c = {{"objects", objects},          {"tool_solids", t.cell->tool.size()},
                        {"clearance_m", t.clearance},  {"pairs_checked", out.clearance_pairs},
                        {"allowed_contacts", allowed}, {"excluded_self_pairs", excluded}};
    if (const auto& part = t.cell->part)
      c["part"] = {{"name", part->body.name}, {"from_waypoint", part->from}, {"to_waypoint", part->to}};
    if (t.avoid)
      c["avoid"] = {{"rounds", out.avoid_rounds},
                    {"status", out.avoid_status},
                    {"user_waypoints", out.user_waypoints},
                    {"via_points", t.waypoints.size() - out.user_waypoints.size()}};
    j["cell"] = c;
  }
  const auto& limits = out.limits;
  nlohmann::json lim = nlohmann::json::array();
  for (std::size_t k = 0; k < limits.size(); ++k) {
    lim.push_back({{"joint", t.robot.joints[k].name},
                   {"range", {limits[k].lower, limits[k].upper}},
                   {"velocity", limits[k].max_velocity},
                   {"acceleration", limits[k].max_acceleration},
                   {"jerk", num(limits[k].max_jerk)}});
    if (!t.velocity_range.empty()) lim.back()["velocity_range"] = t.velocity_range[k];  // [min, max] as given
    if (!t.acceleration_range.empty()) lim.back()["acceleration_range"] = t.acceleration_range[k];
  }
  j["limits"] = lim;
  const auto& lb = out.bound;
  j["physical_lower_bound"] = {{"cycle", lb.cycle}, {"joints", lb.joint}, {"kind", lb.kind}};
  const auto& jb = out.jerk_bound;
  j["jerk_lower_bound"] = {{"cycle", jb.cycle}, {"joints", jb.joint}, {"kind", jb.kind}};
  if (!t.baseline_durations.empty()) j["baseline"] = result_json(out.baseline, t, jb.cycle);
  j["results"] = nlohmann::json::array();
  for (const auto& r : out.results) j["results"].push_back(result_json(r, t, jb.cycle));
  nlohmann::json certs = nlohmann::json::array();
  for (const auto& c : out.certificates)
    certs.push_back({{"status", optim::to_string(c.status)},
                     {"x", c.x},
                     {"upper", num(c.upper)},
                     {"lower", num(c.lower)},
                     {"boxes", c.boxes},
                     {"runtime_ms", c.wall_ms}});
  j["certificates"] = certs;
  return j;
}

}  // namespace

std::string summary_text(const plan::PlanOutput& out, const std::vector<std::string>& files) {
  std::vector<std::string> warnings;
  for (const auto* r : out.all_results()) {
    const auto w = limit_violation(*r, out.limits, out.task.robot);
    if (!w.empty()) warnings.push_back(r->optimizer + ": " + w);
  }
  return writers::summary_text(out, files, warnings);
}

namespace writers {
std::string summary_text(const plan::PlanOutput& out, const std::vector<std::string>& files,
                         const std::vector<std::string>& labelled_warnings) {
  auto j = summary_json(out);
  j["files"] = files;
  nlohmann::ordered_json top;
  if (!labelled_warnings.empty()) top["warnings"] = labelled_warnings;
  for (auto& [k, v] : j.items()) top[k] = v;
  return top.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void write_summary(const Context& c, OutputFolder& f, WriteReport& rep) {
  rep.files = f.files();
  rep.files.push_back("summary.json");
  rep.summary = summary_text(c.out, rep.files, c.labelled);
  f.write("summary.json", rep.summary);
}
}  // namespace writers

}  // namespace armtraj::io
