#include "rtplan/metrics/trial_svg.hpp"

#include <cmath>
#include <variant>

#include <fmt/format.h>

namespace rtplan::metrics {
namespace {

/// World (x, y) to SVG pixels: y grows upward in the world and downward in SVG.
struct Canvas {
  Box bounds;
  double scale;
  double margin = 10.0;

  double px(double x) const { return margin + (x - bounds.min.x()) * scale; }
  double py(double y) const { return margin + (bounds.max.y() - y) * scale; }
  double width() const { return 2 * margin + bounds.size().x() * scale; }
  double height() const { return 2 * margin + bounds.size().y() * scale; }
};

void polyline(std::string& out, const Canvas& c, const std::vector<Vec2>& points,
              std::string_view style) {
  if (points.size() < 2) {
    return;
  }
  out += "<polyline fill=\"none\" " + std::string(style) + " points=\"";
  // Drawing every tick of a long trial adds nothing visible; keep at most ~2000 vertices.
  const std::size_t stride = std::max<std::size_t>(1, points.size() / 2000);
  for (std::size_t i = 0; i < points.size(); i += stride) {
    out += fmt::format("{:.2f},{:.2f} ", c.px(points[i].x()), c.py(points[i].y()));
  }
  out += fmt::format("{:.2f},{:.2f}\"/>\n", c.px(points.back().x()), c.py(points.back().y()));
}

}  // namespace

std::string renderTrialSvg(const Scenario& scenario, const TrialResult& result) {
  const Box& bounds = scenario.world->bounds();
  const double scale = 800.0 / std::max(bounds.size().x(), bounds.size().y());
  const Canvas c{bounds, scale};
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\">\n"
      "<title>{} / {} / experiment {} / seed {}: {}</title>\n"
      "<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#f8f8f8\" "
      "stroke=\"#888\"/>\n",
      c.width(), c.height(), scenario.name, result.record.planner, result.record.experiment,
      result.record.seed, toString(result.record.status), c.px(bounds.min.x()),
      c.py(bounds.max.y()), bounds.size().x() * scale, bounds.size().y() * scale);
  for (const Box& box : scenario.world->boxes()) {
    out += fmt::format(
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#444\"/>\n",
        c.px(box.min.x()), c.py(box.max.y()), box.size().x() * scale, box.size().y() * scale);
  }
  for (const Circle& circle : scenario.world->circles()) {
    out += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"#444\"/>\n",
                       c.px(circle.center.x()), c.py(circle.center.y()), circle.radius * scale);
  }
  const TreeSnapshot& tree = result.finalTree;
  out += "<g stroke=\"#9bc59d\" stroke-width=\"0.6\">\n";
  for (std::size_t i = 0; i < tree.positions.size(); ++i) {
    const std::int32_t p = tree.parents[i];
    if (p == TreeSnapshot::kNoParent) {
      continue;
    }
    const Vec2& a = tree.positions[static_cast<std::size_t>(p)];
    const Vec2& b = tree.positions[i];
    out += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\"/>\n",
                       c.px(a.x()), c.py(a.y()), c.px(b.x()), c.py(b.y()));
  }
  out += "</g>\n";
  for (const auto& track : result.obstacleTracks) {
    polyline(out, c, track, R"(stroke="#f0a030" stroke-width="1.5")");
  }
  polyline(out, c, result.plannedPath, R"(stroke="#2060d0" stroke-width="2.5")");
  polyline(out, c, result.executedPath,
           R"(stroke="#d02020" stroke-width="1.5" stroke-dasharray="4 2")");
  const double r = scenario.robot.radius * scale;
  out += fmt::format(
      "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"#2a2\"/>\n"
      "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"none\" stroke=\"#a22\" "
      "stroke-width=\"2\"/>\n",
      c.px(scenario.start.x()), c.py(scenario.start.y()), r, c.px(scenario.goal.x()),
      c.py(scenario.goal.y()), scenario.goalTolerance * scale);
  out += "</svg>\n";
  return out;
}

}  // namespace rtplan::metrics
