#include "burin/base/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "burin/base/error.hpp"

namespace burin {

namespace {
constexpr std::size_t kMaxFileBytes = std::size_t(512) << 20;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0 || std::size_t(size) > kMaxFileBytes)
    throw InputError(path, "", "not a readable file of at most 512 MiB");
  in.seekg(0);
  std::string text(std::size_t(size), '\0');
  in.read(text.data(), size);
  if (!in) throw InputError(path, "", "read failed");
  return text;
}

}  // namespace burin
