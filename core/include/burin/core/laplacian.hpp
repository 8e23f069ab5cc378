// Grid-Laplacians (paper Eq. 2): interpolate smooth fields from Dirichlet constraints on a
// cols x rows grid, four-neighbour form, solved with Eigen's SimplicialLDLT. The Eigen templates
// live in core/src/laplacian.cpp alone; this header keeps them out of every other unit.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace burin::core {

// Role of a cell in the system (stable numbers: stored in the cache key).
enum class LaplaceRole : std::uint8_t {
  unknown = 0,   // solved for, if reachable from a known cell (else left as it was)
  known = 1,     // Dirichlet constraint: keeps its value and feeds its neighbours
  excluded = 2,  // not part of the system at all (dead cells in multi-dir); keeps its value
};

struct LaplaceResult {
  std::size_t unknowns = 0;     // cells solved for
  std::size_t unreachable = 0;  // unknown cells left out: no 4-neighbour path to a known cell
  bool reused_factorization = false;
};

// Solves Eq. 2 for every field in `fields` (each cols*rows values, row-major, in and out) with
// one shared factorization. Cells on the grid border simply have fewer neighbours (natural
// boundary). Unknown cells that cannot reach a known cell through 4-neighbour paths avoiding
// excluded cells are left out, so the system is always positive definite and never fails.
// The factorization is cached process-wide, keyed by (cols, rows, pattern of roles): repeated
// solves on an unchanged constraint pattern skip analysis and factorization.
LaplaceResult solve_grid_laplacian(int cols, int rows, const std::vector<LaplaceRole>& roles,
                                   const std::vector<std::vector<double>*>& fields);

struct LaplaceCacheStats {
  std::size_t factorizations = 0;  // symbolic analysis + numeric factorization done
  std::size_t reuses = 0;          // solves that reused a cached factorization
};
LaplaceCacheStats laplacian_cache_stats();
void clear_laplacian_cache();

}  // namespace burin::core
