// Checked accessors for the scene loader: each wrong value becomes one InputError with the
// file, the JSON pointer and what was expected.
#include <cmath>
#include <cstdio>

#include "burin/base/error.hpp"
#include "scene_json_detail.hpp"

namespace burin::core::scene_json {

namespace {
// JSON pointer escaping (RFC 6901): "~" -> "~0", "/" -> "~1".
std::string escape_key(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}
}  // namespace

At At::operator/(std::string_view key) const {
  return {file, path + "/" + escape_key(key)};
}
At At::operator/(std::size_t index) const {
  return {file, path + "/" + std::to_string(index)};
}
void At::fail(const std::string& what) const {
  throw InputError(*file, path.empty() ? "/" : path, what);
}

std::string type_name(const json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_null()) return "null";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "an unsupported value";
}

void expect_keys(const json& v, const At& at, std::initializer_list<std::string_view> allowed) {
  if (!v.is_object()) at.fail("expected an object, got " + type_name(v));
  for (const auto& [key, value] : v.items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    (at / key).fail("unknown key (expected one of: " + list + ")");
  }
}

const json* find(const json& object, std::string_view key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const json& require(const json& object, const At& at, std::string_view key) {
  const json* v = find(object, key);
  if (!v) at.fail("missing required key \"" + std::string(key) + "\"");
  return *v;
}

double number(const json& v, const At& at) {
  if (!v.is_number()) at.fail("expected a number, got " + type_name(v));
  const double d = v.get<double>();
  // JSON has no NaN/inf, but an overflowing literal such as 1e999 parses to inf.
  if (!std::isfinite(d)) at.fail("expected a finite number (the value overflows)");
  return d;
}

long integer(const json& v, const At& at, long min, long max) {
  const std::string range =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!v.is_number()) at.fail("expected " + range + ", got " + type_name(v));
  const double d = v.get<double>();
  if (!std::isfinite(d) || d != std::floor(d) || d < double(min) || d > double(max))
    at.fail("expected " + range + ", got " + v.dump());
  return static_cast<long>(d);
}

Vec2 point(const json& v, const At& at) {
  if (!v.is_array() || v.size() != 2)
    at.fail("expected a point [x, y] in mm, got " +
            (v.is_array() ? "an array of " + std::to_string(v.size()) : type_name(v)));
  return {number(v[0], at / 0), number(v[1], at / 1)};
}

Polyline polyline(const json& v, const At& at, std::size_t min_points) {
  if (!v.is_array()) at.fail("expected an array of points [[x, y], ...], got " + type_name(v));
  if (v.size() < min_points)
    at.fail("expected at least " + std::to_string(min_points) + " points, got " +
            std::to_string(v.size()));
  Polyline out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    // Fast path without building a JSON pointer; the slow path only to name a bad point.
    const json& p = v[i];
    if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number()) {
      const Vec2 q{p[0].get<double>(), p[1].get<double>()};
      if (std::isfinite(q.x) && std::isfinite(q.y)) {
        out.push_back(q);
        continue;
      }
    }
    out.push_back(point(p, at / i));
  }
  return out;
}

std::vector<Polyline> polylines(const json& v, const At& at, std::size_t min_points) {
  if (!v.is_array())
    at.fail("expected an array of polylines [[[x, y], ...], ...], got " + type_name(v));
  std::vector<Polyline> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(polyline(v[i], at / i, min_points));
  return out;
}

}  // namespace burin::core::scene_json
