// Width, spacing and direction fields of a shape: uniform values or grids, resampled to the
// shape's resolution by bilinear interpolation at cell centres.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "scene_json_detail.hpp"

namespace burin::core::scene_json {

namespace {

// Reads {"cols": C, "rows": R, <values_key>: [...]} and checks the size; returns C, R.
std::pair<int, int> grid_header(const json& v, const At& at, std::string_view values_key) {
  expect_keys(v, at, {"cols", "rows", values_key});
  const long cols = integer(require(v, at, "cols"), at / "cols", 1, kMaxGridCells);
  const long rows = integer(require(v, at, "rows"), at / "rows", 1, kMaxGridCells);
  if (cols * rows > kMaxGridCells)
    at.fail("grid of " + std::to_string(cols) + " x " + std::to_string(rows) +
            " cells exceeds the limit of " + std::to_string(kMaxGridCells) + " cells");
  const json& values = require(v, at, values_key);
  if (!values.is_array()) (at / values_key).fail("expected an array, got " + type_name(values));
  if (values.size() != std::size_t(cols * rows))
    (at / values_key)
        .fail("expected cols x rows = " + std::to_string(cols * rows) + " entries, got " +
              std::to_string(values.size()));
  return {int(cols), int(rows)};
}

// Bilinear sample of a source grid at the centre of target cell (c, r).
template <class T, class Lerp>
T sample_centre(const Grid<T>& g, int cols, int rows, int c, int r, Lerp lerp) {
  const double x = std::clamp((c + 0.5) / cols * g.cols - 0.5, 0.0, g.cols - 1.0);
  const double y = std::clamp((r + 0.5) / rows * g.rows - 0.5, 0.0, g.rows - 1.0);
  const int x0 = int(x), y0 = int(y);
  const int x1 = std::min(x0 + 1, g.cols - 1), y1 = std::min(y0 + 1, g.rows - 1);
  const double fx = x - x0, fy = y - y0;
  return lerp(lerp(g.at(x0, y0), g.at(x1, y0), fx), lerp(g.at(x0, y1), g.at(x1, y1), fx), fy);
}

template <class T, class Lerp>
Grid<T> resample_grid(const Grid<T>& g, int cols, int rows, Lerp lerp) {
  if (g.cols == cols && g.rows == rows) return g;
  Grid<T> out(cols, rows, T{});
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) out.at(c, r) = sample_centre(g, cols, rows, c, r, lerp);
  return out;
}

}  // namespace

ScalarGrid resample(const ScalarGrid& g, int cols, int rows) {
  return resample_grid(g, cols, rows, [](double a, double b, double t) { return a + (b - a) * t; });
}

TensorGrid resample(const TensorGrid& g, int cols, int rows) {
  return resample_grid(g, cols, rows, [](Tensor a, Tensor b, double t) {
    return Tensor{a.xx + (b.xx - a.xx) * t, a.xy + (b.xy - a.xy) * t, a.yy + (b.yy - a.yy) * t};
  });
}

ScalarGrid scalar_field(const json& v, const At& at, int cols, int rows, double min_value,
                        const char* unit) {
  // The upper bound keeps every derived length finite (a width of 1e308 gave "inf" output).
  auto checked = [&](const json& item, const At& where) {
    const double d = number(item, where);
    if (d < min_value)
      where.fail("expected a value >= " + format_short(min_value) + " " + unit + ", got " +
                 format_short(d));
    if (d > kMaxLength)
      where.fail("expected a value <= " + format_short(kMaxLength) + " " + unit + ", got " +
                 format_short(d));
    return d;
  };
  if (v.is_number()) return ScalarGrid(cols, rows, checked(v, at));
  if (!v.is_object())
    at.fail(std::string("expected a number (") + unit +
            ") or a grid {\"cols\", \"rows\", \"values\"}, got " + type_name(v));
  const auto [gc, gr] = grid_header(v, at, "values");
  ScalarGrid g(gc, gr, 0.0);
  const json& values = v["values"];
  for (std::size_t i = 0; i < values.size(); ++i)
    g.values[i] = values[i].is_number() && std::isfinite(values[i].get<double>()) &&
                          values[i].get<double>() >= min_value &&
                          values[i].get<double>() <= kMaxLength
                      ? values[i].get<double>()
                      : checked(values[i], at / "values" / i);  // names the bad value
  return resample(g, cols, rows);
}

Tensor tensor_of_direction(Vec2 u) {
  return {u.x * u.x, u.x * u.y, u.y * u.y};
}

TensorGrid direction_field(const json& v, const At& at, int cols, int rows) {
  if (v.is_number()) {
    // Counter-clockwise as seen on the page; the page's y axis points down.
    const double degrees = number(v, at);
    if (std::abs(degrees) > kMaxDegrees)
      at.fail("expected degrees from -" + format_short(kMaxDegrees) + " to " +
              format_short(kMaxDegrees) + ", got " + format_short(degrees));
    const double a = degrees * std::numbers::pi / 180.0;
    return TensorGrid(cols, rows, tensor_of_direction({std::cos(a), -std::sin(a)}));
  }
  if (v.is_array()) {
    const Vec2 d = point(v, at);
    const double len = length(d);
    if (!(len > 1e-12) || !std::isfinite(len))
      at.fail("expected a non-zero direction vector [dx, dy] of finite length");
    return TensorGrid(cols, rows, tensor_of_direction(d * (1.0 / len)));
  }
  if (!v.is_object())
    at.fail(
        "expected degrees, a vector [dx, dy] or a grid {\"cols\", \"rows\", \"tensors\"}, got " +
        type_name(v));
  const auto [gc, gr] = grid_header(v, at, "tensors");
  TensorGrid g(gc, gr, Tensor{});
  const json& tensors = v["tensors"];
  for (std::size_t i = 0; i < tensors.size(); ++i) {
    const At where = at / "tensors" / i;
    const json& t = tensors[i];
    if (!t.is_array() || t.size() != 3)
      where.fail("expected a structure tensor [xx, xy, yy], got " + type_name(t));
    const Tensor s{number(t[0], where / 0), number(t[1], where / 1), number(t[2], where / 2)};
    // A structure tensor is positive semi-definite and, to give a direction, non-zero.
    // Squares of the entries must stay finite (eigenvectors are taken from them).
    if (s.xx < 0 || s.yy < 0 || !(s.xx + s.yy > 1e-12) ||
        !std::isfinite(s.xx * s.xx + 2 * s.xy * s.xy + s.yy * s.yy))
      where.fail(
          "expected a non-zero positive semi-definite tensor (xx >= 0, yy >= 0) of moderate "
          "size");
    g.values[i] = s;
  }
  return resample(g, cols, rows);
}

}  // namespace burin::core::scene_json
