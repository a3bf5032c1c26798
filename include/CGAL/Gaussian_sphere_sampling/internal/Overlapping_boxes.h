// Copyright (c) 2026 The Gaussian_sphere_sampling authors.
// All rights reserved.
//
// This file is part of the Gaussian_sphere_sampling package, proposed for CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The pairs of overlapping boxes between a few boxes (the faces that a
// contraction or a flip pass changed) and many (every live face), from a
// uniform grid of the few, hashed by cell: the self-intersection test of
// repair_self_intersections.h.
//
// Why not CGAL's box_intersection_d(): it sorts both sets, and the later
// iterations change a hundred faces of ten thousand. On the subdivided bunny
// (1.2 million faces) at level 3, its test took 2 ms an iteration for 90
// changed faces of 12,000, and 0.50 s of the 2.9 s call over the 90
// iterations; with the grid (and the quicker rejection of faces_intersect())
// 0.24 s. The grid is two linear passes over the few and one over the many.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_OVERLAPPING_BOXES_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_OVERLAPPING_BOXES_H

#include <CGAL/Gaussian_sphere_sampling/internal/Grid_cells.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// A box and the number of what it bounds.
struct Numbered_box
{
  CGAL::Bbox_3 box;
  Index id;
};

// Whether two closed boxes meet (as box_intersection_d()'s default, closed,
// topology: boxes that touch overlap).
inline bool boxes_meet(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b)
{
  for(int k = 0; k < 3; ++k)
    if(a.max(k) < b.min(k) || b.max(k) < a.min(k))
      return false;
  return true;
}

// Calls report(x, j) once for each x of `few` and each j < many whose boxes
// meet, in no particular order. box_of(j, b) sets b to the box of j and
// returns true, or returns false if j has none (a removed face): the many
// are read once, and their boxes are not stored.
template <typename BoxOf, typename Report>
void for_each_overlapping_pair(const std::vector<Numbered_box>& few, std::size_t many, const BoxOf& box_of,
                               const Report& report)
{
  if(few.empty() || many == 0)
    return;
  // The grid covers the few; a box of the many beyond it meets none of them.
  CGAL::Bbox_3 span = few.front().box;
  double extents = 0;
  for(const Numbered_box& b : few) {
    span += b.box;
    extents += (std::max)({b.box.xmax() - b.box.xmin(), b.box.ymax() - b.box.ymin(), b.box.zmax() - b.box.zmin()});
  }
  double extent = 0;
  for(int k = 0; k < 3; ++k)
    extent = (std::max)(extent, span.max(k) - span.min(k));

  // Cells of twice the mean extent of the few: a box meets about three
  // (cells of once the extent made the test of the subdivided bunny's later
  // iterations 1.2 times slower, by the candidates of more cells; four
  // times, no faster). Cells grow until the few meet at most 8 cells each,
  // so that boxes far longer than the others (slivers) cannot make the grid
  // quadratic. Cells are numbered and hashed as in Grid_cells.h.
  double size = (std::max)({2 * extents / double(few.size()), extent / double(grid_cells_per_side),
                            (std::numeric_limits<double>::min)()});
  double inverse_size = 1 / size;
  typedef Grid_cell Cell;
  auto cells_of = [&](const CGAL::Bbox_3& b, Cell& low, Cell& high) {
    for(int k = 0; k < 3; ++k) {
      low[k] = grid_coordinate(b.min(k), span.min(k), inverse_size);
      high[k] = grid_coordinate(b.max(k), span.min(k), inverse_size);
    }
    return std::size_t(high[0] - low[0] + 1) * std::size_t(high[1] - low[1] + 1) * std::size_t(high[2] - low[2] + 1);
  };
  std::size_t entries = 0;
  for(;;) {
    entries = 0;
    Cell low, high;
    for(const Numbered_box& b : few)
      entries += cells_of(b.box, low, high);
    if(entries <= 8 * few.size() || size >= extent)
      break;
    size *= 2;
    inverse_size = 1 / size;
  }

  // The cells met by the few, in an open-addressing table of their keys;
  // each holds a range of `members`, numbers into the few (two passes:
  // count, then place). What the scan below reads of a member, its box and
  // its lowest cell, is one record of 64 bytes, one read where the box and
  // the cell were two arrays (on the subdivided bunny's first iteration at
  // level 3: 44,000 boxes, 62 members a cell met, 7.4 million checks). With
  // the checks below without branches, the test of the subdivided bunny at
  // level 3 took 0.26 -> 0.24 s in the first iteration and 0.33 -> 0.32 s
  // in the 89 after it (medians of 3), and the call on triceratops at level
  // 1 was 4 % quicker. The record is 16 bytes a box more than the lowest and highest
  // cells it replaces (the highest is computed again to place the members):
  // the peak memory of the 1.2M bunny at level 5, whose first iteration
  // tests half a million faces, 335 -> 343 MB. (Records in the cells'
  // ranges themselves, 64 bytes an entry rather than 4, made it 377 MB.)
  std::size_t slots = 16;
  while(slots < 2 * entries)
    slots *= 2;
  const std::uint64_t empty = ~std::uint64_t(0);
  std::vector<std::uint64_t> keys(slots, empty);
  std::vector<Index> begin(slots + 1, 0);
  auto slot_of = [&](std::uint64_t k, bool make) -> std::size_t {
    for(std::size_t s = grid_slot(k, slots);; s = (s + 1) & (slots - 1)) {
      if(keys[s] == k)
        return s;
      if(keys[s] == empty) {
        if(!make)
          return slots;
        keys[s] = k;
        return s;
      }
    }
  };
  struct Member
  {
    CGAL::Bbox_3 box;
    std::array<std::int32_t, 3> low;  // cells are at most 2^20 a side
  };
  std::vector<Member> member(few.size());
  for(std::size_t i = 0; i < few.size(); ++i) {
    Cell low, high;
    cells_of(few[i].box, low, high);
    member[i] = {few[i].box, {{std::int32_t(low[0]), std::int32_t(low[1]), std::int32_t(low[2])}}};
    for_each_grid_cell(low, high, [&](const Cell& c) { ++begin[slot_of(grid_key(c), true) + 1]; });
  }
  for(std::size_t s = 0; s < slots; ++s)
    begin[s + 1] += begin[s];
  std::vector<Index> members(entries), next(begin.begin(), begin.end() - 1);
  for(std::size_t i = 0; i < few.size(); ++i) {
    Cell low, high;
    cells_of(few[i].box, low, high);
    for_each_grid_cell(low, high, [&](const Cell& c) { members[next[slot_of(grid_key(c), false)]++] = Index(i); });
  }

  // Each pair is reported in one cell only: the lowest that both boxes meet.
  // A box of the many that meets more than 27 cells (a sliver among small
  // faces) is set apart, so that no such box scans a large part of the
  // grid: those are paired with the few by box_intersection_d(), which
  // sorts both, at the end.
  std::vector<Numbered_box> large;
  CGAL::Bbox_3 b;
  for(std::size_t j = 0; j < many; ++j) {
    if(!box_of(j, b) || !boxes_meet(b, span))
      continue;
    Cell low, high;
    if(cells_of(b, low, high) > 27) {
      large.push_back({b, Index(j)});
      continue;
    }
    for_each_grid_cell(low, high, [&](const Cell& c) {
      const std::size_t s = slot_of(grid_key(c), false);
      if(s == slots)
        return;
      // Both tests in full, without a branch between their parts: about one
      // member in seven passes, at no pattern a branch could predict.
      for(Index m = begin[s]; m < begin[s + 1]; ++m) {
        const Index i = members[m];
        const Member& x = member[i];
        bool pass = true;
        for(int k = 0; k < 3; ++k)
          pass = pass & ((std::max)(std::int64_t(x.low[k]), low[k]) == c[k]) & !(x.box.max(k) < b.min(k)) &
                 !(b.max(k) < x.box.min(k));
        if(pass)
          report(few[i], Index(j));
      }
    });
  }
  if(large.empty())
    return;
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 3, Index> Box;
  std::vector<Box> x, y;
  for(std::size_t i = 0; i < few.size(); ++i)
    x.emplace_back(few[i].box, Index(i));
  for(const Numbered_box& l : large)
    y.emplace_back(l.box, l.id);
  CGAL::box_intersection_d(x.begin(), x.end(), y.begin(), y.end(),
                           [&](const Box& p, const Box& q) { report(few[p.info()], q.info()); });
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_OVERLAPPING_BOXES_H
