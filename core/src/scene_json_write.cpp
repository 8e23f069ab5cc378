// Scene JSON for people to read and diff: objects and lists of curves one item per line, each
// point list on a single line (a pretty-printer would spend four lines on every point).
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string_view>
#include <vector>

#include "burin/core/svg_import.hpp"

namespace burin::core {

namespace {

using nlohmann::json;

bool is_flat(const json& v) {  // numbers, or arrays of numbers: printed on one line
  if (!v.is_array()) return !v.is_object();
  for (const json& e : v)
    if (e.is_object() || (e.is_array() && !e.empty() && e[0].is_array())) return false;
  return true;
}

// Keys in the order docs/scene-format.md lists them; others (none today) after, sorted.
constexpr std::string_view kKeyOrder[] = {
    "burin",   "canvas", "occlusion", "halo",      "shapes",     "op",
    "name",    "pen",    "mask",      "barriers",  "bbox",       "resolution",
    "width",   "height", "spacing",   "direction", "choppiness", "opacity",
    "feather", "step",   "occludes",  "ops"};

std::vector<std::string> ordered_keys(const json& object) {
  std::vector<std::string> keys;
  for (std::string_view k : kKeyOrder)
    if (object.contains(k)) keys.emplace_back(k);
  for (const auto& [k, v] : object.items())
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  return keys;
}

// One line, ", " between items; integral numbers without a ".0".
void write_flat(std::ostream& out, const json& v) {
  if (v.is_array()) {
    out << "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out << ", ";
      write_flat(out, v[i]);
    }
    out << "]";
  } else if (v.is_number_float() && std::fabs(v.get<double>()) < 1e15 &&
             v.get<double>() == std::floor(v.get<double>())) {
    out << static_cast<long long>(v.get<double>());
  } else {
    out << v.dump();
  }
}

void write_value(std::ostream& out, const json& v, int indent) {
  const std::string pad(std::size_t(indent + 2), ' '), close_pad(std::size_t(indent), ' ');
  if (v.is_object() && !v.empty()) {
    out << "{\n";
    const std::vector<std::string> keys = ordered_keys(v);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      out << pad << json(keys[i]).dump() << ": ";
      write_value(out, v[keys[i]], indent + 2);
      out << (i + 1 < keys.size() ? ",\n" : "\n");
    }
    out << close_pad << "}";
  } else if (v.is_array() && !is_flat(v)) {
    out << "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      out << pad;
      write_value(out, v[i], indent + 2);
      out << (i + 1 < v.size() ? ",\n" : "\n");
    }
    out << close_pad << "]";
  } else {
    write_flat(out, v);
  }
}

}  // namespace

void write_scene_json(std::ostream& out, const nlohmann::json& scene) {
  write_value(out, scene, 0);
  out << "\n";
}

}  // namespace burin::core
