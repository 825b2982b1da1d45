#include "armtraj/io/results.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "armtraj/io/error.hpp"
#include "armtraj/io/gnuplot.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/smooth.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "armtraj/version.hpp"

namespace fs = std::filesystem;

namespace armtraj::io {

namespace {
nlohmann::json num(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json result_json(const plan::MethodResult& r, const plan::Task& t) {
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
  if (r.method == "smooth") j["reference_353_optimum"] = num(r.reference);
  j["bound_ratio"] = r.lower_bound > 0 ? num(r.total_time / r.lower_bound) : nlohmann::json(nullptr);
  j["evaluations"] = r.evaluations;
  j["runtime_ms"] = r.runtime_ms;
  j["within_limits"] = r.within_limits;
  j["path_length_mm"] = r.path_length_mm;
  j["joints"] = nlohmann::json::array();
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
    j["joints"].push_back(x);
  }
  j["convergence"] = r.convergence;
  j["first_iteration_best"] = r.first_iteration_best;
  return j;
}

std::vector<std::string> joint_names(const plan::Task& t) {
  std::vector<std::string> n;
  for (const auto& j : t.robot.joints) n.push_back(j.name);
  return n;
}

/// A CSV field: quoted (with doubled quotes) when it holds a comma, quote or line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// gnuplot script for the three quantity figures, the convergence figure and the 3-D path.
std::string plot_script(const plan::PlanOutput& out, const std::vector<std::string>& names) {
  const auto& t = out.task;
  const std::size_t n = t.joints();
  std::vector<const plan::MethodResult*> all;
  if (!t.baseline_durations.empty()) all.push_back(&out.baseline);
  for (const auto& r : out.results) all.push_back(&r);
  const auto limits = t.method == plan::Method::Smooth ? plan::smooth_limits(t) : t.limits;
  std::string s;
  s += "set datafile separator ','\nset terminal pngcairo size 1600,1000 font 'Sans,10' noenhanced\nset grid\n";
  s += "set key outside right top\n";
  const char* quantity[3] = {"position [rad]", "velocity [rad/s]", "acceleration [rad/s^2]"};
  const char* file[3] = {"positions.png", "velocities.png", "accelerations.png"};
  const std::size_t cols = all.size() <= 2 ? all.size() : 2, rows = (all.size() + cols - 1) / cols;
  for (int qk = 0; qk < 3; ++qk) {
    s += fmt::format(
        "set output '{}'\nset multiplot layout {},{} title {}\n", file[qk], rows, cols,
        gnuplot_string(fmt::format("joint {} ({}, {} mode)", quantity[qk], t.name, plan::to_string(t.mode))));
    for (const auto* r : all) {
      s += fmt::format("set title '{} — cycle {:.4f} s'\nset xlabel 'time [s]'\nset ylabel '{}'\n", r->optimizer,
                       r->total_time, quantity[qk]);
      if (qk > 0) {
        double L = 0;
        for (const auto& l : limits) L = std::max(L, qk == 1 ? l.max_velocity : l.max_acceleration);
        s += fmt::format("set yrange [{}:{}]\n", -1.2 * L, 1.2 * L);
      } else {
        s += "set autoscale y\n";
      }
      std::string plot = "plot ";
      for (std::size_t j = 0; j < n; ++j)
        plot += fmt::format("'trajectory_{}.csv' using 1:{} with lines lw 2 title {}, ", r->optimizer,
                            2 + j + n * static_cast<std::size_t>(qk), gnuplot_string(names[j]));
      if (qk > 0) {  // the limits, dashed
        double lim = qk == 1 ? limits[0].max_velocity : limits[0].max_acceleration;
        bool uniform = true;
        for (const auto& l : limits) uniform &= (qk == 1 ? l.max_velocity : l.max_acceleration) == lim;
        if (uniform) {
          plot += fmt::format("{} with lines dt 2 lc 'black' title 'limit', {} with lines dt 2 lc 'black' notitle", lim,
                              -lim);
        } else {
          for (std::size_t j = 0; j < n; ++j) {
            const double l = qk == 1 ? limits[j].max_velocity : limits[j].max_acceleration;
            plot += fmt::format("{} with lines dt 2 lc {} title {}, {} with lines dt 2 lc {} notitle, ", l, j + 1,
                                gnuplot_string(names[j] + " limit"), -l, j + 1);
          }
          plot.erase(plot.size() - 2);
        }
      } else {
        plot += fmt::format("'waypoints_{}.csv' using 1:2 with points pt 7 ps 1.2 lc 'black' title 'waypoints'",
                            r->optimizer);
        for (std::size_t j = 1; j < n; ++j)
          plot += fmt::format(", 'waypoints_{}.csv' using {}:{} with points pt 7 ps 1.2 lc 'black' notitle",
                              r->optimizer, 2 * j + 1, 2 * j + 2);
      }
      s += plot + "\n";
    }
    s += "unset multiplot\nset autoscale y\n";
  }
  // convergence (paper Fig. 9)
  if (!out.results.empty() && !out.results.front().convergence.empty() && out.results.front().optimizer != "smooth") {
    const std::size_t curves = out.results.front().convergence.size();
    const std::size_t cc = curves == 1 ? 1 : 3, cr = (curves + cc - 1) / cc;
    s += "set key inside top right\n";
    s += fmt::format(
        "set output 'convergence.png'\nset multiplot layout {},{} title 'convergence: best total time per iteration'\n",
        cr, cc);
    for (std::size_t c = 0; c < curves; ++c) {
      s += fmt::format("set title {}\nset xlabel 'iteration'\nset ylabel 'best total time [s]'\n",
                       gnuplot_string(curves == 1 ? std::string("synchronized") : names[c]));
      std::string plot = "plot ";
      std::size_t col = 2 + c;
      for (std::size_t k = 0; k < out.results.size(); ++k, col += curves)
        plot += fmt::format("'convergence.csv' using 1:{} with lines lw 2 title '{}', ", col, out.results[k].optimizer);
      if (out.results.front().joints.size() > c && std::isfinite(out.results.front().joints[c].optimum))
        plot += fmt::format("{} with lines dt 2 lc 'black' title 'certified optimum', ",
                            out.results.front().joints[c].optimum);
      plot.erase(plot.size() - 2);
      s += plot + "\n";
    }
    s += "unset multiplot\n";
  }
  // end-effector path (paper Fig. 10)
  s += "set key outside right top\nset output 'path3d.png'\nset title 'end-effector path [mm]'\nset xlabel 'x'\nset "
       "ylabel 'y'\nset zlabel 'z'\nset view 60,30\nset ticslevel 0\n";
  std::string sp = "splot ";
  for (const auto* r : all)
    sp += fmt::format("'ee_path_{}.csv' using 2:3:4 with lines lw 2 title '{} ({:.0f} mm)', ", r->optimizer,
                      r->optimizer, r->path_length_mm);
  sp += "'ee_waypoints.csv' using 2:3:4 with points pt 7 ps 2 lc 'black' title 'waypoints'";
  s += sp + "\n";
  return s;
}
}  // namespace

std::string limit_violation(const plan::MethodResult& r, const std::vector<trajectory::JointLimits>& limits,
                            const std::vector<std::string>& names) {
  constexpr double tol = 1e-9;
  std::vector<std::string> what;
  for (std::size_t j = 0; j < r.joints.size() && j < limits.size(); ++j) {
    const auto& p = r.joints[j].peaks;
    const auto& L = limits[j];
    const std::string& n = names[j];
    if (!std::isfinite(p.q_min) || !std::isfinite(p.q_max) || !std::isfinite(p.v_abs) || !std::isfinite(p.a_abs))
      what.push_back(fmt::format("{} has non-finite values", n));
    if (p.q_min < L.lower - tol)
      what.push_back(fmt::format("{} position {:.6g} rad < range lower end {:.6g}", n, p.q_min, L.lower));
    if (p.q_max > L.upper + tol)
      what.push_back(fmt::format("{} position {:.6g} rad > range upper end {:.6g}", n, p.q_max, L.upper));
    if (p.v_abs > L.max_velocity * (1 + tol))
      what.push_back(fmt::format("{} |velocity| {:.6g} rad/s > limit {:.6g}", n, p.v_abs, L.max_velocity));
    if (p.a_abs > L.max_acceleration * (1 + tol))
      what.push_back(fmt::format("{} |acceleration| {:.6g} rad/s^2 > limit {:.6g}", n, p.a_abs, L.max_acceleration));
    if (p.j_abs > L.max_jerk * (1 + tol))
      what.push_back(fmt::format("{} |jerk| {:.6g} rad/s^3 > limit {:.6g}", n, p.j_abs, L.max_jerk));
  }
  if (what.empty() && !r.within_limits) what.push_back("the exact limit check failed");
  if (what.empty()) return {};
  std::string s = "WARNING: this trajectory violates a limit: ";
  for (std::size_t k = 0; k < what.size(); ++k) s += (k ? "; " : "") + what[k];
  return s;
}

std::string trajectory_csv(const std::vector<trajectory::Sample>& samples, const std::string& warning) {
  std::string out;
  if (!warning.empty()) out += "# " + warning + "\n";
  const std::size_t n = samples.empty() ? 0 : samples.front().q.size();
  out += "# units: t [s], q [rad], qd [rad/s], qdd [rad/s^2]\n";
  std::string h = "t";
  for (const char* p : {"q", "qd", "qdd"})
    for (std::size_t j = 0; j < n; ++j) h += fmt::format(",{}{}", p, j + 1);
  out += h + '\n';
  fmt::memory_buffer b;
  for (const auto& s : samples) {
    fmt::format_to(std::back_inserter(b), "{}", s.t);
    for (double x : s.q) fmt::format_to(std::back_inserter(b), ",{}", x);
    for (double x : s.qd) fmt::format_to(std::back_inserter(b), ",{}", x);
    for (double x : s.qdd) fmt::format_to(std::back_inserter(b), ",{}", x);
    b.push_back('\n');
  }
  out.append(b.data(), b.size());
  return out;
}

std::string ros_trajectory_yaml(const std::vector<std::string>& names, const std::vector<trajectory::Sample>& samples,
                                const std::string& warning) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e.SetOutputCharset(YAML::EscapeNonAscii);
  e << YAML::BeginMap;
  e << YAML::Key << "header" << YAML::Value << YAML::BeginMap << YAML::Key << "frame_id" << YAML::Value << "base_link"
    << YAML::EndMap;
  e << YAML::Key << "joint_names" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& n : names) e << YAML::DoubleQuoted << n;
  e << YAML::EndSeq;
  e << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : samples) {
    const auto ns_total = static_cast<long long>(std::llround(s.t * 1e9));
    e << YAML::BeginMap;
    e << YAML::Key << "positions" << YAML::Value << YAML::Flow << s.q;
    e << YAML::Key << "velocities" << YAML::Value << YAML::Flow << s.qd;
    e << YAML::Key << "accelerations" << YAML::Value << YAML::Flow << s.qdd;
    e << YAML::Key << "effort" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    e << YAML::Key << "time_from_start" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "sec"
      << YAML::Value << ns_total / 1000000000LL << YAML::Key << "nanosec" << YAML::Value << ns_total % 1000000000LL
      << YAML::EndMap;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  if (!e.good()) throw std::runtime_error(fmt::format("ROS trajectory YAML: {}", e.GetLastError()));
  std::string out;
  if (!warning.empty()) out += "# " + warning + "\n";
  out += "# trajectory_msgs/JointTrajectory (ROS 2 layout); positions rad, velocities rad/s, accelerations rad/s^2\n";
  return out + e.c_str() + "\n";
}

nlohmann::json summary_json(const plan::PlanOutput& out) {
  const auto& t = out.task;
  nlohmann::json j;
  j["program"] = "armtraj";
  j["version"] = kVersion;
  j["task"] = t.name;
  j["seed"] = t.settings.seed;
  j["mode"] = plan::to_string(t.mode);
  j["method"] = plan::to_string(t.method);
  j["settings"] = {{"population", t.settings.population},
                   {"iterations", t.settings.iterations},
                   {"max_evaluations",
                    t.settings.max_evaluations ? nlohmann::json(*t.settings.max_evaluations) : nlohmann::json(nullptr)},
                   {"init", t.settings.init == optim::Initialisation::Uniform ? "uniform" : "chaotic"},
                   {"optimizers", t.optimizers},
                   {"control_period", t.control_period},
                   {"search_box", {t.min_duration, t.max_duration}},
                   {"certify_tolerance", t.certify_tolerance}};
  j["robot"] = {
      {"name", t.robot.name}, {"convention", robot::to_string(t.robot.convention)}, {"joints", joint_names(t)}};
  j["waypoints"] = t.waypoints;
  if (!t.cartesian.empty()) {
    nlohmann::json c = nlohmann::json::array();
    for (std::size_t k = 0; k < t.cartesian.size(); ++k)
      c.push_back({{"xyz", {t.cartesian[k].xyz.x(), t.cartesian[k].xyz.y(), t.cartesian[k].xyz.z()}},
                   {"rpy", {t.cartesian[k].rpy.x(), t.cartesian[k].rpy.y(), t.cartesian[k].rpy.z()}},
                   {"ik_solutions", k < out.ik_solutions.size() ? out.ik_solutions[k] : 0},
                   {"selected", t.waypoints[k]}});
    j["cartesian_waypoints"] = c;
  }
  const auto limits = t.method == plan::Method::Smooth ? plan::smooth_limits(t) : t.limits;
  nlohmann::json lim = nlohmann::json::array();
  for (std::size_t k = 0; k < limits.size(); ++k)
    lim.push_back({{"joint", t.robot.joints[k].name},
                   {"range", {limits[k].lower, limits[k].upper}},
                   {"velocity", limits[k].max_velocity},
                   {"acceleration", limits[k].max_acceleration},
                   {"jerk", num(limits[k].max_jerk)}});
  j["limits"] = lim;
  const auto lb = plan::physical_lower_bound(t);
  j["physical_lower_bound"] = {{"cycle", lb.cycle}, {"joints", lb.joint}};
  if (!t.baseline_durations.empty()) j["baseline"] = result_json(out.baseline, t);
  j["results"] = nlohmann::json::array();
  for (const auto& r : out.results) j["results"].push_back(result_json(r, t));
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

WriteReport write_plan(const plan::PlanOutput& out, OutputFolder& folder, const WriteOptions& opt) {
  WriteReport rep;
  const auto& t = out.task;
  const auto names = joint_names(t);
  const auto limits = t.method == plan::Method::Smooth ? plan::smooth_limits(t) : t.limits;
  robot::Kinematics kin(t.robot);
  std::vector<const plan::MethodResult*> all;
  if (!t.baseline_durations.empty()) all.push_back(&out.baseline);
  for (const auto& r : out.results) all.push_back(&r);
  auto comment = [](const std::string& w) { return w.empty() ? std::string() : "# " + w + "\n"; };
  std::vector<std::string> warnings;  // also the notes of the report, and the head of summary.json
  for (const auto* r : all) {
    const auto warning = limit_violation(*r, limits, names);
    if (!warning.empty()) warnings.push_back(fmt::format("{}: {}", r->optimizer, warning));
    const auto samples = r->trajectory.sample(t.control_period);
    folder.write(fmt::format("trajectory_{}.csv", r->optimizer), trajectory_csv(samples, warning));
    folder.write(fmt::format("ros_joint_trajectory_{}.yaml", r->optimizer),
                 ros_trajectory_yaml(names, samples, warning));
    // end-effector path and waypoint arrival times (plots, path length)
    std::string ee =
        comment(warning) + "# end-effector origin from FK at the control samples: t [s], x, y, z [mm]\nt,x,y,z\n";
    for (const auto& s : samples) {
      const robot::JointVector q = Eigen::Map<const Eigen::VectorXd>(s.q.data(), static_cast<Eigen::Index>(s.q.size()));
      const Eigen::Vector3d p = kin.forward(q).translation();
      ee += fmt::format("{},{},{},{}\n", s.t, p.x(), p.y(), p.z());
    }
    folder.write(fmt::format("ee_path_{}.csv", r->optimizer), ee);
    std::string wp =
        comment(warning) + "# arrival time of each joint at each waypoint: t_j [s], q_j [rad] pairs per joint\n";
    for (std::size_t k = 0; k < t.waypoints.size(); ++k) {
      std::string line;
      for (std::size_t j = 0; j < t.joints(); ++j) {
        double tk = 0;
        for (std::size_t m = 0; m < k; ++m) tk += r->joints[j].segment_times[m];
        line += fmt::format("{}{},{}", j == 0 ? "" : ",", tk, t.waypoints[k][j]);
      }
      wp += line + '\n';
    }
    folder.write(fmt::format("waypoints_{}.csv", r->optimizer), wp);
  }
  {
    std::string ew = "# waypoints in Cartesian space: k, x, y, z [mm]\n";
    for (std::size_t k = 0; k < t.waypoints.size(); ++k) {
      const robot::JointVector q =
          Eigen::Map<const Eigen::VectorXd>(t.waypoints[k].data(), static_cast<Eigen::Index>(t.joints()));
      const Eigen::Vector3d p = kin.forward(q).translation();
      ew += fmt::format("{},{},{},{}\n", k, p.x(), p.y(), p.z());
    }
    folder.write("ee_waypoints.csv", ew);
  }
  if (!out.results.empty() && !out.results.front().convergence.empty() && out.results.front().optimizer != "smooth") {
    std::string h = "iteration";
    const std::size_t curves = out.results.front().convergence.size();
    for (const auto& r : out.results)
      for (std::size_t c = 0; c < curves; ++c) {
        h.push_back(',');
        h.append(csv_field(curves == 1 ? r.optimizer : fmt::format("{}_{}", r.optimizer, names[c])));
      }
    std::string f = "# best total time [s] after each iteration\n" + h + '\n';
    std::size_t iters = 0;
    for (const auto& r : out.results)
      for (const auto& c : r.convergence) iters = std::max(iters, c.size());
    for (std::size_t i = 0; i < iters; ++i) {
      std::string line = fmt::format("{}", i + 1);
      for (const auto& r : out.results)
        for (const auto& c : r.convergence) line += i < c.size() ? fmt::format(",{}", c[i]) : std::string(",");
      f += line + '\n';
    }
    folder.write("convergence.csv", f);
  }
  if (opt.plots) {
    if (have_gnuplot()) {
      std::vector<std::string> produced;
      if (!render_gnuplot(folder, "plots.gp", plot_script(out, names),
                          {"positions.png", "velocities.png", "accelerations.png", "convergence.png", "path3d.png"},
                          true, &produced))
        rep.notes.push_back("gnuplot failed: plots incomplete");
    } else {
      rep.notes.push_back("gnuplot not found: no plots written (install gnuplot-nox)");
    }
  }
  rep.files = folder.files();
  rep.files.push_back("summary.json");
  auto j = summary_json(out);
  j["files"] = rep.files;
  nlohmann::ordered_json top;
  if (!warnings.empty()) top["warnings"] = warnings;
  rep.notes.insert(rep.notes.begin(), warnings.begin(), warnings.end());
  for (auto& [k, v] : j.items()) top[k] = v;
  rep.summary = top.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  folder.write("summary.json", rep.summary);
  return rep;
}

}  // namespace armtraj::io
