// Force-included before every float-build source: the standard headers first (so they keep
// their double), then double becomes float and burin becomes burin_f32 (no ODR clash with the
// ordinary build linked into the same program).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iosfwd>
#include <limits>
#include <new>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
typedef double f64_t;
#define BURIN_F64_DEFINED
#define double float
#define burin burin_f32
