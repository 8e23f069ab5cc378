// burin shape OP SCENE ...: append an operation to a shape's recipe ("ops", docs/operations.md),
// list the recipe, or remove one op. The edited scene is loaded (every op replayed) before it
// is written, atomically: a bad op never reaches the file.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "burin/base/atomic_file.hpp"
#include "burin/base/error.hpp"
#include "burin/base/text_file.hpp"
#include "burin/base/update_lock.hpp"
#include "burin/core/op_schema.hpp"
#include "burin/core/scene_io.hpp"
#include "commands.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::cli {
namespace {

using Json = nlohmann::ordered_json;  // keeps the author's key order

using ops::FieldKind;
using ops::FieldSpec;
using ops::OpSpec;

constexpr const char* kPointsHelp = "points \"x,y x,y ...\" in mm";

[[noreturn]] void bad_value(const std::string& flag, const std::string& expected,
                            const std::string& got) {
  throw InputError("", flag, "expected " + expected + ", got \"" + got + "\"");
}

double to_number(const std::string& flag, const std::string& s) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v)) bad_value(flag, "a number", s);
  return v;
}

// Whole numbers stay whole in the file ("45", not "45.0").
Json number_json(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return static_cast<long>(v);
  return v;
}

// "x,y x,y" (also ';' between points) -> [[x, y], ...]
Json to_points(const std::string& flag, const std::string& s) {
  std::string t = s;
  for (char& c : t)
    if (c == ';' || c == '\t' || c == '\n') c = ' ';
  std::istringstream in(t);
  Json out = Json::array();
  for (std::string pt; in >> pt;) {
    const std::size_t comma = pt.find(',');
    if (comma == std::string::npos) bad_value(flag, "points \"x,y x,y ...\"", s);
    out.push_back({number_json(to_number(flag, pt.substr(0, comma))),
                   number_json(to_number(flag, pt.substr(comma + 1)))});
  }
  if (out.empty()) bad_value(flag, "points \"x,y x,y ...\"", s);
  return out;
}

Json to_pair(const std::string& flag, const std::string& s) {
  const std::size_t comma = s.find(',');
  if (comma == std::string::npos) bad_value(flag, "two numbers \"a,b\"", s);
  return Json::array({number_json(to_number(flag, s.substr(0, comma))),
                      number_json(to_number(flag, s.substr(comma + 1)))});
}

// Paths in ops are relative to the scene file; the user typed them relative to the shell.
std::string relative_to_scene(const std::string& scene, const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::path(path).is_absolute()) return path;
  const fs::path dir = fs::absolute(fs::path(scene)).parent_path();
  return fs::absolute(path).lexically_normal().lexically_relative(dir.lexically_normal()).string();
}

// How a command-line value becomes the op's JSON value (the registry's kind of the field).
Json to_json(const FieldSpec& f, const std::vector<std::string>& values, const std::string& scene) {
  const std::string& v = values.front();
  const std::string flag = ops::field_flag(f);
  switch (f.kind) {
    case FieldKind::number:
      return number_json(to_number(flag, v));
    case FieldKind::integer: {
      const double d = to_number(flag, v);
      if (d != std::floor(d)) bad_value(flag, "a whole number", v);
      return static_cast<long>(d);
    }
    case FieldKind::choice:
      return v;
    case FieldKind::words: {
      Json list = Json::array();
      std::istringstream in(v);
      for (std::string w; std::getline(in, w, ',');)
        if (!w.empty()) list.push_back(w);
      if (list.empty()) bad_value(flag, "a comma-separated list", v);
      return list;
    }
    case FieldKind::boolean:
      if (v != "true" && v != "false") bad_value(flag, "true or false", v);
      return v == "true";
    case FieldKind::path:
      return relative_to_scene(scene, v);
    case FieldKind::point: {
      Json p = to_points(flag, v);
      if (p.size() != 1) bad_value(flag, "one point \"x,y\"", v);
      return p[0];
    }
    case FieldKind::pair:
      return to_pair(flag, v);
    case FieldKind::points:
      return to_points(flag, v);
    case FieldKind::points_list: {
      Json list = Json::array();
      for (const std::string& s : values) list.push_back(to_points(flag, s));
      return list;
    }
    case FieldKind::table:  // file only: no option is made for it
      break;
  }
  return nullptr;
}

// ---- the scene document ----

Json read_doc(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".svg" || ext == ".SVG")
    throw InputError(path, "",
                     "burin shape edits JSON scenes; convert the drawing first: burin import " +
                         path + " -o scene.json");
  const std::string text = read_text_file(path);
  try {
    return Json::parse(text);
  } catch (const Json::exception&) {
    load_scene(path);  // the loader's message names line and column
    throw InputError(path, "", "invalid JSON");
  }
}

Json& shapes_of(Json& doc, const std::string& path) {
  if (!doc.is_object() || !doc.contains("shapes") || !doc["shapes"].is_array())
    throw InputError(path, "/shapes", "expected an array of shapes");
  return doc["shapes"];
}

// The shape called `name`, or the first one when name is empty.
std::size_t find_shape(Json& doc, const std::string& path, const std::string& name) {
  Json& shapes = shapes_of(doc, path);
  if (shapes.empty()) throw InputError(path, "/shapes", "the scene has no shapes");
  if (name.empty()) return 0;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].is_object() && shapes[i].value("name", "") == name) return i;
  throw InputError(path, "/shapes", "no shape named \"" + name + "\"");
}

// Loads the edited document like any scene (replaying every op) and only then writes it.
void save_checked(const std::string& path, const Json& doc) {
  const std::string text = doc.dump(2) + "\n";
  parse_scene_json(text, path);
  rewrite_file_atomically(path, [&](std::ostream& out) { out << text; });
}

std::string shape_label(const Json& shape, std::size_t index) {
  return shape.is_object() && shape.contains("name")
             ? "\"" + shape["name"].get<std::string>() + "\""
             : "#" + std::to_string(index);
}

// ---- sub-commands ----

struct OpOptions {
  std::string scene, shape, name, canvas = "210,297";
  int pen = 0;
  std::vector<std::vector<std::string>> values;  // per field of the spec
};

void append_op(const OpSpec& spec, const OpOptions& o) {
  Json op = Json::object();
  op["op"] = spec.name;
  for (std::size_t i = 0; i < spec.fields.size(); ++i)
    if (!o.values[i].empty())
      op[spec.fields[i].key] = to_json(spec.fields[i], o.values[i], o.scene);
  const bool creates = spec.creates();
  const UpdateLock lock(o.scene);  // from the read to the rename: parallel edits all land
  Json doc;
  if (creates && !std::filesystem::exists(o.scene)) {
    const Json size = to_pair("--canvas", o.canvas);
    doc = Json{{"burin", 1},
               {"canvas", {{"width", size[0]}, {"height", size[1]}}},
               {"shapes", Json::array()}};
  } else {
    doc = read_doc(o.scene);
  }
  std::size_t index = 0;
  if (creates) {
    Json& shapes = shapes_of(doc, o.scene);
    for (const Json& s : shapes)
      if (s.is_object() && s.value("name", "") == o.name)
        throw InputError(o.scene, "/shapes", "a shape named \"" + o.name + "\" exists already");
    Json shape{{"name", o.name}};
    if (o.pen > 0) shape["pen"] = o.pen;
    shape["ops"] = Json::array({op});
    shapes.push_back(shape);
    index = shapes.size() - 1;
  } else {
    index = find_shape(doc, o.scene, o.shape);
    Json& shape = doc["shapes"][index];
    if (!shape.contains("ops")) shape["ops"] = Json::array();
    shape["ops"].push_back(op);
  }
  save_checked(o.scene, doc);
  const Json& shape = doc["shapes"][index];
  std::cout << "shape " << shape_label(shape, index) << ": op " << shape["ops"].size() - 1 << " "
            << spec.name << " appended to " << o.scene << "\n";
}

void add_op_command(CLI::App& shape_app, const OpSpec& spec) {
  auto o = std::make_shared<OpOptions>();
  o->values.resize(spec.fields.size());
  CLI::App* sub = shape_app.add_subcommand(spec.name, spec.description);
  if (*spec.alias) sub->alias(spec.alias);
  sub->add_option("scene", o->scene, "scene JSON file")->required();
  if (spec.creates()) {
    sub->add_option("--name", o->name, "name of the new shape")->required();
    sub->add_option("--pen", o->pen, "pen number (>= 1)");
    sub->add_option("--canvas", o->canvas, "canvas \"width,height\" mm when the scene is new")
        ->capture_default_str();
  } else {
    sub->add_option("--shape", o->shape, "shape name (default: the first shape)");
  }
  for (std::size_t i = 0; i < spec.fields.size(); ++i) {
    const FieldSpec& f = spec.fields[i];
    const std::string flag = ops::field_flag(f);
    if (flag.empty()) continue;  // set in the scene file only
    std::string help = f.help;
    if (ops::has_number_default(f)) help += " (default " + ops::field_default_text(f) + ")";
    if (f.kind == FieldKind::points || f.kind == FieldKind::points_list)
      help += " (" + std::string(kPointsHelp) + ")";
    CLI::Option* opt = sub->add_option(flag, o->values[i], help);
    if (f.kind != FieldKind::points_list) opt->expected(1);
    if (f.required) opt->required();
  }
  sub->footer(std::string("Example:\n  ") + spec.example +
              "\nThe op is replayed with the whole scene before the file is (atomically) "
              "rewritten.\nFields: docs/operations.md");
  sub->callback([&spec, o] { append_op(spec, *o); });
}

void list_ops(const std::string& scene, const std::string& name) {
  Json doc = read_doc(scene);
  Json& shapes = shapes_of(doc, scene);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Json& s = shapes[i];
    if (!name.empty() && (!s.is_object() || s.value("name", "") != name)) continue;
    const Json ops = s.is_object() && s.contains("ops") ? s["ops"] : Json::array();
    std::cout << "shape " << shape_label(s, i) << ": " << ops.size() << " op"
              << (ops.size() == 1 ? "" : "s") << "\n";
    for (std::size_t k = 0; k < ops.size(); ++k) {
      Json rest = ops[k];
      const std::string op = rest.is_object() ? rest.value("op", "?") : "?";
      if (rest.is_object()) rest.erase("op");
      std::string text = rest.dump();
      if (text.size() > 100) text = text.substr(0, 97) + "...";
      std::cout << "  " << k << "  " << op << "  " << text << "\n";
    }
  }
  if (!name.empty()) find_shape(doc, scene, name);  // names a missing shape
}

void remove_op(const std::string& scene, const std::string& name, long n) {
  const UpdateLock lock(scene);
  Json doc = read_doc(scene);
  const std::size_t index = find_shape(doc, scene, name);
  Json& shape = doc["shapes"][index];
  const std::size_t count =
      shape.contains("ops") && shape["ops"].is_array() ? shape["ops"].size() : 0;
  if (n < 0 || std::size_t(n) >= count)
    throw InputError(scene, "/shapes/" + std::to_string(index) + "/ops",
                     "no op " + std::to_string(n) + " (the shape has " + std::to_string(count) +
                         " op" + (count == 1 ? "" : "s") + ")");
  const std::string removed = shape["ops"][std::size_t(n)].value("op", "?");
  shape["ops"].erase(std::size_t(n));
  save_checked(scene, doc);
  std::cout << "shape " << shape_label(shape, index) << ": op " << n << " " << removed
            << " removed from " << scene << "\n";
}

}  // namespace

void add_shape_command(CLI::App& app) {
  CLI::App* shape = app.add_subcommand("shape", "Edit a shape's recipe of operations (paper 4-5)");
  shape->require_subcommand(1);
  shape->footer(
      "Examples:\n"
      "  burin shape list scene.json\n"
      "  burin shape fill scene.json --shape torso --field spacing --kind radial --values 0.8,2 "
      "--start 50,50 --end 90,50\n"
      "  burin shape multi_dir scene.json --guide \"10,10 90,30\" --guide \"10,60 90,80\"\n"
      "  burin shape remove scene.json 2 --shape torso\n"
      "Each op is appended to the shape's \"ops\" and replayed whenever the scene is loaded\n"
      "(docs/operations.md).");
  for (const OpSpec& spec : ops::op_registry()) add_op_command(*shape, spec);

  auto list = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* ls = shape->add_subcommand("list", "Print each shape's ops with their index");
  ls->add_option("scene", list->first, "scene JSON file")->required();
  ls->add_option("--shape", list->second, "only this shape");
  ls->footer("Example:\n  burin shape list configs/scenes/fig19-multidir.json");
  ls->callback([list] { list_ops(list->first, list->second); });

  struct RemoveArgs {
    std::string scene, shape;
    long index = -1;
  };
  auto rm = std::make_shared<RemoveArgs>();
  CLI::App* remove = shape->add_subcommand("remove", "Remove op N from a shape's recipe");
  remove->add_option("scene", rm->scene, "scene JSON file")->required();
  remove->add_option("index", rm->index, "op index as shown by 'burin shape list'")->required();
  remove->add_option("--shape", rm->shape, "shape name (default: the first shape)");
  remove->footer("Example:\n  burin shape remove scene.json 3 --shape torso");
  remove->callback([rm] { remove_op(rm->scene, rm->shape, rm->index); });
}

}  // namespace burin::cli
