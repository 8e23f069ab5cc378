// "barriers" in scene JSON: each item a polyline (the paper's barrier: it stops streamlines and
// splits every field) or an object naming what the barrier does (docs/scene-format.md,
// "Barriers"):
//   {"curve": [[x, y], ...], "splits": ["width"], "stops": false, "taper": 3}
#include <algorithm>
#include <string>

#include "scene_json_detail.hpp"

namespace burin::core::scene_json {

namespace {

std::uint8_t field_bit(const json& v, const At& at) {
  const std::string name = v.is_string() ? v.get<std::string>() : "";
  if (name == "width") return kSplitsWidth;
  if (name == "spacing") return kSplitsSpacing;
  if (name == "direction") return kSplitsDirection;
  at.fail("expected \"width\", \"spacing\" or \"direction\", got " +
          (v.is_string() ? "\"" + name + "\"" : type_name(v)));
}

}  // namespace

BarrierRole read_barrier_role(const json& v, const At& at) {
  BarrierRole role;
  std::uint8_t splits = kSplitsAll;
  if (const json* f = find(v, "splits")) {
    if (!f->is_array() || f->empty())
      (at / "splits")
          .fail(
              "expected a non-empty list of fields (\"width\", \"spacing\", \"direction\"), got " +
              type_name(*f));
    splits = 0;
    for (std::size_t i = 0; i < f->size(); ++i) splits |= field_bit((*f)[i], at / "splits" / i);
  }
  // A barrier that splits only some fields lets streamlines through unless told otherwise.
  bool stops = splits == kSplitsAll;
  if (const json* st = find(v, "stops")) {
    if (!st->is_boolean()) (at / "stops").fail("expected true or false, got " + type_name(*st));
    stops = st->get<bool>();
  }
  if (stops && splits != kSplitsAll)
    (at / "stops")
        .fail(
            "a barrier that stops streamlines splits every field: leave out \"splits\" or set "
            "\"stops\": false");
  role.flags = std::uint8_t(splits | (stops ? kStops : 0));
  if (const json* t = find(v, "taper")) {
    role.taper = number(*t, at / "taper");
    if (!(role.taper >= 0 && role.taper <= kMaxTaper))
      (at / "taper")
          .fail("expected a taper length in mm, 0 ... " + format_short(kMaxTaper) + ", got " +
                format_short(role.taper));
    if (role.taper > 0 && !stops)
      (at / "taper").fail("only a barrier that stops streamlines has marks ending on it to taper");
  }
  return role;
}

void read_barriers(const json& v, const At& at, HatchingShape& s) {
  if (!v.is_array())
    at.fail("expected an array of barriers (polylines or {\"curve\": ...} objects), got " +
            type_name(v));
  std::vector<BarrierRole> roles;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const json& b = v[i];
    if (b.is_object()) {
      expect_keys(b, at / i, {"curve", "splits", "stops", "taper"});
      s.barriers.push_back(polyline(require(b, at / i, "curve"), at / i / "curve", 2));
      roles.push_back(read_barrier_role(b, at / i));
    } else {
      s.barriers.push_back(polyline(b, at / i, 2));
      roles.push_back(BarrierRole{});
    }
  }
  // Only shapes with a barrier of another kind carry roles (the others stay as they were).
  if (std::any_of(roles.begin(), roles.end(), [](const BarrierRole& r) { return !r.ordinary(); }))
    s.barrier_roles = std::move(roles);
}

}  // namespace burin::core::scene_json
