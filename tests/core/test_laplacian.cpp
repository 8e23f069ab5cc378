#include <gtest/gtest.h>

#include "burin/core/laplacian.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

std::size_t at(int cols, int c, int r) {
  return std::size_t(r) * std::size_t(cols) + std::size_t(c);
}

TEST(Laplacian, LinearDirichletDataGivesTheLinearField) {
  const int cols = 37, rows = 23;
  auto linear = [](int c, int r) { return 2.5 * c - 1.25 * r + 7.0; };
  auto other = [](int c, int r) { return -0.5 * c + 3.0 * r - 2.0; };
  std::vector<LaplaceRole> roles(std::size_t(cols * rows), LaplaceRole::unknown);
  std::vector<double> f(roles.size(), 0.0), g(roles.size(), 100.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (c == 0 || r == 0 || c == cols - 1 || r == rows - 1) {
        roles[at(cols, c, r)] = LaplaceRole::known;
        f[at(cols, c, r)] = linear(c, r);
        g[at(cols, c, r)] = other(c, r);
      }
  const LaplaceResult res = solve_grid_laplacian(cols, rows, roles, {&f, &g});
  EXPECT_EQ(res.unknowns, std::size_t((cols - 2) * (rows - 2)));
  EXPECT_EQ(res.unreachable, 0u);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      EXPECT_NEAR(f[at(cols, c, r)], linear(c, r), 1e-9) << c << "," << r;
      EXPECT_NEAR(g[at(cols, c, r)], other(c, r), 1e-9) << c << "," << r;
    }
}

TEST(Laplacian, RepeatedPatternReusesTheFactorization) {
  clear_laplacian_cache();
  const int cols = 20, rows = 10;
  std::vector<LaplaceRole> roles(std::size_t(cols * rows), LaplaceRole::unknown);
  roles[at(cols, 0, 0)] = roles[at(cols, 19, 9)] = LaplaceRole::known;
  std::vector<double> a(roles.size(), 0.0);
  a[at(cols, 0, 0)] = 1;
  a[at(cols, 19, 9)] = 3;
  EXPECT_FALSE(solve_grid_laplacian(cols, rows, roles, {&a}).reused_factorization);
  std::vector<double> b(roles.size(), 0.0);
  b[at(cols, 0, 0)] = 10;  // new values, same pattern
  b[at(cols, 19, 9)] = 30;
  EXPECT_TRUE(solve_grid_laplacian(cols, rows, roles, {&b}).reused_factorization);
  // Linear in the data: the second solution is ten times the first.
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], 10 * a[i], 1e-9);
  EXPECT_EQ(laplacian_cache_stats().factorizations, 1u);
  EXPECT_EQ(laplacian_cache_stats().reuses, 1u);
  roles[at(cols, 5, 5)] = LaplaceRole::known;  // a changed pattern factorizes anew
  EXPECT_FALSE(solve_grid_laplacian(cols, rows, roles, {&b}).reused_factorization);
  EXPECT_EQ(laplacian_cache_stats().factorizations, 2u);
}

TEST(Laplacian, ExcludedWallsCutOffUnreachablePocketsWhichKeepTheirValues) {
  const int cols = 12, rows = 12;
  std::vector<LaplaceRole> roles(std::size_t(cols * rows), LaplaceRole::unknown);
  std::vector<double> f(roles.size(), -7.0);
  // A ring of excluded cells around the 4x4 block (4..7, 4..7).
  for (int i = 3; i <= 8; ++i) {
    roles[at(cols, i, 3)] = roles[at(cols, i, 8)] = LaplaceRole::excluded;
    roles[at(cols, 3, i)] = roles[at(cols, 8, i)] = LaplaceRole::excluded;
  }
  roles[at(cols, 0, 0)] = LaplaceRole::known;
  f[at(cols, 0, 0)] = 2.0;
  const LaplaceResult res = solve_grid_laplacian(cols, rows, roles, {&f});
  EXPECT_EQ(res.unreachable, 16u);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const bool pocket = c >= 4 && c <= 7 && r >= 4 && r <= 7;
      const bool wall = roles[at(cols, c, r)] == LaplaceRole::excluded;
      // One constraint: the harmonic solution with natural borders is that constant.
      const double expected = pocket || wall ? -7.0 : 2.0;
      EXPECT_NEAR(f[at(cols, c, r)], expected, 1e-9) << c << "," << r;
    }
}

TEST(Laplacian, NoConstraintsMeansNothingChanges) {
  std::vector<LaplaceRole> roles(6, LaplaceRole::unknown);
  std::vector<double> f{1, 2, 3, 4, 5, 6};
  const LaplaceResult res = solve_grid_laplacian(3, 2, roles, {&f});
  EXPECT_EQ(res.unknowns, 0u);
  EXPECT_EQ(res.unreachable, 6u);
  EXPECT_EQ(f, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

}  // namespace
}  // namespace burin
