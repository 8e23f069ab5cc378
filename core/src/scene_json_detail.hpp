// Internal to the scene JSON loader (scene_json_*.cpp): checked accessors that turn every wrong
// value into one InputError naming the file, the JSON pointer and what was expected.
#pragma once
#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>
#include "burin/base/number_format.hpp"

#include "burin/core/scene.hpp"

namespace burin::core::scene_json {

using nlohmann::json;

// Limits of version 1 (docs/scene-format.md, "Limits").
inline constexpr double kMinSpacing = 0.05;       // mm; anything finer is a typo
inline constexpr double kMinStep = 0.01;          // mm
inline constexpr double kMaxLength = 1e4;         // mm: widths, spacings, steps (10 m)
inline constexpr double kMaxDegrees = 1e6;        // a direction in degrees, either sign
inline constexpr double kMaxMarkPoints = 5e7;     // bbox area / (spacing * step) budget
inline constexpr long kMaxGridCells = 4'000'000;  // cols * rows
inline constexpr int kMaxPen = 1000;
inline constexpr int kMaxNesting = 64;     // JSON nesting depth
inline constexpr double kMaxHalo = 100;    // mm; wider is surely a typo
inline constexpr double kMaxTaper = 1000;  // mm, a barrier's taper; longer than any sheet is a typo

// A place in the document: the file and a JSON pointer ("/shapes/0/spacing").
struct At {
  const std::string* file;
  std::string path;
  At operator/(std::string_view key) const;
  At operator/(std::size_t index) const;
  [[noreturn]] void fail(const std::string& what) const;
};

std::string type_name(const json& v);

// Fails unless v is an object whose keys are all in `allowed` (unknown keys are typos).
void expect_keys(const json& v, const At& at, std::initializer_list<std::string_view> allowed);
const json* find(const json& object, std::string_view key);  // nullptr when absent
const json& require(const json& object, const At& at, std::string_view key);

double number(const json& v, const At& at);  // finite
long integer(const json& v, const At& at, long min, long max);
Vec2 point(const json& v, const At& at);
Polyline polyline(const json& v, const At& at, std::size_t min_points);
std::vector<Polyline> polylines(const json& v, const At& at, std::size_t min_points);
// The shape's "barriers": curves and, where any is not the paper's barrier, their roles.
void read_barriers(const json& v, const At& at, HatchingShape& s);
// The role keys of one barrier object ("splits", "stops", "taper"; the recipe's barrier op).
BarrierRole read_barrier_role(const json& v, const At& at);

// Scalar field: a number or {"cols","rows","values"}; every value must be >= min_value.
// The grid is resampled to cols x rows when its size differs.
ScalarGrid scalar_field(const json& v, const At& at, int cols, int rows, double min_value,
                        const char* unit);
// Direction: degrees CCW on the page | [dx, dy] | {"cols","rows","tensors"}.
TensorGrid direction_field(const json& v, const At& at, int cols, int rows);
Tensor tensor_of_direction(Vec2 unit_vector);

// Bilinear resampling at cell centres (component-wise for tensors).
ScalarGrid resample(const ScalarGrid& g, int cols, int rows);
TensorGrid resample(const TensorGrid& g, int cols, int rows);

// Cleans mask curves in place (drops repeated points and an explicit closing point) and fails
// on curves with < 3 distinct points, zero area, or any intersection within or between curves.
void validate_mask(std::vector<Polyline>& mask, const At& at);

// The whole document (already parsed) to a scene; replays each shape's ops.
Scene scene_from_json(const json& doc, const std::string& file, const std::string& scene_dir);
// Text to JSON; syntax errors name line and column, duplicate keys their JSON pointer.
json parse_text(const std::string& text, const std::string& file);

}  // namespace burin::core::scene_json
