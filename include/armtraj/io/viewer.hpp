#pragma once
/// @file viewer.hpp
/// The 3-D viewer page (output `html`): viewer.html, one self-contained file that works offline — three.js (Debian's
/// libjs-three, r111), its orbit controls and Chart.js (libjs-chart.js 3.9) embedded into the program at build time,
/// the scene data embedded as JSON — and viewer_scene.json, the same scene data on its own, from which
/// `armtraj view DIR` writes the page again without planning. docs/file-formats.md describes the scene document.
///
/// The scene holds the robot's kinematic chain and geometry (URDF visual elements, else its collision bodies, else a
/// capsule per link), the cell (objects, tool solids, the held part), the waypoints, the limits and, per result,
/// every joint's polynomial segments exactly (the page evaluates q, q̇, q̈, jerk and the TCP by the same formulas as
/// the library: nothing is interpolated), the waypoint instants and the torques sampled for the plot. SI units: m,
/// rad, s, N·m.
#include <string>

#include "armtraj/experiment/tables.hpp"
#include "armtraj/plan/planner.hpp"

namespace armtraj::io {

inline constexpr const char* kViewerPage = "viewer.html";
inline constexpr const char* kViewerScene = "viewer_scene.json";
/// The scene document's format line ("format" key): a page refuses data of another format.
inline constexpr const char* kViewerFormat = "armtraj viewer scene 1";
/// Torque samples per result in the scene at most (the plot's resolution; decimated from the control samples, values
/// rounded to 6 significant digits, their instants exact).
inline constexpr std::size_t kViewerTorqueSamples = 1000;

/// The scene document of a plan (JSON text, every number finite, names as given: a JSON encoder escapes them).
std::string viewer_scene(const plan::PlanOutput& out);

/// The page for a scene document. Throws InputError (field `what`, e.g. "DIR/viewer_scene.json") when `scene` is not
/// a JSON object of kViewerFormat. Inside the page's script element the JSON has every '<', '>' and '&' written as a
/// \u escape, so no name can end the element or start markup.
std::string viewer_page(const std::string& scene, const std::string& what = "scene");

/// Both files of the html output from one scene document: viewer_scene() and its page.
struct ViewerFiles {
  std::string scene, page;
};
ViewerFiles viewer_files(const plan::PlanOutput& out);

/// The experiment's interactive report (report.html beside report.md): per mode and joint group, the convergence
/// bands of every optimizer (median and quartiles of the best total time per iteration and per 100 evaluations, paper
/// Fig. 9) and box plots of their final times over the seeds with each seed's value and the certified optimum
/// (Table 5); hover shows the numbers. Self-contained as the viewer is (Chart.js embedded, the data as escaped JSON).
std::string experiment_page(const experiment::Tables& tables);

/// The scene document of results folder `dir` (dir/viewer_scene.json); InputError naming the file when it is missing,
/// unreadable or larger than the input limit.
std::string read_viewer_scene(const std::string& dir);

}  // namespace armtraj::io
