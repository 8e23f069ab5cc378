// vpype-compatible SVG: one top-level Inkscape layer per pen, stroke width = nib width, mm.
#include <ostream>

#include "burin/base/number_format.hpp"
#include "burin/gcode/writers.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {

void write_plan_svg(const Plan& plan, const MachineProfile& machine, std::ostream& out) {
  const PaperProfile paper = effective_placement(plan.placement, machine).paper;
  const std::string w = format_fixed(paper.width, 3), h = format_fixed(paper.height, 3);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\""
      << w << "mm\" height=\"" << h << "mm\" viewBox=\"0 0 " << w << " " << h << "\">\n";
  int pen = -1;
  for (const PenPath& p : plan.paths) {
    if (p.points.empty()) continue;
    if (p.pen != pen) {
      if (pen != -1) out << "</g>\n";
      pen = p.pen;
      const PenProfile& profile = machine.pen(pen);
      out << "<g inkscape:groupmode=\"layer\" inkscape:label=\"pen " << pen << "\" id=\"layer"
          << pen << "\" fill=\"none\" stroke=\"" << profile.colour << "\" stroke-width=\""
          << format_fixed(profile.nib_width, 3)
          << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    }
    out << "<path d=\"M" << format_fixed(p.points[0].x, 3) << "," << format_fixed(p.points[0].y, 3);
    if (p.points.size() == 1) out << "h0";  // a dot still shows with round caps
    for (std::size_t k = 1; k < p.points.size(); ++k)
      out << (k == 1 ? " L" : " ") << format_fixed(p.points[k].x, 3) << ","
          << format_fixed(p.points[k].y, 3);
    out << "\" data-mark=\"" << p.mark << "\"/>\n";
  }
  if (pen != -1) out << "</g>\n";
  out << "</svg>\n";
}

}  // namespace burin::gcode
