// Width from a greyscale image (paper 4.4). Dark = wide: width = max_width * darkness.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "burin/core/fields.hpp"
#include "burin/core/tone_target.hpp"

namespace burin::core {

namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

struct ByteReader {
  const std::string& bytes;
  std::size_t at = 0;
};

cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<ByteReader*>(closure);
  if (r->bytes.size() - r->at < length) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes.data() + r->at, length);
  r->at += length;
  return CAIRO_STATUS_SUCCESS;
}

GreyImage grey_of(SurfacePtr surface, const std::string& path);

}  // namespace

GreyImage load_grey_png(const std::string& path) {
  return grey_of(
      SurfacePtr(cairo_image_surface_create_from_png(path.c_str()), &cairo_surface_destroy), path);
}

GreyImage decode_grey_png(const std::string& bytes, const std::string& name) {
  ByteReader reader{bytes};
  return grey_of(SurfacePtr(cairo_image_surface_create_from_png_stream(read_bytes, &reader),
                            &cairo_surface_destroy),
                 name);
}

namespace {

GreyImage grey_of(SurfacePtr surface, const std::string& path) {
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot read PNG (" +
                             cairo_status_to_string(cairo_surface_status(surface.get())) + ")");
  cairo_surface_flush(surface.get());
  GreyImage img;
  img.width = cairo_image_surface_get_width(surface.get());
  img.height = cairo_image_surface_get_height(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const cairo_format_t format = cairo_image_surface_get_format(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  if (img.width <= 0 || img.height <= 0 || data == nullptr)
    throw std::runtime_error(path + ": empty PNG");
  img.darkness.resize(std::size_t(img.width) * std::size_t(img.height));
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      double dark = 0;
      if (format == CAIRO_FORMAT_A8) {
        dark = data[y * stride + x] / 255.0;  // alpha-only: black ink of that coverage
      } else {
        std::uint32_t px = 0;
        std::memcpy(&px, data + y * stride + 4 * x, 4);
        // Premultiplied ARGB composited over white: c + (255 - a).
        const double a = format == CAIRO_FORMAT_ARGB32 ? double(px >> 24) : 255.0;
        const double r = double((px >> 16) & 255u) + 255.0 - a;
        const double g = double((px >> 8) & 255u) + 255.0 - a;
        const double b = double(px & 255u) + 255.0 - a;
        dark = 1.0 - std::clamp((0.2126 * r + 0.7152 * g + 0.0722 * b) / 255.0, 0.0, 1.0);
      }
      img.darkness[std::size_t(y) * std::size_t(img.width) + std::size_t(x)] = dark;
    }
  return img;
}

}  // namespace

double image_mean(const GreyImage& image, const BBox& place, const BBox& cell) {
  const double px_w = place.width() / image.width, px_h = place.height() / image.height;
  // Pixel index range whose centres fall inside [a, b] (mm), clamped onto the image.
  auto range = [](double a, double b, double px, int n, int& lo, int& hi) {
    lo = std::clamp(int(std::ceil(a / px - 0.5)), 0, n - 1);
    hi = std::clamp(int(std::floor(b / px - 0.5)), 0, n - 1);
    if (hi < lo) lo = hi = std::clamp(int(std::floor(0.5 * (a + b) / px)), 0, n - 1);
  };
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  range(cell.x0 - place.x0, cell.x1 - place.x0, px_w, image.width, x0, x1);
  range(cell.y0 - place.y0, cell.y1 - place.y0, px_h, image.height, y0, y1);
  double sum = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      sum += image.darkness[std::size_t(y) * std::size_t(image.width) + std::size_t(x)];
  return sum / double((x1 - x0 + 1) * (y1 - y0 + 1));
}

void width_from_image(HatchingShape& shape, const GreyImage& image, double max_width,
                      double canvas_w, double canvas_h) {
  const double px_w = canvas_w / image.width, px_h = canvas_h / image.height;
  // Cell size twice the pixel (paper 4.4), rounded to whole cells over the bbox.
  const int cols = std::max(1, int(std::lround(shape.bbox.width() / (2 * px_w))));
  const int rows = std::max(1, int(std::lround(shape.bbox.height() / (2 * px_h))));
  resample_fields(shape, cols, rows);
  const BBox canvas{0, 0, canvas_w, canvas_h};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double ax = shape.bbox.x0 + c * shape.cell_w(), ay = shape.bbox.y0 + r * shape.cell_h();
      const BBox cell{ax, ay, ax + shape.cell_w(), ay + shape.cell_h()};
      shape.width.at(c, r) = max_width * image_mean(image, canvas, cell);
    }
}

}  // namespace burin::core

namespace burin::core {

void save_grey_png(const std::string& path, const GreyImage& image) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height),
      &cairo_surface_destroy);
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  if (data == nullptr) throw std::runtime_error(path + ": cannot make an image surface");
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double dark =
          image.darkness[std::size_t(y) * std::size_t(image.width) + std::size_t(x)];
      const auto v = std::uint32_t(std::lround(255 * (1 - std::clamp(dark, 0.0, 1.0))));
      const std::uint32_t px = 0xff000000u | (v << 16) | (v << 8) | v;
      std::memcpy(data + y * stride + 4 * x, &px, 4);
    }
  cairo_surface_mark_dirty(surface.get());
  if (cairo_surface_write_to_png(surface.get(), path.c_str()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write PNG");
}

}  // namespace burin::core
