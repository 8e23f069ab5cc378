// Ink of a PNG written by the simulator or `burin preview`: one byte per pixel, 1 where any
// channel is dark. Shared by the end-to-end suites that compare a plot with its preview.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace burin::test {

std::vector<std::uint8_t> png_ink(const std::string& path, int* width, int* height);

}  // namespace burin::test
