// SVG transform lists (SVG 1.1 section 7.6): matrix, translate, scale, rotate, skewX, skewY.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "svg_geometry.hpp"

namespace burin::core::svg {

Affine Affine::operator*(const Affine& o) const {
  return {a * o.a + c * o.b, b * o.a + d * o.b,     a * o.c + c * o.d,
          b * o.c + d * o.d, a * o.e + c * o.f + e, b * o.e + d * o.f + f};
}

double Affine::max_scale() const {
  // Largest singular value of [a c; b d].
  const double p = a * a + b * b + c * c + d * d, q = a * d - b * c;
  return std::sqrt(std::max(0.0, (p + std::sqrt(std::max(0.0, p * p - 4 * q * q))) / 2));
}

namespace {

bool is_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == ',';
}

Affine from_call(std::string_view name, const std::vector<double>& v) {
  auto need = [&](std::size_t lo, std::size_t hi) {
    if (v.size() < lo || v.size() > hi)
      throw SvgSyntaxError("transform " + std::string(name) + "() takes " + std::to_string(lo) +
                           (lo == hi ? "" : " to " + std::to_string(hi)) + " numbers, got " +
                           std::to_string(v.size()));
  };
  const double rad = std::numbers::pi / 180;
  if (name == "matrix") {
    need(6, 6);
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
  }
  if (name == "translate") {
    need(1, 2);
    return {1, 0, 0, 1, v[0], v.size() > 1 ? v[1] : 0};
  }
  if (name == "scale") {
    need(1, 2);
    return {v[0], 0, 0, v.size() > 1 ? v[1] : v[0], 0, 0};
  }
  if (name == "rotate") {
    if (v.size() != 1 && v.size() != 3)
      throw SvgSyntaxError("transform rotate() takes 1 or 3 numbers, got " +
                           std::to_string(v.size()));
    const double cs = std::cos(v[0] * rad), sn = std::sin(v[0] * rad);
    const Affine r{cs, sn, -sn, cs, 0, 0};
    if (v.size() == 1) return r;
    return Affine{1, 0, 0, 1, v[1], v[2]} * r * Affine{1, 0, 0, 1, -v[1], -v[2]};
  }
  if (name == "skewX") {
    need(1, 1);
    return {1, 0, std::tan(v[0] * rad), 1, 0, 0};
  }
  if (name == "skewY") {
    need(1, 1);
    return {1, std::tan(v[0] * rad), 0, 1, 0, 0};
  }
  throw SvgSyntaxError("unknown transform \"" + std::string(name) + "\"");
}

}  // namespace

Affine parse_transform(std::string_view text) {
  Affine m;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i == text.size()) return m;
    const std::size_t name_start = i;
    while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
    const std::string_view name = text.substr(name_start, i - name_start);
    while (i < text.size() && is_space(text[i])) ++i;
    if (name.empty() || i == text.size() || text[i] != '(')
      throw SvgSyntaxError("malformed transform \"" + std::string(text) + "\"");
    const std::size_t close = text.find(')', i);
    if (close == std::string_view::npos)
      throw SvgSyntaxError("transform \"" + std::string(text) + "\" lacks a ')'");
    const std::vector<double> args = parse_number_list(text.substr(i + 1, close - i - 1));
    m = m * from_call(name, args);  // later transforms apply first (nearer the element)
    i = close + 1;
  }
}

}  // namespace burin::core::svg
