// Eigen lives here only (heavy templates). See burin/core/laplacian.hpp.
#include "burin/core/laplacian.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <list>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace burin::core {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Solver = Eigen::SimplicialLDLT<SparseMatrix>;

// One cached factorization: the effective pattern (after leaving out unreachable cells) fully
// determines the matrix, so equal patterns mean an equal system.
struct Factorization {
  int cols = 0, rows = 0;
  std::size_t hash = 0;
  std::vector<LaplaceRole> pattern;
  std::vector<int> unknown_index;  // per cell: row in the system, or -1
  std::size_t unknowns = 0;
  std::unique_ptr<Solver> solver;
};

constexpr std::size_t kCacheEntries = 4;  // a few shapes' patterns; factors are large

struct Cache {
  std::mutex mutex;
  std::list<std::shared_ptr<Factorization>> entries;  // most recently used first
  LaplaceCacheStats stats;
};
Cache& cache() {
  static Cache c;
  return c;
}

std::size_t hash_pattern(int cols, int rows, const std::vector<LaplaceRole>& pattern) {
  std::size_t h = 1469598103934665603ull ^ std::size_t(cols) ^ (std::size_t(rows) << 32);
  for (LaplaceRole r : pattern) h = (h ^ std::size_t(r)) * 1099511628211ull;
  return h;
}

// Unknowns not reachable from a known cell through non-excluded 4-neighbours become excluded.
std::vector<LaplaceRole> effective_pattern(int cols, int rows,
                                           const std::vector<LaplaceRole>& roles,
                                           std::size_t& unreachable) {
  std::vector<LaplaceRole> pattern = roles;
  std::vector<std::uint8_t> reached(roles.size(), 0);
  std::vector<int> queue;
  queue.reserve(roles.size());
  for (std::size_t i = 0; i < roles.size(); ++i)
    if (roles[i] == LaplaceRole::known) {
      reached[i] = 1;
      queue.push_back(int(i));
    }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head], c = i % cols, r = i / cols;
    const int next[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
    for (const auto& n : next) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= cols || n[1] >= rows) continue;
      const int j = n[1] * cols + n[0];
      if (reached[j] || roles[j] != LaplaceRole::unknown) continue;
      reached[j] = 1;
      queue.push_back(j);
    }
  }
  unreachable = 0;
  for (std::size_t i = 0; i < roles.size(); ++i)
    if (roles[i] == LaplaceRole::unknown && !reached[i]) {
      pattern[i] = LaplaceRole::excluded;
      ++unreachable;
    }
  return pattern;
}

std::shared_ptr<Factorization> factorize(int cols, int rows, std::vector<LaplaceRole> pattern,
                                         std::size_t hash) {
  auto f = std::make_shared<Factorization>();
  f->cols = cols;
  f->rows = rows;
  f->hash = hash;
  f->unknown_index.assign(pattern.size(), -1);
  for (std::size_t i = 0; i < pattern.size(); ++i)
    if (pattern[i] == LaplaceRole::unknown) f->unknown_index[i] = int(f->unknowns++);
  // Eq. 2 negated so the matrix is positive definite: deg*f_ij - sum(unknown neighbours) = rhs.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(f->unknowns * 5);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int row = f->unknown_index[std::size_t(r) * std::size_t(cols) + std::size_t(c)];
      if (row < 0) continue;
      double degree = 0;
      const int next[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= cols || n[1] >= rows) continue;
        const std::size_t j = std::size_t(n[1]) * std::size_t(cols) + std::size_t(n[0]);
        if (pattern[j] == LaplaceRole::excluded) continue;
        degree += 1;
        if (f->unknown_index[j] >= 0) triplets.emplace_back(row, f->unknown_index[j], -1.0);
      }
      triplets.emplace_back(row, row, degree);
    }
  SparseMatrix a(Eigen::Index(f->unknowns), Eigen::Index(f->unknowns));
  a.setFromTriplets(triplets.begin(), triplets.end());
  f->solver = std::make_unique<Solver>();
  if (f->unknowns > 0) {
    f->solver->compute(a);
    // Cannot happen for a reachable pattern (every component touches a constraint).
    if (f->solver->info() != Eigen::Success)
      throw std::runtime_error("grid-Laplacian factorization failed");
  }
  f->pattern = std::move(pattern);
  return f;
}

std::shared_ptr<Factorization> lookup_or_factorize(int cols, int rows,
                                                   std::vector<LaplaceRole> pattern, bool& reused) {
  const std::size_t hash = hash_pattern(cols, rows, pattern);
  Cache& c = cache();
  {
    std::lock_guard lock(c.mutex);
    for (auto it = c.entries.begin(); it != c.entries.end(); ++it) {
      const Factorization& e = **it;
      if (e.hash == hash && e.cols == cols && e.rows == rows && e.pattern == pattern) {
        auto found = *it;
        c.entries.erase(it);
        c.entries.push_front(found);
        ++c.stats.reuses;
        reused = true;
        return found;
      }
    }
  }
  auto f = factorize(cols, rows, std::move(pattern), hash);  // outside the lock: slow
  std::lock_guard lock(c.mutex);
  ++c.stats.factorizations;
  c.entries.push_front(f);
  if (c.entries.size() > kCacheEntries) c.entries.pop_back();
  reused = false;
  return f;
}

}  // namespace

LaplaceResult solve_grid_laplacian(int cols, int rows, const std::vector<LaplaceRole>& roles,
                                   const std::vector<std::vector<double>*>& fields) {
  LaplaceResult result;
  const std::size_t cells = std::size_t(cols) * std::size_t(rows);
  if (cols <= 0 || rows <= 0 || roles.size() != cells)
    throw std::invalid_argument("solve_grid_laplacian: roles do not match the grid");
  for (const auto* f : fields)
    if (f == nullptr || f->size() != cells)
      throw std::invalid_argument("solve_grid_laplacian: field does not match the grid");

  auto pattern = effective_pattern(cols, rows, roles, result.unreachable);
  auto fac = lookup_or_factorize(cols, rows, std::move(pattern), result.reused_factorization);
  result.unknowns = fac->unknowns;
  if (fac->unknowns == 0 || fields.empty()) return result;

  // Right-hand sides: the known neighbours' values, one column per field.
  const auto n = Eigen::Index(fac->unknowns);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, Eigen::Index(fields.size()));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int row = fac->unknown_index[std::size_t(r) * std::size_t(cols) + std::size_t(c)];
      if (row < 0) continue;
      const int next[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
      for (const auto& nb : next) {
        if (nb[0] < 0 || nb[1] < 0 || nb[0] >= cols || nb[1] >= rows) continue;
        const std::size_t j = std::size_t(nb[1]) * std::size_t(cols) + std::size_t(nb[0]);
        if (fac->pattern[j] != LaplaceRole::known) continue;
        for (std::size_t k = 0; k < fields.size(); ++k)
          rhs(row, Eigen::Index(k)) += (*fields[k])[j];
      }
    }
  const Eigen::MatrixXd x = fac->solver->solve(rhs);
  for (std::size_t i = 0; i < cells; ++i) {
    const int row = fac->unknown_index[i];
    if (row < 0) continue;
    for (std::size_t k = 0; k < fields.size(); ++k) (*fields[k])[i] = x(row, Eigen::Index(k));
  }
  return result;
}

LaplaceCacheStats laplacian_cache_stats() {
  std::lock_guard lock(cache().mutex);
  return cache().stats;
}

void clear_laplacian_cache() {
  std::lock_guard lock(cache().mutex);
  cache().entries.clear();
  cache().stats = {};
}

}  // namespace burin::core
