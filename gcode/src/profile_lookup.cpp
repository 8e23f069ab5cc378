#include <stdexcept>

#include "burin/base/error.hpp"
#include "burin/gcode/profile.hpp"

namespace burin {

const PenProfile& MachineProfile::pen(int number) const {
  for (const PenProfile& p : pens)
    if (p.number == number) return p;
  if (pens.empty()) throw std::logic_error("machine profile has no pens");
  return pens.front();
}

const PaperProfile& MachineProfile::paper(const std::string& paper_name) const {
  for (const PaperProfile& p : papers)
    if (p.name == paper_name) return p;
  std::string known;
  for (const PaperProfile& p : papers) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError(source, "paper \"" + paper_name + "\"",
                   "unknown paper size for machine " + name + " (known: " + known + ")");
}

}  // namespace burin
