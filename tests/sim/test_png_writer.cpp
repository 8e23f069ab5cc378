// burin watch's fast PNG encoder (RasterOptions::fast_png_level) gives the same picture as
// cairo's own encoder, read back by cairo's PNG reader (libpng), not by burin.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "burin/sim/raster.hpp"

namespace burin::sim {
namespace {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

Surface load_png(const std::string& path) {
  return Surface(cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy);
}

TEST(FastPng, DecodesToTheSamePixelsAsCairosEncoder) {
  const MachineProfile m =
      load_machine_profile(BURIN_SOURCE_DIR "/configs/machines/generic-grbl-servo.toml");
  for (int level : {0, 1, 9}) {
    RasterOptions cairo_png{3, true}, fast_png{3, true};
    fast_png.fast_png_level = level;
    Raster a(m, "", cairo_png), b(m, "", fast_png);
    for (Raster* r : {&a, &b}) {  // two pens and a travel overlay: several colours
      r->draw(1, {10, 10}, {120, 80});
      r->draw(1, {120, 80}, {40, 200});
      r->draw(2, {15, 250}, {180, 20});
      r->travel({40, 200}, {15, 250});
    }
    const std::string dir = ::testing::TempDir();
    a.save(dir + "cairo.png");
    b.save(dir + "fast.png");
    const Surface sa = load_png(dir + "cairo.png"), sb = load_png(dir + "fast.png");
    ASSERT_EQ(cairo_surface_status(sb.get()), CAIRO_STATUS_SUCCESS) << "level " << level;
    const int w = cairo_image_surface_get_width(sa.get()),
              h = cairo_image_surface_get_height(sa.get());
    ASSERT_EQ(cairo_image_surface_get_width(sb.get()), w);
    ASSERT_EQ(cairo_image_surface_get_height(sb.get()), h);
    EXPECT_EQ(w, a.width_px());
    const unsigned char* pa = cairo_image_surface_get_data(sa.get());
    const unsigned char* pb = cairo_image_surface_get_data(sb.get());
    const int stride_a = cairo_image_surface_get_stride(sa.get());
    const int stride_b = cairo_image_surface_get_stride(sb.get());
    long differing = 0, inked = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const auto* qa = reinterpret_cast<const std::uint32_t*>(pa + y * stride_a) + x;
        const auto* qb = reinterpret_cast<const std::uint32_t*>(pb + y * stride_b) + x;
        differing += (*qa & 0xffffff) != (*qb & 0xffffff);
        inked += (*qa & 0xffffff) != 0xffffff;
      }
    EXPECT_EQ(differing, 0) << "level " << level;
    EXPECT_GT(inked, 1000);  // there is a picture to compare
  }
}

}  // namespace
}  // namespace burin::sim
