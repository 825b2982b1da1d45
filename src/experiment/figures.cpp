#include <cmath>

#include <fmt/format.h>

#include "armtraj/experiment/report.hpp"
#include "armtraj/util/escape.hpp"

namespace armtraj::experiment {

namespace {
/// Okabe–Ito colours, repeated when there are more optimizers than colours.
const char* colour(std::size_t i) {
  static const char* c[] = {"#9400d3", "#009e73", "#56b4e9", "#e69f00", "#f0e442", "#0072b2", "#d55e00", "#cc79a7"};
  return c[i % (sizeof c / sizeof c[0])];
}

std::string convergence(const Tables& t, const std::string& file, const std::string& csv, const std::string& xlabel,
                        const std::string& mode) {
  const auto gs = t.groups(mode);
  const std::size_t cols = gs.size() == 1 ? 1 : 3, rows = (gs.size() + cols - 1) / cols;
  std::string gp = fmt::format(
      "set output '{}'\nset multiplot layout {},{} title 'convergence ({} mode, {} seeds): median and "
      "interquartile band'\n",
      file, rows, cols, mode, t.seeds());
  const auto& algs = t.algorithms();
  for (int g : gs) {
    gp += fmt::format("set title '{}'\nset xlabel '{}'\nset ylabel 'best total time [s]'\n", t.group_name(g), xlabel);
    std::string p = "plot ";
    for (std::size_t i = 0; i < algs.size(); ++i) {
      const std::string sel = fmt::format("(strcol(1) eq '{}' && strcol(2) eq '{}' && strcol(3) eq '{}' ? $4 : NaN)",
                                          mode, algs[i], t.group_name(g));
      p += fmt::format("'{}' using {}:6:7 with filledcurves fs transparent solid 0.2 lc rgb '{}' notitle, ", csv, sel,
                       colour(i));
      p += fmt::format("'{}' using {}:5 with lines lw 2 lc rgb '{}' title {}, ", csv, sel, colour(i),
                       util::gnuplot_string(t.label(algs[i])));
    }
    if (std::isfinite(t.optimum(g)))
      p += fmt::format("{} with lines dt 2 lc 'black' title 'certified optimum'", t.optimum(g));
    else
      p.erase(p.size() - 2);
    gp += p + "\n";
  }
  return gp + "unset multiplot\n";
}

std::string path_panel(const Tables& t, int column) {
  std::string p;
  const auto& algs = t.algorithms();
  for (const auto& m : t.modes())
    for (std::size_t i = 0; i < algs.size(); ++i)
      p += fmt::format(
          "'table6_cycle_and_path.csv' using (strcol(1) eq '{}' && strcol(2) eq '{}' && strcol(3) eq 'task' ? $4 : "
          "NaN):{} with linespoints lw 2 title {}, ",
          m, algs[i], column, util::gnuplot_string(t.label(algs[i]) + " " + m));
  p.erase(p.size() - 2);
  return p;
}
}  // namespace

Figures figures_script(const Tables& t) {
  Figures f;
  f.script =
      "set datafile separator ','\nset terminal pngcairo size 1600,1000 font 'Sans,10' noenhanced\nset grid\nset key "
      "inside top right\n";
  for (const auto& m : t.modes()) {
    const std::string tag = m == "synchronized" ? "synchronized" : "per_joint";
    f.files.push_back("fig9_iterations_" + tag + ".png");
    f.script += convergence(t, f.files.back(), "fig9_convergence_iterations.csv", "iteration", m);
    f.files.push_back("fig9_evaluations_" + tag + ".png");
    f.script +=
        convergence(t, f.files.back(), "fig9_convergence_evaluations.csv", "objective evaluations (equal budget)", m);
  }
  f.script +=
      "set output 'fig11_path_length.png'\nset multiplot layout 1,2 title 'after k iterations (median over seeds)'\n"
      "set title 'end-effector path length'\nset xlabel 'iterations'\nset ylabel 'path length [m]'\nset key outside "
      "right\nplot " +
      path_panel(t, 8) + "\nset title 'cycle time'\nset ylabel 'cycle time [s]'\nplot " + path_panel(t, 5) +
      "\nunset multiplot\n";
  f.files.push_back("fig11_path_length.png");
  return f;
}

}  // namespace armtraj::experiment
