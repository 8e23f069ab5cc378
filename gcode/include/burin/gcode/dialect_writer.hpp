// The planning layer's part of a dialect (machine/dialect.hpp tells the whole unit): the job
// writer, the time estimate and the check that the ink is within the machine's reach.
// Every dialect implements all of it; gcode/src/dialects.cpp is this layer's one switch.
#pragma once
#include <string>
#include <vector>

#include "burin/gcode/penpath.hpp"
#include "burin/machine/dialect.hpp"
#include "burin/machine/output_line.hpp"
#include "burin/machine/profile.hpp"

namespace burin::gcode {

enum class WriterStatus : int;

class DialectWriter {
 public:
  virtual ~DialectWriter() = default;
  virtual Dialect dialect() const = 0;
  // The job, every line with its meaning (machine/output_line.hpp), on the plan's sheet.
  // Throws std::runtime_error("refusing to plot: ...") when the plan does not fit, InputError
  // for a profile of another dialect.
  virtual std::vector<OutputLine> write(const Plan& plan, const MachineProfile& m) const = 0;
  // Plot time in seconds on this machine.
  virtual double estimate_seconds(const Plan& plan, const MachineProfile& m) const = 0;
  // The ink's bounding box, mapped to machine units, against the machine's reach on the
  // sheet (travel, device window). ok, or the status with *message saying by how much.
  virtual WriterStatus check_reach(const machine::MachineBox& ink, const MachineProfile& m,
                                   const PaperProfile& paper, std::string* message) const = 0;
  // Whether the machine can draw width as pen pressure (Z depth), e.g. `--pressure`; and
  // whether any machine of the dialect can (the write command then offers --pressure).
  virtual bool supports_pressure(const MachineProfile& m) const = 0;
  virtual bool pressure_possible() const = 0;
};

// This layer's registry: one switch (gcode/src/dialects.cpp).
const DialectWriter& dialect_writer(Dialect dialect);

// The job in the profile's own dialect: dialect_writer(m.dialect).write(plan, m).
std::vector<OutputLine> write_job(const Plan& plan, const MachineProfile& m);

}  // namespace burin::gcode
