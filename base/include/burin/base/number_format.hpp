// Decimal numbers for every writer (marks JSON and SVG, G-code, HPGL, plot SVG, the simulator's
// move log) and for messages: fixed decimals by std::to_chars, trailing zeros and a lone "-0"
// dropped, so the same value always gives the same bytes. glibc's printf float path
// (multi-precision division per digit) was 45 % of a whole `burin hatch` run on the benchmark
// square.
#pragma once
#include <string>

namespace burin {

// Appends `value` rounded to `decimals` places (0..17), correctly rounded from the exact
// binary value (as printf's "%.*f" is), then without trailing zeros; "inf"/"nan" as printf.
void append_fixed(std::string& out, double value, int decimals);
std::string format_fixed(double value, int decimals);
// For messages: six significant digits, exponent form for very large or small values (as
// printf's "%.6g": 12.5, 1e-09, 1.23457e+08, inf).
std::string format_short(double value);

}  // namespace burin
