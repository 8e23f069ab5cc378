// Bad input, reported once, with the file, the place in it and what was expected.
// Thrown only by host-side parsers (scene, SVG, profiles); the engine returns status codes.
#pragma once
#include <stdexcept>
#include <string>

namespace burin {

class InputError : public std::runtime_error {
 public:
  // file: path as the user gave it; place: JSON path ("/shapes/0/spacing"), "line 12", element id…
  InputError(std::string file, std::string place, const std::string& what_expected)
      : std::runtime_error(compose(file, place, what_expected)),
        file_(std::move(file)),
        place_(std::move(place)) {}
  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }

 private:
  static std::string compose(const std::string& f, const std::string& p, const std::string& w) {
    std::string s = f;
    if (!p.empty()) s += (s.empty() ? "" : ": ") + p;
    return s + (s.empty() ? "" : ": ") + w;
  }
  std::string file_, place_;
};

}  // namespace burin
