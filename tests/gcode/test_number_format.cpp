// Number formatting of every writer (burin/base/number_format.hpp): std::to_chars must
// give the bytes glibc's printf gave before it (the oracle here), so marks, G-code, HPGL and
// SVG output stay byte-identical across the change. Random values over many magnitudes and the
// halfway cases where rounding direction matters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "burin/base/number_chars.hpp"
#include "burin/base/number_format.hpp"

namespace burin::gcode {
namespace {

std::string printf_rule(double v, int decimals) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

TEST(NumberFormat, MatchesPrintfOnRandomValues) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-12, 12), decimals(0, 6);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const int d = decimals(rng);
    ASSERT_EQ(format_fixed(v, d), printf_rule(v, d)) << v << " with " << d << " decimals";
    ++checked;
  }
  EXPECT_EQ(checked, 200000);
}

TEST(NumberFormat, MatchesPrintfOnHalfwayAndEdgeValues) {
  // Decimal halfway points are rarely exact in binary; those that are (k + 0.5) / 2^n round to
  // even in both, the others by their exact binary value.
  for (int k = -2000; k <= 2000; ++k)
    for (int d = 0; d <= 4; ++d) {
      const double v = (k + 0.5) / std::pow(10.0, d);
      ASSERT_EQ(format_fixed(v, d), printf_rule(v, d)) << v << " with " << d << " decimals";
      const double w = k / 8.0 + 1.0 / 16;  // exact binary halfway at 3 decimals (x.xxx5)
      ASSERT_EQ(format_fixed(w, 3), printf_rule(w, 3)) << w;
    }
  for (double v : {0.0, -0.0, 1e300, -1e300, 5e-324, 123456789012345678.0, 0.5, 1.5, 2.5})
    for (int d = 0; d <= 6; ++d) EXPECT_EQ(format_fixed(v, d), printf_rule(v, d)) << v;
}

TEST(NumberFormat, AppendsWithoutTouchingWhatIsThere) {
  std::string s = "X";
  append_fixed(s, 12.5, 3);
  append_fixed(s, -0.0004, 3);
  EXPECT_EQ(s, "X12.50");
}

// Messages print numbers as printf's "%.6g" did (the scene reader, placement, SVG import).
TEST(NumberFormat, ShortFormMatchesPrintfG6) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 100000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng) / 10.0 * (i % 2 ? 1 : 0.1));
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    ASSERT_EQ(format_short(v), buf) << v;
  }
  for (double v :
       {0.0, 12.5, 1e-9, 123456789.0, 1e308, -2.5e-7, std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    EXPECT_EQ(format_short(v), buf) << v;
  }
}

// The ending rule on its own, as the firmware applies it to digits it made itself.
TEST(NumberFormat, TrimFixedEndsDigitsAsTheWriters) {
  for (const auto& [in, want] : {std::pair<std::string, std::string>{"-0.000", "0"},
                                 {"12.500", "12.5"},
                                 {"100", "100"},
                                 {"-1.0", "-1"},
                                 {"0.000", "0"},
                                 {"-0", "0"},
                                 {"-0.010", "-0.01"},
                                 {"", ""}}) {
    std::string text = in;
    char* end = trim_fixed(text.data(), text.data() + text.size());
    EXPECT_EQ(std::string(text.data(), end), want) << in;
  }
}

}  // namespace
}  // namespace burin::gcode
