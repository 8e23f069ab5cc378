// Building a ShapeView over an owned HatchingShape on the host: the curves are flattened into
// arrays this object owns, the grids are viewed in place (the shape must outlive the view).
#pragma once
#include <cstdint>
#include <vector>

#include "burin/core/scene.hpp"
#include "burin/core/shape_view.hpp"

namespace burin {

class HostShapeView {
 public:
  explicit HostShapeView(const HatchingShape& shape);
  HostShapeView(const HostShapeView&) = delete;
  HostShapeView& operator=(const HostShapeView&) = delete;
  const ShapeView& view() const { return view_; }

 private:
  struct Flat {
    std::vector<Vec2> points;
    std::vector<std::uint32_t> ends;
  };
  static PolylineList flatten(const std::vector<Polyline>& curves, Flat& flat);
  Flat mask_, barriers_;
  ShapeView view_;
};

}  // namespace burin
