// Grid fields of a hatching shape (paper Section 3): cols x rows cells over the shape's bbox,
// values at cell centres, row-major from the top row.
#pragma once
#include <cstddef>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/core/tensor.hpp"

namespace burin::core {

template <class T>
struct Grid {
  int cols = 0;
  int rows = 0;
  std::vector<T> values;  // size cols*rows, row-major from the top row

  Grid() = default;
  Grid(int c, int r, T fill) : cols(c), rows(r), values(std::size_t(c) * std::size_t(r), fill) {}
  T& at(int col, int row) {
    return values[std::size_t(row) * std::size_t(cols) + std::size_t(col)];
  }
  const T& at(int col, int row) const {
    return values[std::size_t(row) * std::size_t(cols) + std::size_t(col)];
  }
  std::size_t size() const { return values.size(); }
};

using ScalarGrid = Grid<double>;
using TensorGrid = Grid<Tensor>;

}  // namespace burin::core
