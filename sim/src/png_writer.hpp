// Internal to the rasterizer: a PNG encoder tuned for speed rather than size (burin watch
// redraws its preview on every save; cairo's encoder spends most of that time choosing row
// filters and compressing hard).
#pragma once
#include <cstdint>
#include <ostream>

namespace burin::sim {

// Writes a cairo RGB24 image (0x00RRGGBB words, `stride` bytes a row) as an 8-bit RGB PNG with
// no row filters, zlib at `level` (1 = fastest). Returns false if zlib or the stream failed.
bool write_png_fast(std::ostream& out, const unsigned char* data, int width, int height, int stride,
                    int level);

}  // namespace burin::sim
