// Private to the writers: resolve the paper and refuse a plan that does not fit.
#pragma once
#include <stdexcept>
#include <string>

#include "burin/base/error.hpp"
#include "burin/gcode/writers.hpp"

namespace burin::gcode {

inline PaperProfile paper_that_fits(const Plan& plan, const MachineProfile& machine,
                                    Dialect dialect) {
  const PaperProfile paper = effective_placement(plan.placement, machine).paper;
  if (machine.dialect != dialect)
    throw InputError(machine.source, "machine.dialect",
                     std::string(writer_status_description(WriterStatus::wrong_dialect)) + ": " +
                         machine.name + " is " + machine.dialect_part().key());
  std::string message;
  const WriterStatus status = check_plan_fits(plan, machine, &message);
  if (status != WriterStatus::ok) throw std::runtime_error("refusing to plot: " + message);
  return paper;
}

}  // namespace burin::gcode
