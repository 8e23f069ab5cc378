// Helpers for the SVG import tests: a drawing around one path, and its imported polylines.
#pragma once
#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "burin/base/error.hpp"
#include "burin/base/geometry.hpp"
#include "burin/core/svg_import.hpp"

namespace burin::test {

// A 100 x 100 mm document with one layer holding a small mask and `elements`.
inline std::string drawing(
    const std::string& elements,
    const std::string& root_attrs = R"(width="100mm" height="100mm" viewBox="0 0 100 100")") {
  return R"(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" )" +
         root_attrs + R"(><g inkscape:groupmode="layer" id="layer1" inkscape:label="s">)" +
         R"(<rect id="mask-tiny" x="1" y="1" width="2" height="2"/>)" + elements + "</g></svg>";
}

inline std::vector<Polyline> curves(const nlohmann::json& lines) {
  std::vector<Polyline> out;
  for (const auto& line : lines) {
    Polyline p;
    for (const auto& pt : line) p.push_back({pt[0].get<double>(), pt[1].get<double>()});
    out.push_back(p);
  }
  return out;
}

// Barrier polylines imported from `d` (drawn as a barrier path) with the given tolerance.
inline std::vector<Polyline> barrier_curves(const std::string& d, double tolerance = 0.05,
                                            const std::string& attrs = "") {
  const nlohmann::json scene = core::svg_to_scene_json(
      drawing(R"(<path id="barrier1" d=")" + d + "\" " + attrs + "/>"), "t.svg", {tolerance});
  return curves(scene["shapes"][0]["barriers"]);
}

inline std::string import_error(const std::string& svg) {
  try {
    core::svg_to_scene_json(svg, "drawing.svg");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Largest distance from any point of `truth` to the polyline.
inline double max_deviation(const std::vector<Vec2>& truth, const Polyline& line) {
  double worst = 0;
  for (Vec2 p : truth) {
    double best = 1e300;
    for (std::size_t i = 1; i < line.size(); ++i) {
      const Vec2 a = line[i - 1], ab = line[i] - a;
      const double t = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-300), 0.0, 1.0);
      best = std::min(best, distance(p, a + ab * t));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace burin::test
