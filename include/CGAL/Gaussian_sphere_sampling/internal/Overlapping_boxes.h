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

// The few boxes in a uniform grid hashed by cell, which the many are then
// scanned against: scan() may run on ranges of the many at the same time.
class Few_boxes_grid
{
public:
  explicit Few_boxes_grid(const std::vector<Numbered_box>& few) : few_(few)
  {
    if(few.empty())
      return;
    // The grid covers the few; a box of the many beyond it meets none of them.
    span_ = few.front().box;
    double extents = 0;
    for(const Numbered_box& b : few) {
      span_ += b.box;
      extents += (std::max)({b.box.xmax() - b.box.xmin(), b.box.ymax() - b.box.ymin(), b.box.zmax() - b.box.zmin()});
    }
    double extent = 0;
    for(int k = 0; k < 3; ++k)
      extent = (std::max)(extent, span_.max(k) - span_.min(k));

    // Cells of twice the mean extent of the few: a box meets about three
    // (cells of once the extent made the test of the subdivided bunny's later
    // iterations 1.2 times slower, by the candidates of more cells; four
    // times, no faster). Cells grow until the few meet at most 8 cells each,
    // so that boxes far longer than the others (slivers) cannot make the grid
    // quadratic. Cells are numbered and hashed as in Grid_cells.h.
    double size = (std::max)({2 * extents / double(few.size()), extent / double(grid_cells_per_side),
                              (std::numeric_limits<double>::min)()});
    inverse_size_ = 1 / size;
    std::size_t entries = 0;
    for(;;) {
      entries = 0;
      Cell low, high;
      for(const Numbered_box& b : few)
        entries += cells_of(b.box, low, high);
      if(entries <= 8 * few.size() || size >= extent)
        break;
      size *= 2;
      inverse_size_ = 1 / size;
    }

    // The cells met by the few, in an open-addressing table of their keys;
    // each holds a range of `members`, numbers into the few (two passes:
    // count, then place). What the scan reads of a member, its box and
    // its lowest cell, is one record of 64 bytes, one read where the box and
    // the cell were two arrays (on the subdivided bunny's first iteration at
    // level 3: 44,000 boxes, 62 members a cell met, 7.4 million checks). With
    // the checks of scan() without branches, the test of the subdivided bunny
    // at level 3 took 0.26 -> 0.24 s in the first iteration and 0.33 -> 0.32 s
    // in the 89 after it (medians of 3), and the call on triceratops at level
    // 1 was 4 % quicker. The record is 16 bytes a box more than the lowest and highest
    // cells it replaces (the highest is computed again to place the members):
    // the peak memory of the 1.2M bunny at level 5, whose first iteration
    // tests half a million faces, 335 -> 343 MB. (Records in the cells'
    // ranges themselves, 64 bytes an entry rather than 4, made it 377 MB.)
    slots_ = 16;
    while(slots_ < 2 * entries)
      slots_ *= 2;
    keys_.assign(slots_, empty);
    begin_.assign(slots_ + 1, 0);
    member_.resize(few.size());
    for(std::size_t i = 0; i < few.size(); ++i) {
      Cell low, high;
      cells_of(few[i].box, low, high);
      member_[i] = {few[i].box, {{std::int32_t(low[0]), std::int32_t(low[1]), std::int32_t(low[2])}}};
      for_each_grid_cell(low, high, [&](const Cell& c) { ++begin_[insert_slot(grid_key(c)) + 1]; });
    }
    for(std::size_t s = 0; s < slots_; ++s)
      begin_[s + 1] += begin_[s];
    members_.resize(entries);
    std::vector<Index> next(begin_.begin(), begin_.end() - 1);
    for(std::size_t i = 0; i < few.size(); ++i) {
      Cell low, high;
      cells_of(few[i].box, low, high);
      for_each_grid_cell(low, high, [&](const Cell& c) { members_[next[find_slot(grid_key(c))]++] = Index(i); });
    }
  }

  // Calls report(x, j) once for each x of the few and each j in [first,
  // last) whose boxes meet, in the order of j (box_of: as in
  // for_each_overlapping_pair()), except for the boxes of the many that meet
  // more than 27 cells (a sliver among small faces), which are appended to
  // `large` instead, so that no such box scans a large part of the grid:
  // pair_large() pairs them.
  template <typename BoxOf, typename Report>
  void scan(std::size_t first, std::size_t last, const BoxOf& box_of, const Report& report,
            std::vector<Numbered_box>& large) const
  {
    if(few_.empty())
      return;
    // Each pair is reported in one cell only: the lowest that both boxes meet.
    CGAL::Bbox_3 b;
    for(std::size_t j = first; j < last; ++j) {
      if(!box_of(j, b) || !boxes_meet(b, span_))
        continue;
      Cell low, high;
      if(cells_of(b, low, high) > 27) {
        large.push_back({b, Index(j)});
        continue;
      }
      for_each_grid_cell(low, high, [&](const Cell& c) {
        const std::size_t s = find_slot(grid_key(c));
        if(s == slots_)
          return;
        // Both tests in full, without a branch between their parts: about one
        // member in seven passes, at no pattern a branch could predict.
        for(Index m = begin_[s]; m < begin_[s + 1]; ++m) {
          const Index i = members_[m];
          const Member& x = member_[i];
          bool pass = true;
          for(int k = 0; k < 3; ++k)
            pass = pass & ((std::max)(std::int64_t(x.low[k]), low[k]) == c[k]) & !(x.box.max(k) < b.min(k)) &
                   !(b.max(k) < x.box.min(k));
          if(pass)
            report(few_[i], Index(j));
        }
      });
    }
  }

  // Calls report(x, l.id) for each x of the few and each l of `large` whose
  // boxes meet, by box_intersection_d(), which sorts both.
  template <typename Report>
  void pair_large(const std::vector<Numbered_box>& large, const Report& report) const
  {
    if(large.empty() || few_.empty())
      return;
    typedef CGAL::Box_intersection_d::Box_with_info_d<double, 3, Index> Box;
    std::vector<Box> x, y;
    for(std::size_t i = 0; i < few_.size(); ++i)
      x.emplace_back(few_[i].box, Index(i));
    for(const Numbered_box& l : large)
      y.emplace_back(l.box, l.id);
    CGAL::box_intersection_d(x.begin(), x.end(), y.begin(), y.end(),
                             [&](const Box& p, const Box& q) { report(few_[p.info()], q.info()); });
  }

private:
  typedef Grid_cell Cell;
  struct Member
  {
    CGAL::Bbox_3 box;
    std::array<std::int32_t, 3> low;  // cells are at most 2^20 a side
  };
  static constexpr std::uint64_t empty = ~std::uint64_t(0);

  std::size_t cells_of(const CGAL::Bbox_3& b, Cell& low, Cell& high) const
  {
    for(int k = 0; k < 3; ++k) {
      low[k] = grid_coordinate(b.min(k), span_.min(k), inverse_size_);
      high[k] = grid_coordinate(b.max(k), span_.min(k), inverse_size_);
    }
    return std::size_t(high[0] - low[0] + 1) * std::size_t(high[1] - low[1] + 1) * std::size_t(high[2] - low[2] + 1);
  }
  // The slot of key k, made if it has none.
  std::size_t insert_slot(std::uint64_t k)
  {
    for(std::size_t s = grid_slot(k, slots_);; s = (s + 1) & (slots_ - 1))
      if(keys_[s] == k || keys_[s] == empty) {
        keys_[s] = k;
        return s;
      }
  }
  // The slot of key k, or slots_ if it has none.
  std::size_t find_slot(std::uint64_t k) const
  {
    for(std::size_t s = grid_slot(k, slots_);; s = (s + 1) & (slots_ - 1))
      if(keys_[s] == k || keys_[s] == empty)
        return keys_[s] == k ? s : slots_;
  }

  const std::vector<Numbered_box>& few_;
  CGAL::Bbox_3 span_;
  double inverse_size_ = 1;
  std::size_t slots_ = 0;
  std::vector<std::uint64_t> keys_;
  std::vector<Index> begin_, members_;
  std::vector<Member> member_;
};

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
  const Few_boxes_grid grid(few);
  std::vector<Numbered_box> large;
  grid.scan(0, many, box_of, report, large);
  grid.pair_large(large, report);
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_OVERLAPPING_BOXES_H
