// The cell-linked grid finds exactly the pairs a brute-force search finds.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "wallbench/neighbour_grid.hpp"

using wallbench::NeighbourGrid;

TEST(NeighbourGrid, MatchesBruteForceOnRandomParticles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  const std::size_t n = 3000;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = u(rng);
    y[i] = 0.5 * u(rng);
  }
  for (double radius : {0.05, 0.11}) {
    NeighbourGrid grid;
    grid.build(x.data(), y.data(), n, radius);
    std::size_t pairs_grid = 0, pairs_brute = 0;
    for (std::size_t i = 0; i < n; i += 7) {
      std::set<std::uint32_t> found, expected;
      grid.for_each_neighbour(x[i], y[i], x.data(), y.data(), radius, [&](std::uint32_t j, double dx, double dy, double r2) {
        found.insert(j);
        EXPECT_DOUBLE_EQ(dx, x[i] - x[j]);
        EXPECT_DOUBLE_EQ(r2, dx * dx + dy * dy);
      });
      for (std::size_t j = 0; j < n; ++j) {
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        if (dx * dx + dy * dy < radius * radius) expected.insert(static_cast<std::uint32_t>(j));
      }
      EXPECT_EQ(found, expected) << "particle " << i;
      pairs_grid += found.size();
      pairs_brute += expected.size();
    }
    EXPECT_EQ(pairs_grid, pairs_brute);
    EXPECT_GT(pairs_brute, n / 7);  // the test does exercise neighbours
  }
}

TEST(NeighbourGrid, OrderIsAPermutationSortedByCell) {
  std::vector<double> x{0.95, 0.05, 0.55, 0.15}, y{0.05, 0.05, 0.05, 0.05};
  NeighbourGrid grid;
  grid.build(x.data(), y.data(), x.size(), 0.5);
  auto order = grid.order();
  ASSERT_EQ(order.size(), 4u);
  for (std::size_t k = 1; k < order.size(); ++k) EXPECT_LE(std::floor(x[order[k - 1]] / 0.5), std::floor(x[order[k]] / 0.5));
  std::sort(order.begin(), order.end());
  for (std::uint32_t k = 0; k < 4; ++k) EXPECT_EQ(order[k], k);
}

TEST(NeighbourGrid, FarAwayParticlesDoNotBlowUpTheGrid) {
  // An escaped particle far from the rest must not allocate a grid of (distance/cell)² cells.
  std::vector<double> x{0.0, 0.01, 1.0e7}, y{0.0, 0.0, 1.0e7};
  NeighbourGrid grid;
  grid.build(x.data(), y.data(), x.size(), 0.05);
  int count = 0;
  grid.for_each_neighbour(0.0, 0.0, x.data(), y.data(), 0.05, [&](std::uint32_t, double, double, double) { ++count; });
  EXPECT_EQ(count, 2);
}
