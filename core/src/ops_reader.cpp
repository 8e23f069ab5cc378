// Checked reads of an op's fields (ops_reader.hpp).
#include "ops_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "burin/base/error.hpp"
#include "burin/core/mask_boolean.hpp"

namespace burin::core::ops {

using nlohmann::json;

namespace {

std::string format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string range_text(double lo, double hi) {
  if (std::isinf(hi)) return ">= " + format(lo);
  return "in [" + format(lo) + ", " + format(hi) + "]";
}

}  // namespace

std::string describe(const json& v) {
  if (v.is_number()) return "the number " + v.dump();
  if (v.is_string()) return "the string " + v.dump();
  if (v.is_array()) return "an array of " + std::to_string(v.size());
  return v.type_name();
}

OpReader::OpReader(const json& op, const std::string& file, std::string path)
    : op_(op), file_(file), path_(std::move(path)) {
  if (!op_.is_object())
    fail_at(path_, "expected an operation object {\"op\": ...}, got " + describe(op_));
  const auto it = op_.find("op");
  if (it == op_.end() || !it->is_string())
    fail_at(path_ + "/op", "expected the operation name as a string");
  name_ = it->get<std::string>();
}

void OpReader::fail_at(const std::string& place, const std::string& what) const {
  throw InputError(file_, place, what);
}

void OpReader::fail(const char* key, const std::string& what) const {
  fail_at(*key ? path_ + "/" + key : path_, name_ + ": " + what);
}

bool OpReader::has(const char* key) const {
  return op_.contains(key);
}

const json& OpReader::require(const char* key) const {
  const auto it = op_.find(key);
  if (it == op_.end()) fail("", std::string("missing field \"") + key + "\"");
  return *it;
}

double OpReader::number(const char* key, double lo, double hi) const {
  const json& v = require(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    fail(key, "expected a number " + range_text(lo, hi) + ", got " + describe(v));
  const double d = v.get<double>();
  if (d < lo || d > hi) fail(key, "expected a number " + range_text(lo, hi) + ", got " + format(d));
  return d;
}

long OpReader::integer(const char* key, long lo, long hi) const {
  const json& v = require(key);
  if (!v.is_number_integer() || v.get<long>() < lo || v.get<long>() > hi)
    fail(key, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "], got " + describe(v));
  return v.get<long>();
}

std::array<double, 2> OpReader::pair(const char* key, double lo, double hi) const {
  const json& v = require(key);
  const std::string expected = "expected [a, b] with numbers " + range_text(lo, hi);
  if (!v.is_array() || v.size() != 2) fail(key, expected + ", got " + describe(v));
  std::array<double, 2> out{};
  for (std::size_t i = 0; i < 2; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()) || v[i].get<double>() < lo ||
        v[i].get<double>() > hi)
      fail_at(path_ + "/" + key + "/" + std::to_string(i),
              name_ + ": " + expected + ", got " + describe(v[i]));
    out[i] = v[i].get<double>();
  }
  return out;
}

std::vector<std::vector<double>> OpReader::table(const char* key, double lo, double hi) const {
  const json& v = require(key);
  const std::string expected =
      "expected an array of equally long rows of numbers " + range_text(lo, hi);
  if (!v.is_array() || v.empty() || !v[0].is_array() || v[0].empty())
    fail(key, expected + ", got " + describe(v));
  std::vector<std::vector<double>> rows;
  for (std::size_t r = 0; r < v.size(); ++r) {
    const std::string at = path_ + "/" + key + "/" + std::to_string(r);
    if (!v[r].is_array() || v[r].size() != v[0].size())
      fail_at(at, name_ + ": " + expected + " (row 0 has " + std::to_string(v[0].size()) +
                      "), got " + describe(v[r]));
    rows.emplace_back();
    for (std::size_t c = 0; c < v[r].size(); ++c) {
      const json& x = v[r][c];
      if (!x.is_number() || !std::isfinite(x.get<double>()) || x.get<double>() < lo ||
          x.get<double>() > hi)
        fail_at(at + "/" + std::to_string(c), name_ + ": " + expected + ", got " + describe(x));
      rows.back().push_back(x.get<double>());
    }
  }
  return rows;
}

std::string OpReader::text(const char* key) const {
  const json& v = require(key);
  if (!v.is_string() || v.get<std::string>().empty())
    fail(key, "expected a non-empty string, got " + describe(v));
  return v.get<std::string>();
}

std::string OpReader::choice_in(const char* key, const std::vector<const char*>& options) const {
  const json& v = require(key);
  std::string list;
  for (const char* o : options) {
    if (v.is_string() && v.get<std::string>() == o) return o;
    list += std::string(list.empty() ? "" : " | ") + o;
  }
  fail(key, "expected one of " + list + ", got " + describe(v));
}

const FieldSpec& OpReader::field(const char* key) const {
  const FieldSpec* f = spec_ != nullptr ? spec_->field(key) : nullptr;
  if (f == nullptr)
    throw std::logic_error(name_ + ": field \"" + key + "\" not in the op registry");
  return *f;
}

void OpReader::allow_only() const {
  if (spec_ == nullptr) throw std::logic_error(name_ + ": no op registry entry bound");
  for (const auto& item : op_.items()) {
    const std::string& key = item.key();  // not a structured binding: clang 14 can't capture one
    if (key == "op" || spec_->field(key) != nullptr) continue;
    std::string known;
    for (const FieldSpec& f : spec_->fields)
      known += std::string(known.empty() ? "" : ", ") + f.key;
    fail_at(path_ + "/" + key, name_ + ": unknown field (expected one of: " + known + ")");
  }
}

double OpReader::number(const char* key) const {
  const FieldSpec& f = field(key);
  if (!has(key) && has_number_default(f)) return f.number_default;
  return number(key, f.lo, f.hi);
}

double OpReader::number_default(const char* key) const {
  const FieldSpec& f = field(key);
  if (!has_number_default(f))
    throw std::logic_error(name_ + ": field \"" + key + "\" has no number_default in the registry");
  return f.number_default;
}

double OpReader::number_or(const char* key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

long OpReader::integer(const char* key) const {
  const FieldSpec& f = field(key);
  if (!has(key) && has_number_default(f)) return long(f.number_default);
  return integer(key, long(f.lo), long(f.hi));
}

std::array<double, 2> OpReader::pair(const char* key) const {
  const FieldSpec& f = field(key);
  if (!has(key) && has_number_default(f)) return {f.number_default, f.number_default};
  return pair(key, f.lo, f.hi);
}

std::string OpReader::choice(const char* key) const {
  const FieldSpec& f = field(key);
  if (!has(key))
    for (const char* c : f.choices)
      if (std::string_view(f.fallback) == c) return c;  // the registry's default choice
  return choice_in(key, f.choices);
}

std::vector<std::vector<double>> OpReader::table(const char* key) const {
  const FieldSpec& f = field(key);
  return table(key, f.lo, f.hi);
}

Polyline OpReader::read_points(const json& v, const std::string& place) const {
  if (!v.is_array())
    fail_at(place, name_ + ": expected an array of [x, y] points in mm, got " + describe(v));
  Polyline out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const json& p = v[i];
    const bool ok = p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number() &&
                    std::isfinite(p[0].get<double>()) && std::isfinite(p[1].get<double>());
    if (!ok)
      fail_at(place + "/" + std::to_string(i),
              name_ + ": expected a point [x, y] in mm, got " + describe(p));
    out.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return out;
}

Vec2 OpReader::point(const char* key) const {
  const Polyline p = read_points(json::array({require(key)}), path_ + "/" + key);
  return p.front();
}

namespace {
double polyline_length(const Polyline& s) {
  double total = 0;
  for (std::size_t i = 1; i < s.size(); ++i) total += distance(s[i - 1], s[i]);
  return total;
}
}  // namespace

Polyline OpReader::stroke(const char* key) const {
  Polyline s = read_points(require(key), path_ + "/" + key);
  if (s.size() < 2 || !(polyline_length(s) > 0))
    fail(key, "expected a stroke of at least 2 distinct points [[x, y], ...] in mm");
  return s;
}

Polyline OpReader::closed_curve(const char* key) const {
  Polyline c = read_points(require(key), path_ + "/" + key);
  const std::string problem = closed_curve_problem(c);
  if (!problem.empty()) fail(key, problem);
  return c;
}

std::vector<Polyline> OpReader::strokes(const char* key, std::size_t min_count) const {
  const json& v = require(key);
  if (!v.is_array() || v.size() < min_count)
    fail(key, "expected an array of at least " + std::to_string(min_count) +
                  " strokes [[[x, y], ...], ...], got " + describe(v));
  std::vector<Polyline> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string place = path_ + "/" + key + "/" + std::to_string(i);
    Polyline s = read_points(v[i], place);
    if (s.size() < 2 || !(polyline_length(s) > 0))
      fail_at(place, name_ + ": expected a stroke of at least 2 distinct points");
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace burin::core::ops
