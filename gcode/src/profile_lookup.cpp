// Pen and paper look-up in a machine profile; sheets not in the profile come from
// standard_paper() (gcode/src/profile_paper_sizes.cpp) and borrow a device window.
#include <algorithm>
#include <stdexcept>

#include "burin/base/error.hpp"
#include "burin/gcode/profile.hpp"

namespace burin {
namespace {

bool holds(const PaperProfile& outer, const PaperProfile& inner) {
  constexpr double kSlack = 0.5;  // mm: Letter in an A4 slot counts, a nominal size rounds
  const double lo = std::min(outer.width, outer.height), hi = std::max(outer.width, outer.height);
  return std::min(inner.width, inner.height) <= lo + kSlack &&
         std::max(inner.width, inner.height) <= hi + kSlack;
}

// HPGL: the hard-clip window depends on the sheet the device is set up for, so a sheet the
// profile does not list takes the window of the smallest listed sheet that holds it (else of
// the largest), laid with its long side along the window's long side.
void borrow_window(PaperProfile& sheet, const std::vector<PaperProfile>& papers) {
  const PaperProfile* best = nullptr;
  auto area = [](const PaperProfile& p) { return p.width * p.height; };
  for (const PaperProfile& p : papers) {
    if (!best) {
      best = &p;
      continue;
    }
    const bool p_holds = holds(p, sheet), best_holds = holds(*best, sheet);
    if (p_holds != best_holds ? p_holds : (p_holds ? area(p) < area(*best) : area(p) > area(*best)))
      best = &p;
  }
  if (!best) return;
  sheet.hpgl_x_min = best->hpgl_x_min, sheet.hpgl_x_max = best->hpgl_x_max;
  sheet.hpgl_y_min = best->hpgl_y_min, sheet.hpgl_y_max = best->hpgl_y_max;
  const bool window_wide =
      best->hpgl_x_max - best->hpgl_x_min >= best->hpgl_y_max - best->hpgl_y_min;
  sheet.hpgl_rotate = sheet.width != sheet.height && window_wide != (sheet.width > sheet.height);
}

}  // namespace

const PenProfile& MachineProfile::pen(int number) const {
  for (const PenProfile& p : pens)
    if (p.number == number) return p;
  if (pens.empty()) throw std::logic_error("machine profile has no pens");
  return pens.front();
}

PaperProfile MachineProfile::paper(const std::string& paper_name) const {
  for (const PaperProfile& p : papers)
    if (p.name == paper_name) return p;
  if (std::optional<PaperProfile> sheet = standard_paper(paper_name)) {
    if (dialect == Dialect::hpgl) borrow_window(*sheet, papers);
    return *sheet;
  }
  std::string known;
  for (const PaperProfile& p : papers) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError(source, "paper \"" + paper_name + "\"",
                   "unknown paper size for machine " + name + " (the profile has: " + known +
                       "; also A0..A10, B0..B10, Letter, Legal, Tabloid, each with an optional "
                       "-landscape, or WxHmm such as 300x200mm)");
}

}  // namespace burin
