#include "grbl_settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace burin::sim {

GrblSettings::GrblSettings(const MachineProfile& p)
    : values_{{0, 10},
              {1, 25},
              {2, 0},
              {3, 0},
              {4, 0},
              {5, 0},
              {6, 0},
              {10, 1},  // status report: MPos, no buffer state (GRBL's default)
              {11, p.junction_deviation},
              {12, 0.002},
              {13, 0},
              {20, 1},
              {21, 0},
              {22, 1},
              {23, 0},
              {24, 25},
              {25, 500},
              {26, 250},
              {27, 1},
              {30, static_cast<double>(std::max(p.servo_down, p.servo_up))},
              {31, 0},
              {32, 0},
              {100, 80},
              {101, 80},
              {102, 80},
              {110, p.travel_feed},
              {111, p.travel_feed},
              {112, p.z_feed},
              {120, p.acceleration},
              {121, p.acceleration},
              {122, p.acceleration},
              {130, p.travel_x},
              {131, p.travel_y},
              {132, 50}} {}

GrblStatus GrblSettings::store(int number, double value) {
  const auto it = std::find_if(values_.begin(), values_.end(),
                               [&](const auto& kv) { return kv.first == number; });
  if (it == values_.end()) return GrblStatus::invalid_statement;  // settings.c: no such $n
  if (!std::isfinite(value)) return GrblStatus::bad_number_format;
  if (value < 0) return GrblStatus::negative_value;
  // settings.c stores $0-$32 (except $11, $12, $24-$27) as integers: it truncates the value
  // into a byte (uint8_t); the model keeps it in that range.
  const bool integer = number < 100 && number != 11 && number != 12 && (number < 24 || number > 27);
  it->second = integer ? std::min(std::trunc(value), 255.0) : value;
  return GrblStatus::ok;
}

double GrblSettings::value(int number) const {
  for (const auto& [n, v] : values_)
    if (n == number) return v;
  return 0;
}

std::vector<std::string> GrblSettings::listing() const {
  std::vector<std::string> out;
  for (const auto& [n, v] : values_) {
    char b[48];
    std::snprintf(b, sizeof b, "$%d=%g", n, v);
    out.emplace_back(b);
  }
  return out;
}

}  // namespace burin::sim
