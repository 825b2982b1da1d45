#include "armtraj/io/task_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "armtraj/io/cell_file.hpp"
#include "armtraj/io/results.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/scheme/scheme.hpp"
#include "armtraj/util/names.hpp"
#include "io/parse.hpp"
#include "io/yaml_reader.hpp"

namespace armtraj::io {

namespace {
std::vector<double> per_joint(const YamlReader& r, const YAML::Node& n, const std::string& path, std::size_t joints,
                              bool positive) {
  if (n.IsSequence()) {
    auto v = r.numbers(n, path, joints);
    if (positive)
      for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i] <= 0) r.fail(n[i], fmt::format("{}[{}]", path, i), fmt::format("value {} must be > 0", v[i]));
    return v;
  }
  const double x = positive ? r.positive(n, path) : r.number(n, path);
  return std::vector<double>(joints, x);
}
/// An IK configuration: {shoulder: front|back, elbow: up|down, wrist: positive|negative}, each optional.
robot::Configuration configuration(const YamlReader& r, const YAML::Node& n, const std::string& path, std::size_t nj) {
  r.require_map(n, path);
  r.check_keys(n, path, {"shoulder", "elbow", "wrist"});
  robot::Configuration c;
  const auto flag = [&](const char* key, const char* yes, const char* no, std::size_t needs) -> std::optional<bool> {
    if (!n[key]) return std::nullopt;
    const std::string field = path + "." + key, v = r.string(n[key], field);
    if (nj < needs) r.fail(n[key], field, fmt::format("the arm has {} joints, the flag needs {}", nj, needs));
    if (v != yes && v != no) r.fail(n[key], field, fmt::format("value '{}', expected {} or {}", v, yes, no));
    return v == yes;
  };
  c.front = flag("shoulder", "front", "back", 1);
  c.elbow_up = flag("elbow", "up", "down", 3);
  c.wrist_positive = flag("wrist", "positive", "negative", 5);
  return c;
}
}  // namespace

plan::Task load_task(const std::string& path) {
  return parse_task(YamlReader::from_file(path), path);
}

plan::Task load_task_text(const std::string& text, const std::string& path) {
  return parse_task(YamlReader::from_text(text, path), path);
}

namespace {
/// A waypoint's motion-program keys (stop, dwell, zone, move) into task.program[k].
void program_entry(const YamlReader& r, const YAML::Node& n, const std::string& p, plan::Task& t, std::size_t k) {
  if (!n["stop"] && !n["dwell"] && !n["zone"] && !n["move"]) return;
  if (t.program.size() <= k) t.program.resize(k + 1);
  auto& w = t.program[k];
  if (n["stop"]) w.stop = r.boolean(n["stop"], p + ".stop");
  if (n["dwell"]) {
    w.dwell = r.number(n["dwell"], p + ".dwell");
    if (!(w.dwell >= 0 && w.dwell <= plan::kMaxDuration))
      r.fail(n["dwell"], p + ".dwell", fmt::format("value {} s, expected 0 to {} s", w.dwell, plan::kMaxDuration));
  }
  if (n["zone"]) {
    w.zone = r.number(n["zone"], p + ".zone");
    if (!(w.zone >= 0))
      r.fail(n["zone"], p + ".zone", fmt::format("value {}, expected a distance >= 0 (rad or m)", w.zone));
  }
  if (n["move"]) {
    const auto m = r.string(n["move"], p + ".move");
    if (const auto move = util::from_string<plan::Move>(m))
      w.move = *move;
    else
      r.fail(n["move"], p + ".move", util::not_a_name<plan::Move>(m));
  }
}
}  // namespace

plan::Task parse_task(const YamlReader& r, const std::string& path) {
  const YAML::Node& root = r.root();
  r.check_keys(root, "",
               {"name",
                "robot",
                "waypoints",
                "limits",
                "optimizers",
                "settings",
                "seed",
                "mode",
                "method",
                "control_period",
                "ros_period",
                "baseline_durations",
                "search",
                "certify_tolerance",
                "certify",
                "max_samples",
                "outputs",
                "wind_up",
                "wind_up_starts",
                "start",
                "end",
                "cell",
                "clearance",
                "avoid",
                "tcp_limits",
                "payload",
                "gravity",
                "torque_policy"});
  plan::Task t;
  t.name = root["name"] ? r.name(root["name"], "name") : std::filesystem::path(path).stem().string();
  if (!root["name"])
    if (const auto p = util::name_problem(t.name); !p.empty())
      throw InputError(fmt::format("{}: the file's stem names the task when there is no key 'name', and it is {}; "
                                   "add a key name",
                                   path, p),
                       "name");
  if (t.name.empty() || t.name == "." || t.name == ".." || t.name.find('/') != std::string::npos)
    r.fail(root["name"], "name",
           fmt::format("'{}' is not a valid task name (it names the default results folder)", t.name));

  // robot: "paper" | path | {file: path, base: link, tip: link} | inline DH mapping
  const YAML::Node rb = r.required(root, "", "robot");
  const auto relative = [&](const std::string& s) {
    auto p = std::filesystem::path(s);
    if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
    return p.string();
  };
  if (rb.IsMap() && rb["file"]) {
    r.check_keys(rb, "robot", {"file", "base", "tip", "package_path"});
    ChainEnds ends;
    if (rb["base"]) ends.base = r.string(rb["base"], "robot.base");
    if (rb["tip"]) ends.tip = r.string(rb["tip"], "robot.tip");
    if (const YAML::Node pp = rb["package_path"]) {
      r.require_sequence(pp, "robot.package_path");
      for (std::size_t i = 0; i < pp.size(); ++i)
        ends.package_path.push_back(relative(r.string(pp[i], fmt::format("robot.package_path[{}]", i))));
    }
    t.robot = load_robot(relative(r.string(rb["file"], "robot.file")), ends);
  } else if (rb.IsMap()) {
    t.robot = parse_robot(r, rb, "robot");
  } else {
    const std::string s = r.string(rb, "robot");
    t.robot = s == "paper" ? robot::paper_robot() : load_robot(relative(s));
  }
  const std::size_t nj = t.robot.dof();

  if (const YAML::Node c = root["cell"]) {
    if (c.IsMap()) {
      t.cell = parse_cell(r, c, "cell", std::filesystem::path(path).parent_path().string(), t.robot);
    } else {
      const std::string file = relative(r.string(c, "cell"));
      t.cell = load_cell(file, t.robot);
    }
  }
  if (root["clearance"]) {
    t.clearance = r.number(root["clearance"], "clearance");
    if (t.clearance < 0 || t.clearance > cell::kMaxClearance)
      r.fail(root["clearance"], "clearance",
             fmt::format("value {} m, expected a distance from 0 to {} m", t.clearance, cell::kMaxClearance));
    if (!t.cell) r.fail(root["clearance"], "clearance", "a clearance needs a cell (key cell)");
  }
  if (root["avoid"]) {
    t.avoid = r.boolean(root["avoid"], "avoid");
    if (t.avoid && !t.cell) r.fail(root["avoid"], "avoid", "avoid: true needs a cell (key cell)");
  }

  const YAML::Node wp = r.required(root, "", "waypoints");
  r.check_keys(wp, "waypoints", {"joint", "cartesian", "start", "config"});
  if (wp["config"] && !wp["cartesian"])
    r.fail(wp["config"], "waypoints.config", "a configuration needs cartesian waypoints");
  if (wp["joint"] && wp["cartesian"]) r.fail(wp, "waypoints", "give either 'joint' or 'cartesian', not both");
  if (wp["joint"]) {
    r.require_sequence(wp["joint"], "waypoints.joint");
    for (std::size_t k = 0; k < wp["joint"].size(); ++k) {
      // A row of joint values, or a mapping {q: row, stop, dwell, zone, move} (a motion program's waypoint).
      const std::string p = fmt::format("waypoints.joint[{}]", k);
      YAML::Node q = wp["joint"][k];
      if (q.IsMap()) {
        r.check_keys(q, p, {"q", "stop", "dwell", "zone", "move"});
        program_entry(r, q, p, t, k);
        q = r.required(q, p, "q");
      }
      const auto row = r.numbers(q, p + (wp["joint"][k].IsMap() ? ".q" : ""), nj);
      for (std::size_t j = 0; j < nj; ++j)
        if (row[j] < t.robot.joints[j].lower || row[j] > t.robot.joints[j].upper)
          r.fail(q[j], fmt::format("{}[{}]", p, j),
                 fmt::format("joint {} value {} {} is outside its range [{}, {}]", j + 1, row[j],
                             t.robot.joints[j].unit(), t.robot.joints[j].lower, t.robot.joints[j].upper));
      t.waypoints.push_back(row);
    }
    if (t.waypoints.size() < 2)
      r.fail(wp["joint"], "waypoints.joint", fmt::format("{} waypoints, expected at least 2", t.waypoints.size()));
  } else if (wp["cartesian"]) {
    r.require_sequence(wp["cartesian"], "waypoints.cartesian");
    const robot::Configuration all =
        wp["config"] ? configuration(r, wp["config"], "waypoints.config", nj) : robot::Configuration{};
    for (std::size_t k = 0; k < wp["cartesian"].size(); ++k) {
      const YAML::Node c = wp["cartesian"][k];
      const std::string p = fmt::format("waypoints.cartesian[{}]", k);
      r.check_keys(c, p, {"xyz", "rpy", "config", "stop", "dwell", "zone", "move"});
      program_entry(r, c, p, t, k);
      const auto xyz = r.numbers(r.required(c, p, "xyz"), p + ".xyz", 3);
      const auto rpy = r.numbers(r.required(c, p, "rpy"), p + ".rpy", 3);
      t.cartesian.push_back({Eigen::Vector3d(xyz[0], xyz[1], xyz[2]), Eigen::Vector3d(rpy[0], rpy[1], rpy[2]),
                             c["config"] ? configuration(r, c["config"], p + ".config", nj) : all});
    }
    if (t.cartesian.size() < 2)
      r.fail(wp["cartesian"], "waypoints.cartesian",
             fmt::format("{} waypoints, expected at least 2", t.cartesian.size()));
    if (wp["start"]) t.ik_start = r.numbers(wp["start"], "waypoints.start", nj);
  } else {
    r.fail(wp, "waypoints", "missing 'joint' or 'cartesian'");
  }

  const std::size_t given = t.cartesian.empty() ? t.waypoints.size() : t.cartesian.size();
  if (!t.program.empty()) t.program.resize(given);
  if (const YAML::Node tl = root["tcp_limits"]) {
    r.check_keys(tl, "tcp_limits",
                 {"velocity", "acceleration", "jerk", "angular_velocity", "angular_acceleration", "angular_jerk"});
    auto& L = t.tcp_limits;
    for (auto [key, member] : {std::pair{"velocity", &plan::TcpLimits::velocity},
                               {"acceleration", &plan::TcpLimits::acceleration},
                               {"jerk", &plan::TcpLimits::jerk},
                               {"angular_velocity", &plan::TcpLimits::angular_velocity},
                               {"angular_acceleration", &plan::TcpLimits::angular_acceleration},
                               {"angular_jerk", &plan::TcpLimits::angular_jerk}})
      if (tl[key]) L.*member = r.positive(tl[key], std::string("tcp_limits.") + key);
  }

  if (const YAML::Node p = root["payload"]) {
    t.payload = parse_inertial(r, p, "payload", 1.0, true);
    if (p["from_waypoint"])
      t.payload_from = static_cast<std::size_t>(
          r.integer(p["from_waypoint"], "payload.from_waypoint", 0, static_cast<long long>(plan::kMaxWaypoints) - 2));
    if (p["to_waypoint"])
      t.payload_to = static_cast<std::size_t>(
          r.integer(p["to_waypoint"], "payload.to_waypoint", 1, static_cast<long long>(plan::kMaxWaypoints) - 1));
  }
  if (const YAML::Node tp = root["torque_policy"]) {
    const auto v = r.string(tp, "torque_policy");
    if (v != "slow_down" && v != "report")
      r.fail(tp, "torque_policy", fmt::format("'{}', expected slow_down or report", v));
    t.torque_slow_down = v == "slow_down";
  }
  if (root["gravity"]) {
    const auto g = r.numbers(root["gravity"], "gravity", 3);
    t.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  }

  const YAML::Node lim = r.required(root, "", "limits");
  r.check_keys(
      lim, "limits",
      {"velocity", "acceleration", "jerk", "smooth_jerk", "from_robot", "min_velocity", "min_acceleration", "torque"});
  if (lim["torque"]) t.torque_limits = per_joint(r, lim["torque"], "limits.torque", nj, true);
  const bool from_robot = lim["from_robot"] && r.boolean(lim["from_robot"], "limits.from_robot");
  std::vector<double> v(nj), a(nj), jk(nj, std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < nj; ++j) {
    v[j] = t.robot.joints[j].max_velocity;
    a[j] = t.robot.joints[j].max_acceleration.value_or(std::numeric_limits<double>::quiet_NaN());
    if (t.robot.joints[j].max_jerk) jk[j] = *t.robot.joints[j].max_jerk;
  }
  // from_robot: the robot's limits, each key given here overriding them; otherwise velocity and acceleration given.
  if (!from_robot || lim["velocity"])
    v = per_joint(r, r.required(lim, "limits", "velocity"), "limits.velocity", nj, true);
  if (!from_robot || lim["acceleration"])
    a = per_joint(r, r.required(lim, "limits", "acceleration"), "limits.acceleration", nj, true);
  for (std::size_t j = 0; j < nj; ++j)
    if (std::isnan(a[j]))
      r.fail(lim["from_robot"], "limits.from_robot",
             fmt::format("joint '{}' has no acceleration limit in the robot description, expected limits.acceleration",
                         t.robot.joints[j].name));
  if (lim["jerk"]) jk = per_joint(r, lim["jerk"], "limits.jerk", nj, true);
  if (lim["smooth_jerk"]) t.smooth_jerk = r.positive(lim["smooth_jerk"], "limits.smooth_jerk");
  t.limits = plan::joint_limits(t.robot, v, a, jk);
  // Asymmetric limits: the most negative velocity / acceleration per joint, each < 0.
  const auto minimum = [&](const char* key) {
    std::vector<double> m;
    if (!lim[key]) return m;
    const std::string field = std::string("limits.") + key;
    m = per_joint(r, lim[key], field, nj, false);
    for (std::size_t j = 0; j < nj; ++j)
      if (!(m[j] < 0))
        r.fail(lim[key].IsSequence() ? lim[key][j] : lim[key],
               lim[key].IsSequence() ? fmt::format("{}[{}]", field, j) : field,
               fmt::format("value {} must be < 0 (the most negative allowed)", m[j]));
    return m;
  };
  plan::set_min_limits(t, minimum("min_velocity"), minimum("min_acceleration"));

  if (root["optimizers"]) {
    t.optimizers.clear();
    const YAML::Node o = root["optimizers"];
    r.require_sequence(o, "optimizers");
    for (std::size_t i = 0; i < o.size(); ++i) {
      const auto name = r.string(o[i], fmt::format("optimizers[{}]", i));
      if (!optim::find_optimizer(name))
        r.fail(o[i], fmt::format("optimizers[{}]", i),
               fmt::format("unknown optimizer '{}', expected {}", name, optim::optimizer_list()));
      t.optimizers.push_back(name);
    }
  }
  if (root["settings"]) {
    const YAML::Node s = root["settings"];
    r.check_keys(s, "settings", {"population", "iterations", "max_evaluations", "init"});
    if (s["population"])
      t.settings.population = static_cast<std::size_t>(r.integer(s["population"], "settings.population",
                                                                 static_cast<long long>(optim::kMinPopulation),
                                                                 static_cast<long long>(optim::kMaxPopulation)));
    if (s["iterations"])
      t.settings.iterations = static_cast<std::size_t>(
          r.integer(s["iterations"], "settings.iterations", 1, static_cast<long long>(optim::kMaxIterations)));
    if (s["max_evaluations"])
      t.settings.max_evaluations = static_cast<std::size_t>(r.integer(
          s["max_evaluations"], "settings.max_evaluations", 2, static_cast<long long>(optim::kMaxEvaluations)));
    if (s["init"]) {
      const auto i = r.string(s["init"], "settings.init");
      if (const auto init = util::from_string<optim::Initialisation>(i))
        t.settings.init = *init;
      else
        r.fail(s["init"], "settings.init", util::not_a_name<optim::Initialisation>(i));
    }
  }
  if (root["seed"])
    t.settings.seed =
        static_cast<std::uint64_t>(r.integer(root["seed"], "seed", 0, static_cast<long long>(optim::kMaxSeed)));
  if (root["mode"]) {
    const auto m = r.string(root["mode"], "mode");
    if (const auto mode = util::from_string<plan::Mode>(m))
      t.mode = *mode;
    else
      r.fail(root["mode"], "mode", util::not_a_name<plan::Mode>(m));
  }
  if (root["method"]) {
    const auto m = r.string(root["method"], "method");
    if (scheme::find_scheme(m))
      t.method = m;
    else
      r.fail(root["method"], "method",
             fmt::format("value '{}' is not a method, expected {}", m, scheme::scheme_list()));
  }
  if (root["wind_up"]) {
    const auto w = r.string(root["wind_up"], "wind_up");
    if (w != "allow" && w != "forbid")
      r.fail(root["wind_up"], "wind_up", fmt::format("value '{}', expected allow or forbid", w));
    t.allow_wind_up = w == "allow";
  }
  if (root["wind_up_starts"])
    t.wind_up_starts = static_cast<int>(r.integer(root["wind_up_starts"], "wind_up_starts", 0, plan::kMaxWindUpStarts));
  for (const char* key : {"start", "end"}) {
    if (!root[key]) continue;
    const YAML::Node st = root[key];
    r.check_keys(st, key, {"velocity", "acceleration"});
    std::vector<double> vel(nj, 0.0), acc(nj, 0.0);
    if (st["velocity"]) vel = r.numbers(st["velocity"], fmt::format("{}.velocity", key), nj);
    if (st["acceleration"]) acc = r.numbers(st["acceleration"], fmt::format("{}.acceleration", key), nj);
    auto& out = std::string_view(key) == "start" ? t.start_state : t.end_state;
    for (std::size_t j = 0; j < nj; ++j) out.push_back({vel[j], acc[j]});
  }
  if (root["control_period"]) t.control_period = r.positive(root["control_period"], "control_period");
  if (const YAML::Node rp = root["ros_period"])
    t.ros_period = rp.IsScalar() && rp.Scalar() == "knots" ? 0.0 : r.positive(rp, "ros_period");
  const std::size_t nw = t.cartesian.empty() ? t.waypoints.size() : t.cartesian.size();
  if (root["baseline_durations"]) {
    t.baseline_durations = r.numbers(root["baseline_durations"], "baseline_durations", nw - 1);
    for (std::size_t i = 0; i < t.baseline_durations.size(); ++i)
      if (t.baseline_durations[i] <= 0)
        r.fail(root["baseline_durations"][i], fmt::format("baseline_durations[{}]", i),
               fmt::format("value {} must be > 0", t.baseline_durations[i]));
  } else if (nw == 4) {
    t.baseline_durations = {3, 8, 3};
  } else {
    t.baseline_durations.assign(nw - 1, 14.0 / static_cast<double>(nw - 1));
  }
  if (root["search"]) {
    const YAML::Node s = root["search"];
    r.check_keys(s, "search", {"min_duration", "max_duration"});
    if (s["min_duration"]) t.min_duration = r.positive(s["min_duration"], "search.min_duration");
    if (s["max_duration"]) t.max_duration = r.positive(s["max_duration"], "search.max_duration");
    if (t.max_duration <= t.min_duration)
      r.fail(s, "search",
             fmt::format("max_duration {} <= min_duration {}, expected max > min", t.max_duration, t.min_duration));
  }
  if (root["max_samples"])
    t.max_samples = static_cast<std::size_t>(
        r.integer(root["max_samples"], "max_samples", 2, static_cast<long long>(plan::kMaxSamplesCeiling)));
  if (root["certify"]) t.certify = r.boolean(root["certify"], "certify");
  if (root["outputs"]) {
    const YAML::Node o = root["outputs"];
    r.require_sequence(o, "outputs");
    if (o.size() == 0)
      r.fail(o, "outputs",
             fmt::format("empty list, expected at least one of {} (leave the key out for all)",
                         fmt::join(output_names(), ", ")));
    for (std::size_t i = 0; i < o.size(); ++i) {
      const auto name = r.string(o[i], fmt::format("outputs[{}]", i));
      if (const auto e = not_an_output(name); !e.empty()) r.fail(o[i], fmt::format("outputs[{}]", i), e);
      t.outputs.push_back(name);
    }
  }
  if (root["certify_tolerance"]) t.certify_tolerance = r.positive(root["certify_tolerance"], "certify_tolerance");
  return t;
}

}  // namespace armtraj::io
