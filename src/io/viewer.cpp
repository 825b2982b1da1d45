// The viewer page: the scene document of a plan and the self-contained page around it (io/viewer.hpp).
#include "armtraj/io/viewer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "armtraj/cell/cell.hpp"
#include "armtraj/error.hpp"
#include "armtraj/io/results.hpp"
#include "armtraj/robot/kinematics.hpp"
#include "armtraj/util/escape.hpp"
#include "armtraj/version.hpp"
#include "io/text_file.hpp"

namespace armtraj::io {

namespace assets {  // the page's files, embedded by cmake/embed_files.cmake
extern const char head_html[], page_html[], page_css[], page_js[], three_js[], orbit_js[], chart_js[], report_html[],
    report_js[];
extern const std::size_t head_html_size, page_html_size, page_css_size, page_js_size, three_js_size, orbit_js_size,
    chart_js_size, report_html_size, report_js_size;
}  // namespace assets

namespace {
using nlohmann::json;

json num(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

/// A mesh coordinate rounded to 1 µm: the page draws it, no result depends on it.
double micrometre(double x) {
  return std::round(x * 1e6) / 1e6;
}

/// A plotted torque rounded to 6 significant digits (the plot; the certificate's figures are in summary.json).
double significant(double x) {
  return std::isfinite(x) ? std::stod(fmt::format("{:.6g}", x)) : 0.0;
}

/// A rigid transform as its 4×4 matrix, row by row (16 numbers) [m].
json matrix(const Eigen::Isometry3d& f) {
  json m = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.push_back(f.matrix()(r, c));
  return m;
}

json shape_json(const geometry::Shape& s) {
  json j = {{"type", util::name_of(s.type)}};
  switch (s.type) {
    case geometry::ShapeType::Box:
      j["size"] = {s.size.x(), s.size.y(), s.size.z()};
      break;
    case geometry::ShapeType::Sphere:
      j["radius"] = s.radius;
      break;
    case geometry::ShapeType::Cylinder:
    case geometry::ShapeType::Capsule:
      j["radius"] = s.radius;
      j["length"] = s.length;
      break;
    case geometry::ShapeType::HalfSpace:
      break;
    case geometry::ShapeType::Mesh: {
      json v = json::array(), t = json::array();
      if (s.mesh) {
        for (const auto& p : s.mesh->vertices)
          for (int k = 0; k < 3; ++k) v.push_back(micrometre(p[k]));
        for (const auto& tri : s.mesh->triangles)
          for (const auto i : tri) t.push_back(i);
      }
      j["vertices"] = std::move(v);
      j["triangles"] = std::move(t);
      break;
    }
  }
  return j;
}

/// A body of the robot or the tool: its frame (0 base, i after joint i's motion, dof()+1 the end effector), placement
/// and shape; a body whose mesh could not be read is left out.
void add_body(const robot::Body& b, json& out) {
  if (!b.missing.empty()) return;
  out.push_back({{"name", b.name}, {"frame", b.frame}, {"pose", matrix(b.pose)}, {"shape", shape_json(b.shape)}});
}

/// What the page draws of the robot: visual elements, else collision bodies, else a capsule per link (2 % of the
/// reach, at least 1 cm).
json robot_json(const robot::Robot& r) {
  json joints = json::array(), bodies = json::array();
  for (const auto& j : r.joints)
    joints.push_back({{"name", j.name},
                      {"type", util::name_of(j.type)},
                      {"placement", matrix(j.placement)},
                      {"axis", {j.axis.x(), j.axis.y(), j.axis.z()}},
                      {"lower", num(j.lower)},
                      {"upper", num(j.upper)},
                      {"unit", j.unit(0)}});
  const auto& drawn = !r.visuals.empty() ? r.visuals : r.bodies;
  for (const auto& b : drawn) add_body(b, bodies);
  if (bodies.empty()) {
    const double radius = std::max(0.01, 0.02 * std::min(r.reach_bound(), 10.0));
    for (const auto& b : robot::link_capsules(r, std::vector<double>(r.dof() + 1, radius))) add_body(b, bodies);
  }
  return {{"name", r.name},
          {"base_frame", r.base_frame},
          {"joints", std::move(joints)},
          {"tool", matrix(r.tool)},
          {"bodies", std::move(bodies)},
          {"geometry", r.visuals.empty() ? "collision" : "visual"}};
}

json cell_json(const plan::Task& t) {
  if (!t.cell) return nullptr;
  json objects = json::array(), tool = json::array(), part = nullptr;
  for (const auto& o : t.cell->objects)
    objects.push_back({{"name", o.name}, {"pose", matrix(o.pose)}, {"shape", shape_json(o.shape)}});
  for (const auto& b : t.cell->tool) add_body(b, tool);
  if (t.cell->part) {
    json p = json::array();
    add_body(t.cell->part->body, p);
    if (!p.empty()) part = {{"body", p.front()}, {"from", t.cell->part->from}, {"to", t.cell->part->to}};
  }
  return {{"objects", std::move(objects)}, {"tool", std::move(tool)}, {"part", std::move(part)}};
}

/// The waypoints' names: A, B, C, … for the user's (as the paper names them; W27, W28, … past Z), "via k" for via
/// points planned around obstacles.
json waypoints_json(const plan::PlanOutput& out) {
  json w = json::array();
  std::size_t user = 0;
  for (std::size_t k = 0; k < out.task.waypoints.size(); ++k) {
    const bool given = out.user_waypoints.empty() ||
                       std::find(out.user_waypoints.begin(), out.user_waypoints.end(), k) != out.user_waypoints.end();
    std::string name = !given      ? fmt::format("via {}", k)
                       : user < 26 ? std::string(1, static_cast<char>('A' + user))
                                   : fmt::format("W{}", user + 1);
    user += given ? 1 : 0;
    json tcp = nullptr;
    if (k < out.tool_waypoints.size()) tcp = out.tool_waypoints[k];
    w.push_back({{"name", name}, {"q", out.task.waypoints[k]}, {"tcp", tcp}, {"given", given}});
  }
  return w;
}

json limits_json(const plan::PlanOutput& out) {
  json l = json::array();
  const auto& joints = out.task.robot.joints;
  for (std::size_t j = 0; j < out.limits.size() && j < joints.size(); ++j) {
    const auto& x = out.limits[j];
    json e = {{"joint", joints[j].name},
              {"range", json::array({num(x.lower), num(x.upper)})},
              {"velocity", num(x.max_velocity)},
              {"acceleration", num(x.max_acceleration)},
              {"jerk", num(x.max_jerk)}};
    e["units"] = json::array({joints[j].unit(0), joints[j].unit(1), joints[j].unit(2), joints[j].unit(3)});
    l.push_back(std::move(e));
  }
  return l;
}

/// Every joint's segments exactly: per joint a list of [duration, c0 … c5] (q(τ) = Σ c_k τ^k on each, τ from the
/// segment's start; after the last segment the joint holds its final position).
json segments_json(const trajectory::Trajectory& traj) {
  json joints = json::array();
  for (std::size_t j = 0; j < traj.joints(); ++j) {
    json segs = json::array();
    for (const auto& s : traj.joint(j).segments) {
      json e = json::array({s.duration});
      for (const double c : s.c) e.push_back(c);
      segs.push_back(std::move(e));
    }
    joints.push_back(std::move(segs));
  }
  return joints;
}

/// The torques at the control samples, every k-th sample so that at most kViewerTorqueSamples remain (and the last).
json torque_json(const plan::MethodResult& r) {
  if (r.torques.empty() || r.torques.size() != r.samples.size() || !r.torque) return nullptr;
  const std::size_t n = r.samples.size(), step = (n + kViewerTorqueSamples - 1) / kViewerTorqueSamples;
  json t = json::array(), tau = json::array(), limits = json::array();
  for (std::size_t k = 0; k < n; k += step) {
    t.push_back(r.samples[k].t);
    json row = json::array();
    for (const double x : r.torques[k]) row.push_back(significant(x));
    tau.push_back(std::move(row));
    if (k + step >= n && k + 1 != n) k = n - 1 - step;  // end on the last sample
  }
  for (const auto& j : r.torque->joints) limits.push_back(num(j.limit));
  return {{"t", std::move(t)}, {"tau", std::move(tau)}, {"limits", std::move(limits)}, {"within", r.torque->within}};
}

json result_json(const plan::PlanOutput& out, const plan::MethodResult& r) {
  json arrivals = json::array();  // per joint, the instant it reaches each waypoint [s]
  for (const auto& jr : r.joints) {
    json a = json::array({0.0});
    double t = 0;
    for (const double d : jr.segment_times) a.push_back(t += d);
    arrivals.push_back(std::move(a));
  }
  json passes = nullptr;  // a motion program's pass instants (fly-by zones, stops) replace the arrivals
  if (r.program) {
    passes = json::array();
    for (const auto& w : r.program->waypoints) passes.push_back(w.time);
  }
  return {{"name", r.optimizer},
          {"method", r.method},
          {"cycle_s", r.total_time},
          {"within_limits", r.within_limits},
          {"warning", limit_violation(r, out.limits, out.task.robot)},
          {"clearance_m", r.clearance ? num(r.clearance->min_distance) : json(nullptr)},
          {"arrivals", std::move(arrivals)},
          {"passes", std::move(passes)},
          {"segments", segments_json(r.trajectory)},
          {"torque", torque_json(r)}};
}

std::string_view asset(const char* bytes, std::size_t size) {
  return {bytes, size};
}

/// The page template with each `{{NAME}}` replaced by its part, in one pass (a part's own text is not searched).
std::string fill(std::string_view page, const std::vector<std::pair<std::string, std::string_view>>& parts) {
  std::string s;
  std::size_t at = 0;
  for (std::size_t open; (open = page.find("{{", at)) != std::string_view::npos;) {
    const auto close = page.find("}}", open);
    if (close == std::string_view::npos) break;
    const std::string_view name = page.substr(open + 2, close - open - 2);
    const auto part = std::find_if(parts.begin(), parts.end(), [&](const auto& p) { return p.first == name; });
    if (part == parts.end()) throw std::logic_error(fmt::format("viewer page template: unknown part {}", name));
    s.append(page.substr(at, open - at)).append(part->second);
    at = close + 2;
  }
  return s.append(page.substr(at));
}
/// The page around a scene document's text (valid JSON: '<', '>' and '&' can occur only inside its strings).
std::string page_of(std::string_view scene) {
  return fill(asset(assets::page_html, assets::page_html_size),
              {{"HEAD", asset(assets::head_html, assets::head_html_size)},
               {"CSS", asset(assets::page_css, assets::page_css_size)},
               {"THREE", asset(assets::three_js, assets::three_js_size)},
               {"ORBIT", asset(assets::orbit_js, assets::orbit_js_size)},
               {"CHART", asset(assets::chart_js, assets::chart_js_size)},
               {"SCENE", util::json_in_script(scene)},
               {"VIEWER", asset(assets::page_js, assets::page_js_size)}});
}
}  // namespace

std::string viewer_scene(const plan::PlanOutput& out) {
  json results = json::array();
  for (const auto* r : out.all_results()) results.push_back(result_json(out, *r));
  const json scene = {{"format", kViewerFormat},
                      {"armtraj", kVersion},
                      {"task", out.task.name},
                      {"method", out.task.method},
                      {"mode", plan::to_string(out.task.mode)},
                      {"units", {{"length", "m"}, {"angle", "rad"}, {"time", "s"}, {"torque", "N m"}}},
                      {"gravity_m_s2", {0.0, 0.0, -9.80665}},
                      {"robot", robot_json(out.task.robot)},
                      {"cell", cell_json(out.task)},
                      {"waypoints", waypoints_json(out)},
                      {"limits", limits_json(out)},
                      {"results", std::move(results)}};
  return scene.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string viewer_page(const std::string& scene, const std::string& what) {
  // A scene nests a few levels; deeper input (an edited file) is refused before anything recurses over it.
  constexpr int kMaxDepth = 64;
  int deepest = 0;
  const json data = json::parse(
      scene,
      [&](int depth, json::parse_event_t, json&) {
        deepest = std::max(deepest, depth);
        return depth <= kMaxDepth;
      },
      false);
  if (deepest > kMaxDepth)
    throw InputError(fmt::format("{}: nested deeper than {} levels, expected an armtraj viewer scene", what, kMaxDepth),
                     what);
  if (data.is_discarded() || !data.is_object())
    throw InputError(fmt::format("{}: not a JSON object, expected an armtraj viewer scene", what), what);
  if (!data.contains("format") || data["format"] != kViewerFormat)
    throw InputError(
        fmt::format("{}: format is {}, expected \"{}\"", what,
                    data.contains("format") ? data["format"].dump() : std::string("missing"), kViewerFormat),
        what);
  return page_of(scene);
}

ViewerFiles viewer_files(const plan::PlanOutput& out) {
  ViewerFiles f{viewer_scene(out), {}};
  f.page = page_of(f.scene);
  return f;
}

namespace {
json summary_json(const util::Summary& s) {
  return {{"min", num(s.min)}, {"q1", num(s.q1)}, {"median", num(s.median)}, {"q3", num(s.q3)}, {"max", num(s.max)}};
}

/// One convergence band as arrays (median, q1, q3) with the x of each entry (iteration or evaluations).
json band_json(const std::vector<util::Summary>& band, std::size_t step) {
  json x = json::array(), median = json::array(), q1 = json::array(), q3 = json::array();
  for (std::size_t i = 0; i < band.size(); ++i) {
    x.push_back((i + 1) * step);
    median.push_back(num(band[i].median));
    q1.push_back(num(band[i].q1));
    q3.push_back(num(band[i].q3));
  }
  return {{"x", std::move(x)}, {"median", std::move(median)}, {"q1", std::move(q1)}, {"q3", std::move(q3)}};
}
}  // namespace

std::string experiment_page(const experiment::Tables& tables) {
  json algorithms = json::array(), cells = json::array();
  for (const auto& a : tables.algorithms()) algorithms.push_back({{"name", a}, {"label", tables.label(a)}});
  for (const auto& mode : tables.modes())
    for (const int g : tables.groups(mode)) {
      json per = json::object();
      for (const auto& a : tables.algorithms()) {
        const auto finals = tables.finals(mode, "50x50", a, g);
        per[a] = {{"iterations", band_json(tables.convergence(mode, "50x50", a, g), 1)},
                  {"evaluations", band_json(tables.convergence(mode, "budget", a, g), experiment::kBudgetStep)},
                  {"finals", finals},
                  {"box", summary_json(util::summarize(finals))}};
      }
      cells.push_back({{"mode", mode},
                       {"group", tables.group_name(g)},
                       {"optimum", num(tables.optimum(g))},
                       {"algorithms", std::move(per)}});
    }
  const json data = {{"format", "armtraj experiment report 1"},
                     {"armtraj", kVersion},
                     {"task", tables.task().name},
                     {"seeds", tables.seeds()},
                     {"bound_s", num(tables.bound())},
                     {"algorithms", std::move(algorithms)},
                     {"cells", std::move(cells)}};
  return fill(asset(assets::report_html, assets::report_html_size),
              {{"HEAD", asset(assets::head_html, assets::head_html_size)},
               {"CSS", asset(assets::page_css, assets::page_css_size)},
               {"CHART", asset(assets::chart_js, assets::chart_js_size)},
               {"DATA", util::json_in_script(data.dump(-1, ' ', false, json::error_handler_t::replace))},
               {"REPORT", asset(assets::report_js, assets::report_js_size)}});
}

std::string read_viewer_scene(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / kViewerScene).string();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(fmt::format("{}: not a folder, expected a results folder of armtraj plan", dir), "dir");
  if (!std::filesystem::exists(path, ec))
    throw InputError(fmt::format("{}: not found, expected the scene the html output writes (armtraj plan --outputs "
                                 "with html)",
                                 path),
                     "dir");
  return read_input_file(path);
}

}  // namespace armtraj::io
