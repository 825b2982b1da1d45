#include "armtraj/io/results.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "armtraj/io/error.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/smooth.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "armtraj/version.hpp"

namespace fs = std::filesystem;

namespace armtraj::io {

namespace {
std::ofstream open_out(const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("cannot write {}", path));
  return f;
}

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json result_json(const plan::MethodResult& r, const plan::Task& t) {
  nlohmann::json j;
  j["optimizer"] = r.optimizer;
  j["method"] = r.method;
  j["mode"] = plan::to_string(r.mode);
  j["total_time"] = r.total_time;
  j["optimum"] = num(r.optimum);
  j["gap"] = num(r.gap);
  j["optimum_lower_bound"] = num(r.optimum_lower);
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
    x["peaks"] = {{"velocity", jr.peaks.v_abs}, {"acceleration", jr.peaks.a_abs}, {"jerk", jr.peaks.j_abs},
                  {"position_min", jr.peaks.q_min}, {"position_max", jr.peaks.q_max}};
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

std::string unique_suffix() {
  std::random_device rd;
  return fmt::format("{:08x}", rd());
}

/// gnuplot script for the three quantity figures, the convergence figure and the 3-D path.
void write_plot_script(const plan::PlanOutput& out, const std::vector<std::string>& names, const std::string& dir) {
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
    s += fmt::format("set output '{}'\nset multiplot layout {},{} title 'joint {} ({}, {} mode)'\n", file[qk], rows, cols,
                     quantity[qk], t.name, plan::to_string(t.mode));
    for (const auto* r : all) {
      s += fmt::format("set title '{} — cycle {:.4f} s'\nset xlabel 'time [s]'\nset ylabel '{}'\n", r->optimizer, r->total_time, quantity[qk]);
      if (qk > 0) {
        double L = 0;
        for (const auto& l : limits) L = std::max(L, qk == 1 ? l.max_velocity : l.max_acceleration);
        s += fmt::format("set yrange [{}:{}]\n", -1.2 * L, 1.2 * L);
      } else {
        s += "set autoscale y\n";
      }
      std::string plot = "plot ";
      for (std::size_t j = 0; j < n; ++j)
        plot += fmt::format("'trajectory_{}.csv' using 1:{} with lines lw 2 title '{}', ", r->optimizer, 2 + j + n * static_cast<std::size_t>(qk), names[j]);
      if (qk > 0) {  // the limits, dashed
        double lim = qk == 1 ? limits[0].max_velocity : limits[0].max_acceleration;
        bool uniform = true;
        for (const auto& l : limits) uniform &= (qk == 1 ? l.max_velocity : l.max_acceleration) == lim;
        if (uniform) {
          plot += fmt::format("{} with lines dt 2 lc 'black' title 'limit', {} with lines dt 2 lc 'black' notitle", lim, -lim);
        } else {
          for (std::size_t j = 0; j < n; ++j) {
            const double l = qk == 1 ? limits[j].max_velocity : limits[j].max_acceleration;
            plot += fmt::format("{} with lines dt 2 lc {} title '{} limit', {} with lines dt 2 lc {} notitle, ", l, j + 1, names[j], -l, j + 1);
          }
          plot.erase(plot.size() - 2);
        }
      } else {
        plot += fmt::format("'waypoints_{}.csv' using 1:2 with points pt 7 ps 1.2 lc 'black' title 'waypoints'", r->optimizer);
        for (std::size_t j = 1; j < n; ++j)
          plot += fmt::format(", 'waypoints_{}.csv' using {}:{} with points pt 7 ps 1.2 lc 'black' notitle", r->optimizer, 2 * j + 1, 2 * j + 2);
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
    s += fmt::format("set output 'convergence.png'\nset multiplot layout {},{} title 'convergence: best total time per iteration'\n", cr, cc);
    for (std::size_t c = 0; c < curves; ++c) {
      s += fmt::format("set title '{}'\nset xlabel 'iteration'\nset ylabel 'best total time [s]'\n", curves == 1 ? std::string("synchronized") : names[c]);
      std::string plot = "plot ";
      std::size_t col = 2 + c;
      for (std::size_t k = 0; k < out.results.size(); ++k, col += curves)
        plot += fmt::format("'convergence.csv' using 1:{} with lines lw 2 title '{}', ", col, out.results[k].optimizer);
      if (out.results.front().joints.size() > c && std::isfinite(out.results.front().joints[c].optimum))
        plot += fmt::format("{} with lines dt 2 lc 'black' title 'certified optimum', ", out.results.front().joints[c].optimum);
      plot.erase(plot.size() - 2);
      s += plot + "\n";
    }
    s += "unset multiplot\n";
  }
  // end-effector path (paper Fig. 10)
  s += "set key outside right top\nset output 'path3d.png'\nset title 'end-effector path [mm]'\nset xlabel 'x'\nset ylabel 'y'\nset zlabel 'z'\nset view 60,30\nset ticslevel 0\n";
  std::string sp = "splot ";
  for (const auto* r : all) sp += fmt::format("'ee_path_{}.csv' using 2:3:4 with lines lw 2 title '{} ({:.0f} mm)', ", r->optimizer, r->optimizer, r->path_length_mm);
  sp += "'ee_waypoints.csv' using 2:3:4 with points pt 7 ps 2 lc 'black' title 'waypoints'";
  s += sp + "\n";
  auto f = open_out(dir + "/plots.gp");
  f << s;
}
}  // namespace

void write_trajectory_csv(const std::string& path, const std::vector<trajectory::Sample>& samples) {
  auto f = open_out(path);
  const std::size_t n = samples.empty() ? 0 : samples.front().q.size();
  f << "# units: t [s], q [rad], qd [rad/s], qdd [rad/s^2]\n";
  std::string h = "t";
  for (const char* p : {"q", "qd", "qdd"})
    for (std::size_t j = 0; j < n; ++j) h += fmt::format(",{}{}", p, j + 1);
  f << h << '\n';
  fmt::memory_buffer b;
  for (const auto& s : samples) {
    b.clear();
    fmt::format_to(std::back_inserter(b), "{}", s.t);
    for (double x : s.q) fmt::format_to(std::back_inserter(b), ",{}", x);
    for (double x : s.qd) fmt::format_to(std::back_inserter(b), ",{}", x);
    for (double x : s.qdd) fmt::format_to(std::back_inserter(b), ",{}", x);
    b.push_back('\n');
    f.write(b.data(), static_cast<std::streamsize>(b.size()));
  }
}

void write_ros_trajectory(const std::string& path, const std::vector<std::string>& names, const std::vector<trajectory::Sample>& samples) {
  auto f = open_out(path);
  f << "# trajectory_msgs/JointTrajectory (ROS 2 layout); positions rad, velocities rad/s, accelerations rad/s^2\n";
  f << "header:\n  frame_id: base_link\n";
  f << fmt::format("joint_names: [{}]\n", fmt::join(names, ", "));
  f << "points:\n";
  for (const auto& s : samples) {
    const auto ns_total = static_cast<long long>(std::llround(s.t * 1e9));
    f << fmt::format("  - positions: [{}]\n    velocities: [{}]\n    accelerations: [{}]\n    effort: []\n"
                     "    time_from_start: {{sec: {}, nanosec: {}}}\n",
                     fmt::join(s.q, ", "), fmt::join(s.qd, ", "), fmt::join(s.qdd, ", "), ns_total / 1000000000LL, ns_total % 1000000000LL);
  }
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
                   {"max_evaluations", t.settings.max_evaluations ? nlohmann::json(*t.settings.max_evaluations) : nlohmann::json(nullptr)},
                   {"init", t.settings.init == optim::Initialisation::Uniform ? "uniform" : "chaotic"},
                   {"optimizers", t.optimizers},
                   {"control_period", t.control_period},
                   {"search_box", {t.min_duration, t.max_duration}},
                   {"certify_tolerance", t.certify_tolerance}};
  j["robot"] = {{"name", t.robot.name}, {"convention", robot::to_string(t.robot.convention)}, {"joints", joint_names(t)}};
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
    lim.push_back({{"joint", t.robot.joints[k].name}, {"range", {limits[k].lower, limits[k].upper}}, {"velocity", limits[k].max_velocity},
                   {"acceleration", limits[k].max_acceleration}, {"jerk", num(limits[k].max_jerk)}});
  j["limits"] = lim;
  const auto lb = plan::physical_lower_bound(t);
  j["physical_lower_bound"] = {{"cycle", lb.cycle}, {"joints", lb.joint}};
  if (!t.baseline_durations.empty()) j["baseline"] = result_json(out.baseline, t);
  j["results"] = nlohmann::json::array();
  for (const auto& r : out.results) j["results"].push_back(result_json(r, t));
  nlohmann::json certs = nlohmann::json::array();
  for (const auto& c : out.certificates)
    certs.push_back({{"status", optim::to_string(c.status)}, {"x", c.x}, {"upper", num(c.upper)}, {"lower", num(c.lower)}, {"boxes", c.boxes}, {"runtime_ms", c.wall_ms}});
  j["certificates"] = certs;
  return j;
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool run_gnuplot(const std::string& script) {
  const fs::path p(script);
  const std::string cmd = fmt::format("cd '{}' && gnuplot '{}' >/dev/null 2>&1", p.parent_path().string(), p.filename().string());
  return std::system(cmd.c_str()) == 0;
}

WriteReport write_plan(const plan::PlanOutput& out, const std::string& dir, const WriteOptions& opt) {
  WriteReport rep;
  const fs::path dest = fs::absolute(dir).lexically_normal();
  const fs::path parent = dest.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) throw InputError(fmt::format("--out {}: cannot create folder {} ({})", dir, parent.string(), ec ? ec.message() : "not a folder"));
  if (fs::exists(dest) && !fs::is_directory(dest)) throw InputError(fmt::format("--out {}: exists and is not a folder", dir));
  const fs::path tmp = parent / fmt::format(".{}.tmp-{}", dest.filename().string(), unique_suffix());
  fs::create_directory(tmp, ec);
  if (ec) throw InputError(fmt::format("--out {}: cannot create a folder in {} ({})", dir, parent.string(), ec.message()));
  try {
    const auto& t = out.task;
    const auto names = joint_names(t);
    robot::Kinematics kin(t.robot);
    std::vector<const plan::MethodResult*> all;
    if (!t.baseline_durations.empty()) all.push_back(&out.baseline);
    for (const auto& r : out.results) all.push_back(&r);
    auto add = [&](const std::string& f) { rep.files.push_back(f); return (tmp / f).string(); };
    for (const auto* r : all) {
      const auto samples = r->trajectory.sample(t.control_period);
      write_trajectory_csv(add(fmt::format("trajectory_{}.csv", r->optimizer)), samples);
      write_ros_trajectory(add(fmt::format("ros_joint_trajectory_{}.yaml", r->optimizer)), names, samples);
      // end-effector path and waypoint arrival times (plots, path length)
      {
        auto f = open_out(add(fmt::format("ee_path_{}.csv", r->optimizer)));
        f << "# end-effector origin from FK at the control samples: t [s], x, y, z [mm]\nt,x,y,z\n";
        for (const auto& s : samples) {
          const robot::JointVector q = Eigen::Map<const Eigen::VectorXd>(s.q.data(), static_cast<Eigen::Index>(s.q.size()));
          const Eigen::Vector3d p = kin.forward(q).translation();
          f << fmt::format("{},{},{},{}\n", s.t, p.x(), p.y(), p.z());
        }
      }
      {
        auto f = open_out(add(fmt::format("waypoints_{}.csv", r->optimizer)));
        f << "# arrival time of each joint at each waypoint: t_j [s], q_j [rad] pairs per joint\n";
        for (std::size_t k = 0; k < t.waypoints.size(); ++k) {
          std::string line;
          for (std::size_t j = 0; j < t.joints(); ++j) {
            double tk = 0;
            for (std::size_t m = 0; m < k; ++m) tk += r->joints[j].segment_times[m];
            line += fmt::format("{}{},{}", j == 0 ? "" : ",", tk, t.waypoints[k][j]);
          }
          f << line << '\n';
        }
      }
    }
    {
      auto f = open_out(add("ee_waypoints.csv"));
      f << "# waypoints in Cartesian space: k, x, y, z [mm]\n";
      for (std::size_t k = 0; k < t.waypoints.size(); ++k) {
        const robot::JointVector q = Eigen::Map<const Eigen::VectorXd>(t.waypoints[k].data(), static_cast<Eigen::Index>(t.joints()));
        const Eigen::Vector3d p = kin.forward(q).translation();
        f << fmt::format("{},{},{},{}\n", k, p.x(), p.y(), p.z());
      }
    }
    if (!out.results.empty() && !out.results.front().convergence.empty() && out.results.front().optimizer != "smooth") {
      auto f = open_out(add("convergence.csv"));
      std::string h = "iteration";
      const std::size_t curves = out.results.front().convergence.size();
      for (const auto& r : out.results)
        for (std::size_t c = 0; c < curves; ++c) h += curves == 1 ? fmt::format(",{}", r.optimizer) : fmt::format(",{}_{}", r.optimizer, names[c]);
      f << "# best total time [s] after each iteration\n" << h << '\n';
      std::size_t iters = 0;
      for (const auto& r : out.results)
        for (const auto& c : r.convergence) iters = std::max(iters, c.size());
      for (std::size_t i = 0; i < iters; ++i) {
        std::string line = fmt::format("{}", i + 1);
        for (const auto& r : out.results)
          for (const auto& c : r.convergence) line += i < c.size() ? fmt::format(",{}", c[i]) : std::string(",");
        f << line << '\n';
      }
    }
    if (opt.plots) {
      if (have_gnuplot()) {
        write_plot_script(out, names, tmp.string());
        rep.files.push_back("plots.gp");
        if (!run_gnuplot((tmp / "plots.gp").string())) rep.notes.push_back("gnuplot failed: plots incomplete");
        for (const char* p : {"positions.png", "velocities.png", "accelerations.png", "convergence.png", "path3d.png"})
          if (fs::exists(tmp / p)) rep.files.push_back(p);
      } else {
        rep.notes.push_back("gnuplot not found: no plots written (install gnuplot-nox)");
      }
    }
    {
      rep.files.push_back("summary.json");
      auto j = summary_json(out);
      j["files"] = rep.files;
      auto f = open_out((tmp / "summary.json").string());
      f << j.dump(2) << '\n';
    }
    // Move into place: the old folder is replaced only by a complete new one.
    if (fs::exists(dest)) {
      const fs::path old = parent / fmt::format(".{}.old-{}", dest.filename().string(), unique_suffix());
      fs::rename(dest, old);
      fs::rename(tmp, dest);
      fs::remove_all(old);
    } else {
      fs::rename(tmp, dest);
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return rep;
}

}  // namespace armtraj::io
