// The op registry is the one home of an op field's constant default (op_schema.hpp,
// FieldSpec::number_default; a choice's default is its fallback): replaying an op without the
// field gives exactly what replaying it with the registry's default written out gives, and a
// different value gives something else (so the comparison can see the field at all).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

#include "burin/base/error.hpp"
#include "burin/core/op_schema.hpp"
#include "burin/core/ops.hpp"
#include "ops_reader.hpp"
#include "test_ops_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using nlohmann::json;

// Everything of the replayed shapes a default can change, as one comparable value; nullopt
// when the op is refused (a field the op rules out in this form, such as a mode on a simple
// fill).
std::optional<json> replayed(const json& op) {
  Scene scene;
  scene.canvas_width = 100;
  scene.canvas_height = 50;
  const bool creates = std::string_view(op["op"].get<std::string>()).rfind("create_", 0) == 0;
  // A create op starts from a shape without fields, so the registry's "else" default applies.
  HatchingShape base = test::grid_shape({10, 5, 90, 45}, 16, 8);  // not the canvas
  if (creates) base = HatchingShape{};
  std::vector<HatchingShape> shapes;
  try {
    shapes = replay_ops(base, json::array({op}), scene, "s.json", "/shapes/0/ops", ".");
  } catch (const InputError&) {
    return std::nullopt;
  }
  json out = json::array();
  for (const HatchingShape& s : shapes) {
    json dir = json::array(), roles = json::array();
    for (const Tensor& t : s.direction.values) dir.push_back({t.xx, t.xy, t.yy});
    for (const BarrierRole& r : s.barrier_roles) roles.push_back({r.flags, r.taper});
    out.push_back({s.name, s.cols, s.rows, s.bbox.x0, s.bbox.y0, s.bbox.x1, s.bbox.y1,
                   s.width.values, s.spacing.values, dir, s.choppiness.values, s.opacity.values,
                   s.barriers.size(), roles});
  }
  return out;
}

// Ops in forms where their defaulted fields act (test data, not the registry's).
std::vector<json> probe_ops() {
  const json stroke = {{1, 1}, {50, 40}};
  // A dark disc on white, off the shape's centre: edges for the edge flow, darks for passes.
  json tones = json::array();
  for (int r = 0; r < 12; ++r) {
    tones.push_back(json::array());
    for (int c = 0; c < 16; ++c) tones[r].push_back(std::hypot(c - 5, r - 4) < 4 ? 0.95 : 0.05);
  }
  const std::vector<json> ops{
      {{"op", "create_from_strokes"}, {"strokes", {{{5, 8}, {55, 12}}, {{5, 42}, {55, 45}}}}},
      {{"op", "create_from_curve"}, {"curve", {{10, 10}, {90, 10}, {50, 40}}}},
      {{"op", "fill"}, {"field", "width"}, {"kind", "simple"}, {"value", 1}},
      {{"op", "fill"},
       {"field", "width"},
       {"kind", "linear"},
       {"values", {0.2, 1}},
       {"start", {0, 0}},
       {"end", {100, 0}}},
      {{"op", "fill"}, {"field", "direction"}, {"kind", "radial"}, {"stroke", stroke}},
      {{"op", "blend"}, {"field", "width"}, {"stroke", stroke}, {"radius", 20}, {"width", 1}},
      {{"op", "tone"}, {"tones", tones}},
      {{"op", "tone"}, {"tones", tones}, {"drive", "both"}},
      {{"op", "tone"}, {"tones", tones}, {"direction", "image"}},
      {{"op", "barrier"}, {"curve", stroke}},
  };
  return ops;
}

// The field's registry default as JSON, or null when it has no constant one.
json registry_default(const ops::FieldSpec& f) {
  if (ops::has_number_default(f)) {
    const double d = f.number_default;
    if (f.kind == ops::FieldKind::pair) return {d, d};
    if (f.kind == ops::FieldKind::integer) return long(d);
    return d;
  }
  if (f.kind == ops::FieldKind::choice)
    for (const char* c : f.choices)
      if (std::string_view(f.fallback) == c) return c;
  return nullptr;
}

// Another valid value of the field.
json other_value(const ops::FieldSpec& f, const json& d) {
  if (f.kind == ops::FieldKind::choice) {
    for (const char* c : f.choices)
      if (d != c) return c;
  }
  const double v = d.is_array() ? d[0].get<double>() : d.get<double>();
  double w = v + 1 <= f.hi ? v + 1 : (f.lo + v) / 2;
  if (f.kind == ops::FieldKind::integer) return long(v + 1 <= f.hi ? v + 1 : v - 1);
  if (f.kind == ops::FieldKind::pair) return {w, w};
  return w;
}

TEST(OpDefaults, AnAbsentFieldReplaysAsTheRegistryDefault) {
  std::set<std::string> with_default, seen;
  for (const ops::OpSpec& spec : ops::op_registry())
    for (const ops::FieldSpec& f : spec.fields)
      if (!registry_default(f).is_null()) with_default.insert(spec.name + std::string(".") + f.key);
  int compared = 0;
  for (const json& op : probe_ops()) {
    const ops::OpSpec* spec = ops::find_op(op["op"].get<std::string>());
    ASSERT_NE(spec, nullptr) << op;
    const std::optional<json> absent = replayed(op);
    ASSERT_TRUE(absent) << op << " does not replay";
    for (const ops::FieldSpec& f : spec->fields) {
      const json d = registry_default(f);
      if (d.is_null() || op.contains(f.key)) continue;
      json given = op, changed = op;
      given[f.key] = d;
      changed[f.key] = other_value(f, d);
      const std::optional<json> as_default = replayed(given);
      if (!as_default) continue;  // the field does not apply to this form of the op
      EXPECT_EQ(*as_default, *absent)
          << spec->name << "." << f.key << " = " << d << " replays differently from leaving it out";
      ++compared;
      const std::optional<json> other = replayed(changed);
      if (other && *other != *absent) seen.insert(spec->name + std::string(".") + f.key);
    }
  }
  EXPECT_GE(compared, 15);
  // Every constant default shows in some probe, but for the ops the probes cannot run here
  // (an image file) and what the tone targets above cannot show.
  const std::set<std::string> unseen_ok{"opacity_image.place"};
  for (const std::string& key : with_default) {
    if (!unseen_ok.count(key)) {
      EXPECT_TRUE(seen.count(key)) << key << ": no probe shows it";
    }
  }
}

// A handler asking for a default the registry does not hold is a bug, not bad input.
TEST(OpDefaults, AskingForAMissingDefaultIsALogicError) {
  const json op = {{"op", "fill"}, {"field", "width"}, {"kind", "simple"}};
  const std::string file = "s.json";
  ops::OpReader reader(op, file, "/shapes/0/ops/0");
  EXPECT_THROW(reader.number("alpha"), std::logic_error);  // no registry entry bound yet
  reader.bind(*ops::find_op("fill"));
  EXPECT_EQ(reader.number_default("alpha"), ops::find_op("fill")->field("alpha")->number_default);
  EXPECT_THROW(reader.number_default("value"), std::logic_error);
  EXPECT_THROW(reader.number_default("not_a_field"), std::logic_error);
  EXPECT_THROW(reader.number("value"), InputError);  // absent and no default: a missing field
}

TEST(OpDefaults, TheDocsStateTheRegistryNumber) {
  const ops::FieldSpec& spacing = *ops::find_op("create_from_curve")->field("spacing");
  EXPECT_EQ(ops::field_default_text(spacing), "the shape's spacing, else 2");
  const ops::FieldSpec& alphas = *ops::find_op("fill")->field("alphas");
  EXPECT_EQ(ops::field_default_text(alphas), "[1, 1]");
  for (const ops::OpSpec& spec : ops::op_registry())
    for (const ops::FieldSpec& f : spec.fields)
      EXPECT_EQ(ops::field_default_text(f).find("{}"), std::string::npos)
          << spec.name << "." << f.key;
}

}  // namespace
}  // namespace burin
