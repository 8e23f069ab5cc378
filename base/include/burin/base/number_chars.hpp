// The one rule for how a fixed-decimal number ends, freestanding (the firmware's G-code uses it):
// trailing zeros after the point dropped, then a bare point, and a lone "-0" written "0".
#pragma once

namespace burin {

// Trims the digits in [first, last) ("-12.500", "-0.000") in place; returns the new end.
inline char* trim_fixed(char* first, char* last) {
  bool point = false;
  for (const char* c = first; c != last; ++c) point = point || *c == '.';
  if (point) {
    while (last[-1] == '0') --last;
    if (last[-1] == '.') --last;
  }
  if (last - first == 2 && first[0] == '-' && first[1] == '0') {
    first[0] = '0';
    last = first + 1;
  }
  return last;
}

}  // namespace burin
