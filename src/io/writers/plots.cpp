// The plots output: gnuplot PNGs of the quantities, the convergence and the end-effector path.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "armtraj/io/gnuplot.hpp"
#include "io/writers/writers.hpp"

namespace armtraj::io {

namespace {
/// gnuplot script for the three quantity figures, the convergence figure and the 3-D path.
std::string plot_script(const plan::PlanOutput& out, const std::vector<std::string>& names) {
  const auto& t = out.task;
  const std::size_t n = t.joints();
  const auto all = out.all_results();
  const auto& limits = out.limits;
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
  if (!out.results.empty() && !out.results.front().convergence.empty()) {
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
  s += "set key outside right top\nset output 'path3d.png'\nset title 'end-effector path [m]'\nset xlabel 'x'\nset "
       "ylabel 'y'\nset zlabel 'z'\nset view 60,30\nset ticslevel 0\n";
  std::string sp = "splot ";
  for (const auto* r : all)
    sp += fmt::format("'ee_path_{}.csv' using 2:3:4 with lines lw 2 title '{} ({:.4f} m)', ", r->optimizer,
                      r->optimizer, r->path_length_m);
  sp += "'ee_waypoints.csv' using 2:3:4 with points pt 7 ps 2 lc 'black' title 'waypoints'";
  s += sp + "\n";
  return s;
}
}  // namespace

namespace writers {
void write_plots(const Context& c, OutputFolder& f, WriteReport& rep) {
  if (!have_gnuplot()) {
    rep.notes.push_back("gnuplot not found: no plots written (install gnuplot-nox)");
    return;
  }
  std::vector<std::string> produced;
  if (!render_gnuplot(f, "plots.gp", plot_script(c.out, c.names),
                      {"positions.png", "velocities.png", "accelerations.png", "convergence.png", "path3d.png"}, true,
                      &produced))
    rep.notes.push_back("gnuplot failed: plots incomplete");
}
}  // namespace writers

}  // namespace armtraj::io
