// Copyright (c) 2026 The Gaussian_sphere_sampling authors.
// All rights reserved.
//
// This file is part of the Gaussian_sphere_sampling package, proposed for CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Gaussian_sphere_sampling authors
//
// The cells of a uniform grid hashed by their coordinates, as the grid of the
// input faces (Face_grid.h) and the pairing of changed faces with their
// neighbours (Overlapping_boxes.h) number them: at most 2^20 cells a side,
// so that a cell's three coordinates fit a 64-bit key.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_GRID_CELLS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_GRID_CELLS_H

#include <array>
#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

typedef std::array<std::int64_t, 3> Grid_cell;

constexpr std::int64_t grid_cells_per_side = std::int64_t(1) << 20;

// The cell coordinate of x on an axis whose cells start at `low`, 1 /
// inverse_size wide, clamped to the grid. Truncation is the floor where it
// is taken, on positive values: std::floor is a library call without SSE4.1,
// and on the subdivided bunny at level 3 the grid of the input faces spent a
// tenth of the flip pass's samples here.
inline std::int64_t grid_coordinate(double x, double low, double inverse_size)
{
  const double c = (x - low) * inverse_size;
  return c <= 0 ? 0 : (c >= double(grid_cells_per_side) ? grid_cells_per_side : std::int64_t(c));
}

inline std::uint64_t grid_key(const Grid_cell& c)
{
  return std::uint64_t(c[0]) | (std::uint64_t(c[1]) << 21) | (std::uint64_t(c[2]) << 42);
}

// The first slot of key k in an open-addressing table of `slots` slots, a
// power of two: a multiplicative mix, so that neighbouring cells spread over
// the table.
inline std::size_t grid_slot(std::uint64_t k, std::size_t slots)
{
  k ^= k >> 31;
  k *= 0x9e3779b97f4a7c15ULL;
  return std::size_t(k >> 17) & (slots - 1);
}

// Calls f(c) for each cell c from `low` to `high`, both included.
template <typename F>
void for_each_grid_cell(const Grid_cell& low, const Grid_cell& high, const F& f)
{
  Grid_cell c;
  for(c[0] = low[0]; c[0] <= high[0]; ++c[0])
    for(c[1] = low[1]; c[1] <= high[1]; ++c[1])
      for(c[2] = low[2]; c[2] <= high[2]; ++c[2])
        f(c);
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_GRID_CELLS_H
