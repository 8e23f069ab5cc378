// Status of the fixed-capacity containers (fixed_ring.hpp, fixed_vector.hpp), with stable numbers
// and a description table: a full container refuses a push with a status, never with an
// exception or a reallocation, so the engine and the firmware can use them without a heap.
#pragma once
#include <cstdint>

#include "burin/base/text_table.hpp"

namespace burin {

enum class FixedStatus : std::uint8_t {
  ok = 0,
  full = 1,   // push refused: size() == capacity(); the container is unchanged
  empty = 2,  // pop refused: nothing stored; the output is unchanged
};

inline constexpr TextRow<FixedStatus> kFixedStatusText[] = {
    {FixedStatus::ok, "ok"},
    {FixedStatus::full, "fixed-capacity container full"},
    {FixedStatus::empty, "fixed-capacity container empty"},
};

constexpr const char* describe(FixedStatus status) {
  return text_of(kFixedStatusText, status, "unknown status");
}

}  // namespace burin
