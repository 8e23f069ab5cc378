#include "burin/machine/ebb_moves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace burin::machine {

EbbLm ebb_lm(const long long ds[2], double seconds, double v0, double v1) {
  EbbLm m;
  const double ticks_d = std::max(1.0, std::round(seconds * kEbbIsrHz));
  m.ticks = uint32_t(ticks_d);
  for (int k = 0; k < 2; ++k) {
    m.steps[k] = int32_t(ds[k]);
    const long long s = std::llabs(ds[k]);
    if (s == 0) continue;
    // Rates (accumulator units per tick) at the move's ends, in the ratio of the path speeds,
    // with the average that makes s steps in `ticks` ticks.
    const double mean = double(s) * kEbbRateOne / ticks_d;
    const double r0 = 2 * mean * v0 / (v0 + v1), r1 = 2 * mean * v1 / (v0 + v1);
    long long rate = std::llround(r0);
    const long long accel = std::llround((r1 - r0) / ticks_d);
    // The firmware runs Rate - Accel/2 (C division) plus Accel per tick: after T ticks the
    // accumulator has T*(rate - accel/2) + accel*T*(T+1)/2. Rounding must never leave it
    // short of s steps at T, or a decelerating motor would stall or reverse.
    const long long T = m.ticks;
    const long double reached =
        (long double)T * (rate - accel / 2) + (long double)accel * T * (T + 1) / 2;
    const long double need = (long double)s * kEbbRateOne;
    if (reached < need) rate += (long long)std::ceil((need - reached) / T);
    m.rate[k] = int32_t(std::clamp<long long>(rate, 0, 0x7FFFFFFF));
    m.accel[k] = int32_t(accel);
  }
  return m;
}

std::string ebb_lm_text(const EbbLm& m) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "LM,%d,%d,%d,%d,%d,%d,3", m.rate[0], m.steps[0], m.accel[0],
                m.rate[1], m.steps[1], m.accel[1]);
  return buf;
}

EbbMoves ebb_moves_of_firmware(const std::string& version, bool* ok) {
  int v[3] = {0, 0, 0};
  const int n = std::sscanf(version.c_str(), "%d.%d.%d", &v[0], &v[1], &v[2]);
  if (ok) *ok = n >= 2;
  if (n < 2) return EbbMoves::lm;
  const bool lm = v[0] != 2 ? v[0] > 2 : v[1] >= 7;
  return lm ? EbbMoves::lm : EbbMoves::sm;
}

}  // namespace burin::machine
