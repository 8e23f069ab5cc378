// The op registry (burin/core/op_schema.hpp) is what replay checks against: every registered op
// replays by its name, refuses a key the registry does not list (naming the registry's keys),
// and refuses a number outside the registry's range for it (naming that range).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "burin/base/error.hpp"
#include "burin/core/op_schema.hpp"
#include "burin/core/ops.hpp"
#include "test_ops_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using nlohmann::json;

// The message replaying `op` gives (as op 0 for a create op, else after nothing on a shape
// with a grid), or "" when it replays.
std::string replay_error(const json& op) {
  Scene scene;
  scene.canvas_width = 100;
  scene.canvas_height = 50;
  try {
    replay_ops(test::grid_shape({0, 0, 100, 50}, 20, 10), json::array({op}), scene, "s.json",
               "/shapes/0/ops", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string keys_of(const ops::OpSpec& spec) {
  std::string s;
  for (const ops::FieldSpec& f : spec.fields) s += (s.empty() ? "" : ", ") + std::string(f.key);
  return s;
}

TEST(OpRegistry, EveryOpRefusesKeysTheRegistryDoesNotList) {
  ASSERT_GE(ops::op_registry().size(), 13u);
  for (const ops::OpSpec& spec : ops::op_registry()) {
    const std::string e = replay_error({{"op", spec.name}, {"not_a_field", 1}});
    EXPECT_NE(e.find("/shapes/0/ops/0/not_a_field: " + std::string(spec.name) +
                     ": unknown field (expected one of: " + keys_of(spec) + ")"),
              std::string::npos)
        << spec.name << ": " << e;
  }
}

TEST(OpRegistry, UnknownOpListsEveryRegisteredName) {
  const std::string e = replay_error({{"op", "twirl"}});
  for (const ops::OpSpec& spec : ops::op_registry())
    EXPECT_NE(e.find(spec.name), std::string::npos) << spec.name << " missing from: " << e;
}

TEST(OpRegistry, NamesAndKeysAreUniqueAndOptionsDistinct) {
  for (const ops::OpSpec& spec : ops::op_registry()) {
    EXPECT_EQ(ops::find_op(spec.name), &spec);
    for (const ops::FieldSpec& f : spec.fields) {
      EXPECT_EQ(spec.field(f.key), &f) << spec.name << "." << f.key << " listed twice";
      EXPECT_TRUE(f.kind != ops::FieldKind::choice || !f.choices.empty()) << f.key;
      for (const ops::FieldSpec& g : spec.fields) {
        if (&f != &g && !ops::field_flag(f).empty()) {
          EXPECT_NE(ops::field_flag(f), ops::field_flag(g)) << spec.name;
        }
      }
    }
  }
}

// A minimal op of each kind that replays (test data, not the registry's).
json valid_op(const std::string& name) {
  const json curve = {{10, 10}, {90, 10}, {50, 40}};
  const json stroke = {{1, 1}, {50, 40}};
  const std::map<std::string, json> ops{
      {"create_from_strokes", {{"strokes", {{{5, 8}, {55, 12}}, {{5, 42}, {55, 45}}}}}},
      {"create_from_curve", {{"curve", curve}}},
      {"mask_add", {{"curve", curve}}},
      {"mask_remove", {{"curve", curve}}},
      {"fill", {{"field", "width"}, {"kind", "simple"}, {"value", 1}}},
      {"multiply", {{"field", "width"}, {"factor", 2}}},
      {"density", {{"factor", 2}}},
      {"crosshatch", {{"angle", 45}, {"layers", 1}}},
      {"blend", {{"field", "width"}, {"stroke", stroke}, {"radius", 5}, {"width", 1}}},
      {"multi_dir", {{"guides", {stroke}}}},
      {"tone", {{"value", 0.5}}},
      {"barrier", {{"curve", stroke}}},
  };
  const auto it = ops.find(name);
  if (it == ops.end()) return nullptr;  // needs a file (width_from_image)
  json op = it->second;
  op["op"] = name;
  return op;
}

TEST(OpRegistry, TheMinimalOpsReplay) {
  for (const ops::OpSpec& spec : ops::op_registry()) {
    const json op = valid_op(spec.name);
    if (!op.is_null()) {
      EXPECT_EQ(replay_error(op), "") << spec.name;
    }
  }
}

// A number just outside each numeric field's registry range is refused, naming the field and
// the range the registry states (a field another one rules out first, such as a spacing on a
// width blend, is refused for that reason instead and skipped).
TEST(OpRegistry, ReplayEnforcesTheRegistryRanges) {
  int checked = 0;
  for (const ops::OpSpec& spec : ops::op_registry()) {
    const json base = valid_op(spec.name);
    if (base.is_null()) continue;
    for (const ops::FieldSpec& f : spec.fields) {
      if (f.kind != ops::FieldKind::number && f.kind != ops::FieldKind::integer) continue;
      const std::string text = ops::field_kind_text(f);
      const std::string range =
          text.substr(text.find(f.kind == ops::FieldKind::number ? "number " : "whole number ") +
                      (f.kind == ops::FieldKind::number ? 7 : 13));
      for (const double bad : {f.lo - 1, std::isinf(f.hi) ? f.lo - 1 : f.hi + 1}) {
        json op = base;
        op[f.key] = bad;
        const std::string e = replay_error(op);
        EXPECT_NE(e, "") << spec.name << "." << f.key << " = " << bad << " replayed";
        if (e.find("/ops/0/" + std::string(f.key) + ": " + spec.name + ": expected a") ==
            std::string::npos)
          continue;
        EXPECT_NE(e.find(range), std::string::npos) << spec.name << "." << f.key << ": " << e;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 40);
}

}  // namespace
}  // namespace burin
