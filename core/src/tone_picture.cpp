// A picture file as a scene (burin/core/tone_target.hpp): built as scene JSON with a tone op
// and loaded like any scene, so the picture path takes the same checks and recipe as a file.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "burin/base/error.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/tone_target.hpp"

namespace burin::core {

bool is_picture_path(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == "png" || ext == "jpg" || ext == "jpeg";
}

namespace {

const char* drive_name(tone::Drive d) {
  return d == tone::Drive::width ? "width" : d == tone::Drive::both ? "both" : "spacing";
}

}  // namespace

Scene picture_scene(const std::string& path, const PictureOptions& o) {
  GreyImage image;
  try {
    image = load_grey_image(path);
  } catch (const std::runtime_error& e) {
    std::string what = e.what();  // "<path>: what went wrong": the path is the error's file
    if (what.rfind(path + ": ", 0) == 0) what = what.substr(path.size() + 2);
    throw InputError(path, "", what);
  }
  const double room_w = o.canvas_width - 2 * o.margin, room_h = o.canvas_height - 2 * o.margin;
  if (!(room_w > 0 && room_h > 0))
    throw InputError(path, "", "the margin leaves no room on the sheet for the picture");
  const double scale = std::min(room_w / image.width, room_h / image.height);
  const double w = image.width * scale, h = image.height * scale;
  const double x0 = 0.5 * (o.canvas_width - w), y0 = 0.5 * (o.canvas_height - h);
  using nlohmann::json;
  json op{{"op", "tone"},
          {"image", std::filesystem::absolute(path).string()},
          {"cell", o.cell},
          {"drive", drive_name(o.settings.drive)},
          {"nib", o.settings.pen.nib},
          {"passes", o.settings.pen.passes},
          {"layers", o.settings.max_layers},
          {"direction", o.image_direction ? "image" : "keep"}};
  const json rect = json::array({json::array({x0, y0}), json::array({x0 + w, y0}),
                                 json::array({x0 + w, y0 + h}), json::array({x0, y0 + h})});
  const std::string stem = std::filesystem::path(path).stem().string();
  json scene{{"burin", 1},
             {"canvas", {{"width", o.canvas_width}, {"height", o.canvas_height}}},
             {"shapes", json::array({json{{"name", stem.empty() ? "picture" : stem},
                                          {"mask", json::array({rect})},
                                          {"width", o.settings.pen.nib},
                                          {"spacing", 2},
                                          {"direction", o.direction_degrees},
                                          {"ops", json::array({op})}}})}};
  return parse_scene_json(scene.dump(), path);
}

}  // namespace burin::core
