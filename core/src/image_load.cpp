// Greyscale images for tone targets: PNG through Cairo (field_image.cpp), JPEG through
// libjpeg-turbo, told apart by their signatures rather than by the file name.
// jpeglib.h needs size_t and FILE declared before it.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <csetjmp>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "burin/core/tone_target.hpp"

namespace burin::core {
namespace {

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void on_jpeg_error(j_common_ptr info) {
  auto* err = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, err->message);
  std::longjmp(err->jump, 1);
}

// Separate from the setjmp frame so no object with a destructor lives across the longjmp.
bool decode_jpeg(const std::string& bytes, GreyImage& img, char* message) {
  jpeg_decompress_struct info{};
  JpegError err{};
  info.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = on_jpeg_error;
  if (setjmp(err.jump)) {
    std::memcpy(message, err.message, JMSG_LENGTH_MAX);
    message[JMSG_LENGTH_MAX - 1] = '\0';
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_GRAYSCALE;  // libjpeg's own Y of YCbCr (Rec. 601 luma)
  jpeg_start_decompress(&info);
  img.width = int(info.output_width);
  img.height = int(info.output_height);
  img.darkness.assign(std::size_t(img.width) * std::size_t(img.height), 0.0);
  JSAMPLE* row = static_cast<JSAMPLE*>((*info.mem->alloc_small)(
      reinterpret_cast<j_common_ptr>(&info), JPOOL_IMAGE, info.output_width));
  while (info.output_scanline < info.output_height) {
    const std::size_t y = info.output_scanline;
    jpeg_read_scanlines(&info, &row, 1);
    for (std::size_t x = 0; x < std::size_t(img.width); ++x)
      img.darkness[y * std::size_t(img.width) + x] = 1.0 - row[x] / 255.0;
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

GreyImage decode_grey_jpeg(const std::string& bytes, const std::string& name) {
  GreyImage img;
  char message[JMSG_LENGTH_MAX] = {};
  if (!decode_jpeg(bytes, img, message))
    throw std::runtime_error(name + ": cannot read JPEG (" + message + ")");
  if (img.width <= 0 || img.height <= 0) throw std::runtime_error(name + ": empty JPEG");
  return img;
}

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

}  // namespace

GreyImage decode_grey_image(const std::string& bytes, const std::string& name) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto* head = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() >= 8 && std::memcmp(head, kPng, 8) == 0) return decode_grey_png(bytes, name);
  if (bytes.size() >= 3 && head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff)
    return decode_grey_jpeg(bytes, name);
  throw std::runtime_error(name + ": not a PNG or JPEG image");
}

GreyImage load_grey_image(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": cannot read");
  return decode_grey_image(bytes.str(), path);
}

std::string data_uri_bytes(const std::string& uri) {
  if (uri.rfind("data:", 0) != 0) return "";
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return "";
  const std::string head = uri.substr(5, comma - 5);
  if (head.size() < 7 || head.compare(head.size() - 7, 7, ";base64") != 0)
    return uri.substr(comma + 1);
  std::string out;
  int bits = 0, acc = 0;
  for (std::size_t i = comma + 1; i < uri.size(); ++i) {
    const int v = base64_value(uri[i]);
    if (v < 0) continue;  // padding and line breaks
    acc = ((acc << 6) | v) & 0xffffff;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(char((acc >> bits) & 0xff));
    }
  }
  return out;
}

}  // namespace burin::core
