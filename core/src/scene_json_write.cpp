// Scene JSON for people to read and diff: objects and lists of curves one item per line, each
// point list on a single line (a pretty-printer would spend four lines on every point).
#include <nlohmann/json.hpp>
#include <ostream>

#include "burin/core/svg_import.hpp"

namespace burin {

namespace {

using nlohmann::json;

bool is_flat(const json& v) {  // numbers, or arrays of numbers: printed on one line
  if (!v.is_array()) return !v.is_object();
  for (const json& e : v)
    if (e.is_object() || (e.is_array() && !e.empty() && e[0].is_array())) return false;
  return true;
}

void write_value(std::ostream& out, const json& v, int indent) {
  const std::string pad(std::size_t(indent + 2), ' '), close_pad(std::size_t(indent), ' ');
  if (v.is_object() && !v.empty()) {
    out << "{\n";
    std::size_t i = 0;
    for (const auto& [key, value] : v.items()) {
      out << pad << json(key).dump() << ": ";
      write_value(out, value, indent + 2);
      out << (++i < v.size() ? ",\n" : "\n");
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
    // One line; nlohmann's default separators have no spaces, ours match the format's examples.
    std::string s = v.dump();
    std::string spaced;
    bool in_string = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '"' && (i == 0 || s[i - 1] != '\\')) in_string = !in_string;
      spaced += s[i];
      if (!in_string && s[i] == ',') spaced += ' ';
    }
    out << spaced;
  }
}

}  // namespace

void write_scene_json(std::ostream& out, const nlohmann::json& scene) {
  write_value(out, scene, 0);
  out << "\n";
}

}  // namespace burin
