// PNG (ISO/IEC 15948): signature, IHDR, one IDAT holding the zlib stream, IEND; each chunk is
// length, type, data and the CRC-32 of type and data.
#include "png_writer.hpp"

#include <zlib.h>

#include <string>
#include <vector>

namespace burin::sim {

namespace {

void put_u32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += char((v >> shift) & 255);
}

void put_chunk(std::ostream& out, const char* type, const unsigned char* data, std::size_t n) {
  std::string head;
  put_u32(head, std::uint32_t(n));
  head.append(type, 4);
  uLong crc = crc32(0, reinterpret_cast<const Bytef*>(type), 4);
  if (n > 0) crc = crc32(crc, data, uInt(n));
  std::string tail;
  put_u32(tail, std::uint32_t(crc));
  out.write(head.data(), std::streamsize(head.size()));
  out.write(reinterpret_cast<const char*>(data), std::streamsize(n));
  out.write(tail.data(), std::streamsize(tail.size()));
}

}  // namespace

bool write_png_fast(std::ostream& out, const unsigned char* data, int width, int height, int stride,
                    int level) {
  // Rows of filter byte 0 (none) and RGB triples.
  const std::size_t row_bytes = 1 + std::size_t(width) * 3;
  std::vector<unsigned char> raw(row_bytes * std::size_t(height));
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::ptrdiff_t(y) * stride);
    unsigned char* o = raw.data() + std::size_t(y) * row_bytes;
    *o++ = 0;
    for (int x = 0; x < width; ++x) {
      *o++ = (row[x] >> 16) & 255;
      *o++ = (row[x] >> 8) & 255;
      *o++ = row[x] & 255;
    }
  }
  uLongf packed_size = compressBound(uLong(raw.size()));
  std::vector<unsigned char> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), uLong(raw.size()), level) != Z_OK)
    return false;
  static const unsigned char kSignature[] = {137, 80, 78, 71, 13, 10, 26, 10};
  out.write(reinterpret_cast<const char*>(kSignature), sizeof kSignature);
  std::string ihdr;
  put_u32(ihdr, std::uint32_t(width));
  put_u32(ihdr, std::uint32_t(height));
  ihdr +=
      std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, no filter set, no interlace
  put_chunk(out, "IHDR", reinterpret_cast<const unsigned char*>(ihdr.data()), ihdr.size());
  put_chunk(out, "IDAT", packed.data(), packed_size);
  put_chunk(out, "IEND", nullptr, 0);
  return out.good();
}

}  // namespace burin::sim
