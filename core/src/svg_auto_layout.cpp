// Marks of an auto-mode drawing mapped back into it (burin/core/svg_auto_layout.hpp).
#include "burin/core/svg_auto_layout.hpp"

#include <pugixml.hpp>

#include <cctype>
#include <cmath>
#include <map>

#include "burin/base/error.hpp"
#include "svg_document.hpp"

namespace burin::core {

namespace svg {

SvgLayout layout_to_user_units(const Affine& m, const std::string& source) {
  const double det = m.a * m.d - m.b * m.c;
  if (!(std::abs(det) > 0))
    throw InputError(source, "<svg>", "its transform flattens the drawing to a line or a point");
  SvgLayout out;
  out.a = m.d / det, out.b = -m.b / det, out.c = -m.c / det, out.d = m.a / det;
  out.e = -(out.a * m.e + out.c * m.f), out.f = -(out.b * m.e + out.d * m.f);
  return out;
}

}  // namespace svg

namespace {

// The element names auto mode gives shapes (label, else id) to the elements' ids; the first
// element in document order wins where two share a label.
void index_names(const pugi::xml_node& el, std::map<std::string, std::string>& ids) {
  for (pugi::xml_node k = el.first_child(); k; k = k.next_sibling()) {
    if (k.type() != pugi::node_element) continue;
    const std::string id = k.attribute("id").value();
    if (!id.empty()) {
      const std::string label = k.attribute("inkscape:label").value();
      ids.emplace(label.empty() ? id : label, id);
    }
    index_names(k, ids);
  }
}

std::string id_named(std::string name, const std::map<std::string, std::string>& ids) {
  if (const auto it = ids.find(name); it != ids.end()) return it->second;
  // A crosshatch layer "name#k" of the element "name".
  const std::size_t hash = name.find_last_of('#');
  if (hash != std::string::npos && hash + 1 < name.size()) {
    bool digits = true;
    for (std::size_t i = hash + 1; i < name.size(); ++i)
      digits = digits && std::isdigit(static_cast<unsigned char>(name[i]));
    if (digits) name.resize(hash);
  }
  const auto it = ids.find(name);
  return it == ids.end() ? std::string() : it->second;
}

}  // namespace

SvgLayout svg_auto_layout(const std::string& text, const std::string& source, const Scene& scene) {
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size()))
    throw InputError(source, "", "not readable as XML");
  const pugi::xml_node root = doc.document_element();
  SvgLayout out;
  try {
    out = svg::layout_to_user_units(svg::document_frame(root).to_mm, source);
  } catch (const svg::SvgSyntaxError& e) {
    throw InputError(source, "<svg>", e.what());
  }
  std::map<std::string, std::string> ids;
  index_names(root, ids);
  for (const HatchingShape& s : scene.shapes) out.shape_ids.push_back(id_named(s.name, ids));
  static const std::string kStroke = "stroke ";  // svg_auto.cpp names a stroke's lines so
  for (const PenLine& l : scene.lines)
    out.shape_ids.push_back(
        id_named(l.name.rfind(kStroke, 0) == 0 ? l.name.substr(kStroke.size()) : l.name, ids));
  return out;
}

}  // namespace burin::core
