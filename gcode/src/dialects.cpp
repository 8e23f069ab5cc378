// The planning layer's dialect registry: the one place it chooses by dialect. No `default`:
// a new Dialect enumerator is a -Wswitch error here until its DialectWriter exists.
#include <cstdlib>

#include "burin/gcode/dialect_writer.hpp"
#include "writer_parts.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {

const DialectWriter& dialect_writer(Dialect dialect) {
  switch (dialect) {
    case Dialect::grbl:
      return grbl_writer();
    case Dialect::hpgl:
      return hpgl_writer();
    case Dialect::ebb:
      return ebb_writer();
  }
  std::abort();  // not an enumerator: a corrupted value
}

std::vector<OutputLine> write_job(const Plan& plan, const MachineProfile& m) {
  return dialect_writer(m.dialect).write(plan, m);
}

}  // namespace burin::gcode
