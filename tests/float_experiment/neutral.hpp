// The interface between the float engine build (engine sources with double spelled float) and
// the ordinary host code: only f64_t (always the real double), ints and pointers cross it.
#pragma once
#include <cstddef>
#include <cstdint>
#ifndef BURIN_F64_DEFINED
#define BURIN_F64_DEFINED
typedef double f64_t;
#endif

struct NeutralShape {
  const char* name;
  int pen, cols, rows, seeding;
  f64_t bbox[4], step;
  const f64_t *width, *spacing, *tensors;     // cells, cells, 3 cells
  const f64_t *mask_points, *barrier_points;  // x y pairs
  const std::uint32_t *mask_ends, *barrier_ends;
  std::uint32_t mask_curves, barrier_curves;
};

using NeutralEmit = void (*)(void* context, const f64_t* xyw, std::size_t points);

// Runs the engine compiled with float as its scalar; returns its EngineStatus number.
int hatch_f32(const NeutralShape& shape, NeutralEmit emit, void* context);
