// Synthetic hatching-like marks and profiles for the plan and writer tests.
#pragma once
#include <string>
#include <vector>

#include "burin/core/mark.hpp"
#include "burin/gcode/placement.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/machine/profile.hpp"
#include "random_paths.hpp"

namespace burin::test {

using namespace burin::gcode;  // fixtures of the planner's tests

// Rows of slanted tapered strokes across a box, alternating pens when two_pens.
inline std::vector<core::Mark> hatching_marks(int rows, int per_row, double x0, double y0, double w,
                                              double h, bool two_pens, std::uint64_t seed = 3) {
  Lcg rng(seed);
  std::vector<core::Mark> marks;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < per_row; ++c) {
      const double x = x0 + (c + 0.2 * rng.uniform()) * w / per_row;
      const double y = y0 + (r + 0.5) * h / rows;
      const double len = 0.7 * w / per_row;
      core::Mark m = tapered_mark({x, y}, {x + len, y + 0.3 * len}, 0.2 + 1.2 * rng.uniform(), 24,
                                  0.5 * rng.uniform(), 1.5);
      m.pen = two_pens && (r + c) % 3 == 0 ? 2 : 1;
      m.shape = "test";
      marks.push_back(std::move(m));
    }
  return marks;
}

// Planned on the named sheet of the profile, where the marks are (no layout options).
inline Plan plan_on(const std::vector<core::Mark>& marks, const MachineProfile& m,
                    const std::string& paper, const PlanOptions& options = PlanOptions{}) {
  Placement placement = unplaced(m, m.paper(paper));
  placement.ink = ink_box(marks);
  return plan_marks(marks, m, options, placement);
}

inline MachineProfile profile(const std::string& extra_machine_keys) {
  const bool own_travel = extra_machine_keys.find("travel_x") != std::string::npos;
  return parse_machine_profile(
      "[machine]\nname = \"test\"\ntravel_y = 320\n" +
          std::string(own_travel ? "" : "travel_x = 300\n") + extra_machine_keys +
          "\n[[pen]]\nnumber = 1\nnib_width = 0.3\n[[pen]]\nnumber = 2\nnib_width = 0.5\n"
          "colour = \"#ff0000\"\n[[paper]]\nname = \"A4\"\nwidth = 210\nheight = 297\n",
      "test.toml");
}

}  // namespace burin::test
