// Entry points of scene reading (burin/core/scene_io.hpp): files to text, text to JSON with
// syntax errors by line and column, JSON to the scene model.
#include <cctype>
#include <set>

#include "burin/base/error.hpp"
#include "burin/base/text_file.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/tone_target.hpp"
#include "scene_json_detail.hpp"

namespace burin::core {

namespace scene_json {

namespace {

// Tracks the JSON pointer while nlohmann's parser runs, to name duplicate keys (which the
// parser would otherwise resolve silently by keeping the last one) and to bound nesting.
class PathTracker {
 public:
  explicit PathTracker(const std::string& file) : file_(file) {}
  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    if (depth > kMaxNesting)
      At{&file_, pointer()}.fail("nesting deeper than " + std::to_string(kMaxNesting) + " levels");
    switch (event) {
      case E::object_start:
      case E::array_start:
        frames_.push_back({event == E::object_start, {}, {}, 0, 0, 0});
        break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) At{&file_, pointer()}.fail("duplicate key");
        break;
      }
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        next_element();
        break;
      case E::value:
        check_grid_size(parsed);
        next_element();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
    double cols, rows;  // of a grid object, once read (0 before)
  };
  // A grid's "cols" and "rows" come before its values in files burin writes (keys sorted):
  // one too big is refused right there, before its values are read into the tree (the rest of
  // the check, with the same message, is grid_header()'s).
  void check_grid_size(const json& parsed) {
    if (frames_.empty() || !frames_.back().object || !parsed.is_number()) return;
    Frame& f = frames_.back();
    if (f.key == "cols") f.cols = parsed.get<double>();
    if (f.key == "rows") f.rows = parsed.get<double>();
    if (f.cols >= 1 && f.rows >= 1 && f.cols * f.rows > double(kMaxGridCells) &&
        f.cols <= double(kMaxGridCells) && f.rows <= double(kMaxGridCells))
      At{&file_, pointer(frames_.size() - 1)}.fail(
          "grid of " + std::to_string(long(f.cols)) + " x " + std::to_string(long(f.rows)) +
          " cells exceeds the limit of " + std::to_string(kMaxGridCells) + " cells");
  }
  // Bounds every array while it is parsed: no grid has more than kMaxGridCells cells, and a
  // longer array (a 512 MB values list) used to be read whole into the JSON tree (gigabytes)
  // before the cell limit refused it.
  void next_element() {
    if (frames_.empty() || frames_.back().object) return;
    if (++frames_.back().index > static_cast<std::size_t>(kMaxGridCells))
      At{&file_, pointer(frames_.size() - 1)}.fail("an array of more than " +
                                                   std::to_string(kMaxGridCells) +
                                                   " elements (no grid has more cells)");
  }

 public:
  std::string pointer() const { return pointer(frames_.size()); }

 private:
  // The pointer of the value the first `frames` frames lead to.
  std::string pointer(std::size_t frames) const {
    At at{&file_, ""};
    for (std::size_t i = 0; i < frames; ++i)
      at = frames_[i].object ? at / frames_[i].key : at / frames_[i].index;
    return at.path;
  }

 private:
  const std::string& file_;
  std::vector<Frame> frames_;
};

// nlohmann copies its callback; this forwards to one tracker the caller can still ask.
struct TrackerRef {
  PathTracker* tracker;
  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    return (*tracker)(depth, event, parsed);
  }
};

// A first pass over large texts that builds nothing: the tracker's size checks (arrays of more
// than kMaxGridCells elements, grids declared too big) see every event, whatever the order of a
// grid's keys, before the tree exists. Without it a values array whose "cols" and "rows" come
// after it was refused only at its 4,000,001st element, with 4 million numbers in the tree: a
// 60 MB file peaked at 252 MB. Syntax errors stop this pass quietly; the tree's pass reports
// them with their line and column.
class SizePass : public json::json_sax_t {
 public:
  explicit SizePass(PathTracker& tracker) : tracker_(tracker) {}
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t v) override { return value(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return value(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return value(json(v)); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return start(json::parse_event_t::object_start); }
  bool key(string_t& k) override {
    json j(k);
    return tracker_(open_, json::parse_event_t::key, j);
  }
  bool end_object() override { return end(json::parse_event_t::object_end); }
  bool start_array(std::size_t) override { return start(json::parse_event_t::array_start); }
  bool end_array() override { return end(json::parse_event_t::array_end); }
  bool parse_error(std::size_t, const std::string&, const json::exception&) override {
    return false;
  }

 private:
  // Depths as nlohmann's callback parser gives them: the containers open around the event.
  bool value(json v = json()) { return tracker_(open_, json::parse_event_t::value, v); }
  bool start(json::parse_event_t e) {
    json none;
    const bool go = tracker_(open_, e, none);
    ++open_;
    return go;
  }
  bool end(json::parse_event_t e) {
    json none;
    return tracker_(--open_, e, none);
  }
  PathTracker& tracker_;
  int open_ = 0;
};

// Below this the tree cannot outgrow the file enough to matter (at most 16 bytes a value and
// 2 bytes of text a value, doubled by a vector's growth: 16 MB for 1 MB of text).
constexpr std::size_t kSizePassBytes = std::size_t(1) << 20;

std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash + 1);
}

}  // namespace

json parse_text(const std::string& text, const std::string& file) {
  if (text.size() > kSizePassBytes) {
    PathTracker sizes(file);
    SizePass pass(sizes);
    json::sax_parse(text, &pass, json::input_format_t::json, false);
  }
  PathTracker tracker(file);
  try {
    return json::parse(text, TrackerRef{&tracker});
  } catch (const json::out_of_range& e) {
    // A literal such as 1e999: the lexer stops before the value reaches the tracker, so the
    // tracker still points at its key.
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    At{&file, tracker.pointer()}.fail("expected a finite number (" + what + ")");
  } catch (const json::parse_error& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 2:
    // syntax error while parsing value - ..."; keep the part after the position.
    std::string what = e.what();
    const std::size_t colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(file, line_column(text, e.byte), "invalid JSON: " + what);
  }
}

}  // namespace scene_json

Scene parse_scene_json(const std::string& text, const std::string& source_name) {
  return scene_json::scene_from_json(scene_json::parse_text(text, source_name), source_name,
                                     scene_json::directory_of(source_name));
}

Scene load_scene_json(const std::string& path) {
  return parse_scene_json(read_text_file(path), path);
}

Scene load_scene(const std::string& path, const SvgImportOptions& svg) {
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (is_picture_path(path)) return picture_scene(path, PictureOptions{});
  return ext == "svg" ? import_svg_scene(path, svg) : load_scene_json(path);
}

}  // namespace burin::core
