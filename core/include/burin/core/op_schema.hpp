// The registry of a shape's operations (docs/operations.md): every op's name, its fields (key,
// kind, range, required, default, help, command-line flag) and the handler that replays it. The
// one place these facts live: replay checks an op's keys and ranges against it, `burin shape`
// builds its sub-commands and options from it, and docs/operations.md's field tables are
// generated from it (scripts/gen-op-docs.sh; the docs.op-fields test fails when they differ).
#pragma once
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace burin::core {
struct HatchingShape;
}

namespace burin::core::ops {

class OpReader;
struct OpContext;
using OpHandler = void (*)(const OpReader&, const OpContext&, std::vector<HatchingShape>&);

enum class FieldKind {
  number,       // finite number in [lo, hi]
  integer,      // whole number in [lo, hi]
  choice,       // one of `choices`
  path,         // file path (relative to the scene file), or for tone a data: URI
  words,        // array of names
  boolean,      // true | false
  point,        // [x, y] mm
  pair,         // [a, b], each in [lo, hi]
  points,       // [[x, y], ...] mm: a stroke or a curve
  points_list,  // [[[x, y], ...], ...]: several strokes
  table,        // rows of numbers in [lo, hi]
};

struct FieldSpec {
  const char* key;
  FieldKind kind;
  double lo = 0;
  double hi = std::numeric_limits<double>::infinity();
  bool required = false;
  // The default when it is a constant: replay reads it from here (OpReader::number, integer and
  // pair fall back to it; a pair's is [d, d]) and the docs print it. NaN = none.
  double number_default = std::numeric_limits<double>::quiet_NaN();
  // The default in words where it is not (only) a constant; "{}" stands for number_default
  // ("the shape's spacing, else {}"). "" with a number_default: the number alone.
  const char* fallback = "";
  const char* help = "";
  std::vector<const char*> choices = {};
  // The `burin shape` option: nullptr derives "--" + key with '-' for '_'; "" = file only.
  const char* flag = nullptr;
};

struct OpSpec {
  const char* name;
  const char* alias;  // hyphenated sub-command alias, "" = none
  const char* description;
  std::vector<FieldSpec> fields;
  const char* example;  // a `burin shape` command line
  OpHandler handler;
  bool creates() const { return std::string_view(name).rfind("create_", 0) == 0; }
  const FieldSpec* field(std::string_view key) const;
};

// Every op, in the order `burin shape --help` and the docs list them.
const std::vector<OpSpec>& op_registry();
const OpSpec* find_op(std::string_view name);
std::string op_names_sorted();  // "barrier, blend, ...": for messages

// The command-line flag of a field ("" when it is set in the scene file only).
std::string field_flag(const FieldSpec& f);
// A field's default as the docs state it: fallback with number_default in place of "{}", or
// number_default alone ("[d, d]" for a pair); "" = none.
std::string field_default_text(const FieldSpec& f);
bool has_number_default(const FieldSpec& f);
// What a field accepts, for messages and docs: "number >= 0.05", "one of bbox | canvas", ...
std::string field_kind_text(const FieldSpec& f);

// The field tables of docs/operations.md (markdown, one table per op).
std::string op_fields_markdown();

}  // namespace burin::core::ops
