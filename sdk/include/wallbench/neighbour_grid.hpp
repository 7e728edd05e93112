#pragma once
// Cell-linked neighbour grid (dissertation appendix D: a background grid with cells of the kernel
// support, only the 3×3 block around a particle is searched). Built by a counting sort, so the
// particles of one cell are contiguous in `order()`; the core also re-sorts its arrays in this
// order periodically for memory locality. Header-only and templated so that a pair loop inlines
// the visitor: no virtual call or std::function per pair.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace wallbench {

class NeighbourGrid {
 public:
  // Bins n points. `cell` must be >= the interaction radius. The box is the bounding box of the
  // points (plus one cell), so the grid never has to know the container.
  void build(const double* x, const double* y, std::size_t n, double cell) {
    cell_ = cell;
    inv_cell_ = 1.0 / cell;
    n_ = n;
    if (n == 0) {
      nx_ = ny_ = 1;
      start_.assign(2, 0);
      order_.clear();
      cell_of_.clear();
      return;
    }
    double xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0];
    for (std::size_t i = 1; i < n; ++i) {
      xmin = std::min(xmin, x[i]);
      xmax = std::max(xmax, x[i]);
      ymin = std::min(ymin, y[i]);
      ymax = std::max(ymax, y[i]);
    }
    // Guard against runaway particles making a huge grid: cap the cell count.
    const double span_x = xmax - xmin, span_y = ymax - ymin;
    const double max_cells = 4.0e6;
    if ((span_x * inv_cell_ + 3) * (span_y * inv_cell_ + 3) > max_cells || !std::isfinite(span_x + span_y)) {
      const double grow = std::sqrt((span_x * inv_cell_ + 3) * (span_y * inv_cell_ + 3) / max_cells);
      if (std::isfinite(grow)) {
        cell_ *= grow;
        inv_cell_ = 1.0 / cell_;
      }
    }
    x0_ = xmin - cell_;
    y0_ = ymin - cell_;
    nx_ = std::max<std::int64_t>(1, static_cast<std::int64_t>((xmax - x0_) * inv_cell_) + 2);
    ny_ = std::max<std::int64_t>(1, static_cast<std::int64_t>((ymax - y0_) * inv_cell_) + 2);
    const std::size_t ncell = static_cast<std::size_t>(nx_ * ny_);
    start_.assign(ncell + 1, 0);
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t c = static_cast<std::uint32_t>(cell_index(x[i], y[i]));
      cell_of_[i] = c;
      ++start_[c + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
    order_.resize(n);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Calls f(begin, end) once per grid row for the contiguous run [begin, end) of positions in
  // `order()` whose cells cover the square of half-width `radius` around p. The points of one row of
  // cells are contiguous in the cell order, so a pair loop over data gathered in that order reads
  // unit-stride memory without an index per candidate, and the compiler can vectorise it.
  template <class F>
  void for_each_candidate_run(double px, double py, double radius, F&& f) const {
    if (n_ == 0) return;
    const std::int64_t ci = clamp_x(static_cast<std::int64_t>(std::floor((px - x0_) * inv_cell_)));
    const std::int64_t cj = clamp_y(static_cast<std::int64_t>(std::floor((py - y0_) * inv_cell_)));
    const std::int64_t reach = this->reach(radius);
    const std::int64_t col_lo = std::max<std::int64_t>(0, ci - reach), col_hi = std::min(nx_ - 1, ci + reach);
    for (std::int64_t jj = std::max<std::int64_t>(0, cj - reach); jj <= std::min(ny_ - 1, cj + reach); ++jj) {
      const std::int64_t row = jj * nx_;
      const std::uint32_t begin = start_[row + col_lo], end = start_[row + col_hi + 1];
      if (begin < end) f(begin, end);
    }
  }

  // The forward half of the stencil of the point at position k of `order()` (located at p): calls
  // f(begin, end) for the runs of positions after k whose cells can hold a neighbour within
  // `radius` — the rest of k's own row of cells, then the `reach` rows above. Every pair of points
  // within `radius` is visited exactly once over all k, from its earlier point in the cell order.
  template <class F>
  void for_each_forward_run(std::uint32_t k, double px, double py, double radius, F&& f) const {
    if (n_ == 0) return;
    const std::int64_t ci = clamp_x(static_cast<std::int64_t>(std::floor((px - x0_) * inv_cell_)));
    const std::int64_t cj = clamp_y(static_cast<std::int64_t>(std::floor((py - y0_) * inv_cell_)));
    const std::int64_t reach = this->reach(radius);
    const std::int64_t col_lo = std::max<std::int64_t>(0, ci - reach), col_hi = std::min(nx_ - 1, ci + reach);
    const std::uint32_t own_end = start_[cj * nx_ + col_hi + 1];
    if (k + 1 < own_end) f(k + 1, own_end);
    for (std::int64_t jj = cj + 1; jj <= std::min(ny_ - 1, cj + reach); ++jj) {
      const std::uint32_t begin = start_[jj * nx_ + col_lo], end = start_[jj * nx_ + col_hi + 1];
      if (begin < end) f(begin, end);
    }
  }

  // Rows of cells and the first position of each row in `order()` (row r spans
  // [row_start(r), row_start(r + 1))), for splitting the points into bands of whole rows.
  std::int64_t rows() const { return ny_; }
  std::uint32_t row_start(std::int64_t r) const { return start_[std::min(r, ny_) * nx_]; }
  // How many rows (and columns) of cells on each side a search of `radius` spans.
  std::int64_t reach(double radius) const { return radius <= cell_ ? 1 : static_cast<std::int64_t>(std::ceil(radius * inv_cell_)); }

  // Calls f(j, dx, dy, r2) for every point j with r2 = |p − x_j|² < radius², dx = px − x_j.
  template <class F>
  void for_each_neighbour(double px, double py, const double* x, const double* y, double radius, F&& f) const {
    const double r2max = radius * radius;
    for_each_candidate_run(px, py, radius, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t j = order_[k];
        const double dx = px - x[j], dy = py - y[j];
        const double r2 = dx * dx + dy * dy;
        if (r2 < r2max) f(j, dx, dy, r2);
      }
    });
  }

  const std::vector<std::uint32_t>& order() const { return order_; }
  double cell_size() const { return cell_; }
  std::size_t size() const { return n_; }

 private:
  std::int64_t clamp_x(std::int64_t i) const { return std::clamp<std::int64_t>(i, 0, nx_ - 1); }
  std::int64_t clamp_y(std::int64_t j) const { return std::clamp<std::int64_t>(j, 0, ny_ - 1); }
  std::int64_t cell_index(double px, double py) const {
    const std::int64_t i = clamp_x(static_cast<std::int64_t>(std::floor((px - x0_) * inv_cell_)));
    const std::int64_t j = clamp_y(static_cast<std::int64_t>(std::floor((py - y0_) * inv_cell_)));
    return j * nx_ + i;
  }

  double cell_ = 1.0, inv_cell_ = 1.0, x0_ = 0.0, y0_ = 0.0;
  std::int64_t nx_ = 1, ny_ = 1;
  std::size_t n_ = 0;
  std::vector<std::uint32_t> start_, order_, cell_of_;
};

}  // namespace wallbench
