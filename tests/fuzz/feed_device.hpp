// Fuzzer input as serial bytes into a simulated device: fixed-size chunks with simulated time
// advancing between them, answers drained. Shared by the G-code and HP-GL fuzzers.
#pragma once
#include <cstddef>
#include <string_view>

#include "burin/sim/device.hpp"

inline void feed_device(const burin::MachineProfile& profile, std::string_view input,
                        std::size_t chunk) {
  auto device = burin::sim::make_device(profile, {}, 0);
  double t = 0;  // s
  for (std::size_t i = 0; i < input.size(); i += chunk) {
    device->receive(input.substr(i, chunk), t);
    device->advance(t);
    device->take_output(t);
    t += 0.01;
  }
}
