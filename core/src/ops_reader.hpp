// Internal to the ops recipe (ops_*.cpp): checked reads of one op's JSON fields. Every wrong
// value becomes one InputError naming the file, "<ops path>/<index>/<field>" and what was
// expected.
#pragma once
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/core/op_schema.hpp"

namespace burin::core::ops {

inline constexpr long kMaxGridCells = 4'000'000;  // same limit as the scene loader
inline constexpr double kMinSpacing = 0.05;       // mm, as the scene loader

class OpReader {
 public:
  // `path`: JSON pointer of the op itself ("/shapes/0/ops/3").
  OpReader(const nlohmann::json& op, const std::string& file, std::string path);

  const std::string& name() const { return name_; }
  const nlohmann::json& raw() const { return op_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool has(const char* key) const;
  [[noreturn]] void fail(const char* key, const std::string& what) const;  // key "" = the op

  // The op's registry entry (op_schema.hpp): from then on the key-only reads below take the
  // range, the choices and the constant default from it, and allow_only() its keys.
  void bind(const OpSpec& spec) { spec_ = &spec; }
  void allow_only() const;  // the registry's keys, besides "op"
  // An absent field reads as the registry's number_default ([d, d] for a pair); one without a
  // default is a missing field (InputError).
  double number(const char* key) const;
  long integer(const char* key) const;
  std::array<double, 2> pair(const char* key) const;
  // The registry's number_default of a field, for a default that is not a constant ("the
  // shape's spacing, else 2"); a field without one is a bug (std::logic_error).
  double number_default(const char* key) const;
  double number_or(const char* key, double fallback) const;  // fallback when absent
  // An absent choice reads as the registry's fallback when that is one of the choices.
  std::string choice(const char* key) const;
  std::vector<std::vector<double>> table(const char* key) const;

  // The same with the range given: for a field whose range depends on another one (a fill's
  // value is a width's or a spacing's). Finite number in [lo, hi].
  double number(const char* key, double lo, double hi) const;
  long integer(const char* key, long lo, long hi) const;
  std::array<double, 2> pair(const char* key, double lo, double hi) const;
  std::string text(const char* key) const;  // non-empty string
  // Rows of numbers in [lo, hi], all rows as long as the first (>= 1 x 1).
  std::vector<std::vector<double>> table(const char* key, double lo, double hi) const;
  Vec2 point(const char* key) const;
  Polyline stroke(const char* key) const;        // >= 2 points, some length
  Polyline closed_curve(const char* key) const;  // simple closed curve (mask_boolean check)
  std::vector<Polyline> strokes(const char* key, std::size_t min_count) const;

 private:
  const nlohmann::json& require(const char* key) const;
  const FieldSpec& field(const char* key) const;  // of the bound spec; a missing one is a bug
  std::string choice_in(const char* key, const std::vector<const char*>& options) const;
  Polyline read_points(const nlohmann::json& v, const std::string& place) const;
  [[noreturn]] void fail_at(const std::string& place, const std::string& what) const;
  const nlohmann::json& op_;
  const std::string& file_;
  std::string path_, name_;
  const OpSpec* spec_ = nullptr;
};

std::string describe(const nlohmann::json& v);  // type (and value) for messages

}  // namespace burin::core::ops
