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
// The faces of the input near a point, from a uniform grid of cells hashed
// by their coordinates: which faces may lie within a distance r of p. The
// test of faces against the input (Input_surface.h) walks the input from a
// face's corners, which finds the nearest input face of the corners' own
// sheet; where a thin part brings another sheet nearer, only a search in
// space finds it. The walk's distance bounds the search, so that its cost
// follows how far a face is from the input, small for most faces.
//
// Why a grid and not CGAL's AABB tree: the grid is built in two linear passes
// over the faces (an AABB tree sorts them, and on the 1.2 million faces of
// the subdivided bunny its construction alone would be a tenth of the call),
// and it needs no kernel beyond the points' coordinates.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FACE_GRID_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FACE_GRID_H

#include <CGAL/Gaussian_sphere_sampling/internal/Grid_cells.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Vec3.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

template <typename Point>
class Face_grid
{
public:

  // The live faces of m, each in every cell that its bounding box meets.
  // `unit_normals`, if not null, are those of m's faces in float, as
  // set_reference_normals() gives them to the input (zero for a degenerate
  // face): the same as the grid's own, which are then not computed again
  // (the grid of the subdivided bunny: 0.100 -> 0.093 s, medians of 5).
  // The cells are `edges_a_cell` times the faces' mean edge (see below).
  explicit Face_grid(const Working_mesh<Point>& m, const Large_array<std::array<float, 3>>* unit_normals = nullptr,
                     double edges_a_cell = 4)
    : m_(m)
  {
    // The bounding box of the vertices on faces (a vertex on none, which an
    // input may have, can be anywhere: one at 1e100 made a cell of the
    // whole surface), and the mean edge length of every eighth face.
    box_of_vertices_on_faces(m, low_, high_);
    std::size_t faces = 0, sampled = 0;
    double edges = 0;
    for(Index f = 0; f < m.number_of_faces(); ++f) {
      if(m.face_removed[f])
        continue;
      if(faces++ % 8 != 0)
        continue;
      ++sampled;
      const std::array<Vec3, 3> t = triangle(f);
      for(int i = 0; i < 3; ++i) {
        const Vec3 e = sub3(t[(i + 1) % 3], t[i]);
        edges += std::sqrt(dot3(e, e));
      }
    }
    if(faces == 0)
      return;
    double extent = 0;
    for(int k = 0; k < 3; ++k)
      extent = (std::max)(extent, high_[k] - low_[k]);
    // Cells of four times the mean edge by default, for the searches around
    // faces of a coarser mesh (Input_surface.h): a face meets about two. On
    // the subdivided bunny (1.2 million faces, level 2), cells of twice the
    // mean edge made the grid 0.45 s instead of 0.29 s, of eight times
    // 0.22 s but the searches slower by more (since, with the grid at 0.09 s,
    // cells of one edge made the level-3 call 2.31 -> 2.51 s, and that of
    // triceratops, 5660 faces, at level 1 60 -> 53 ms, medians of 3 and 11:
    // the best size depends on how far the searches reach). Long faces among
    // short ones would meet many cells: the cells grow until the entries are
    // at most six per face. At most 2^20 cells a side, so that three
    // coordinates fit a key.
    double size = edges_a_cell * edges / (3 * double(sampled));
    size = (std::max)({size, extent / double(grid_cells_per_side), (std::numeric_limits<double>::min)()});
    // The entries and the cells are numbered in 32 bits: at most 2^31.
    const std::size_t most_entries = (std::min)(6 * faces, std::size_t(1) << 31);
    // Two passes: count the faces of each cell, then place them. The count
    // adds up the entries as it goes, and starts again with cells twice as
    // large once they are too many (it was a pass of its own before the
    // count, which read every face's points once more: the grid of the
    // subdivided bunny took 0.12 s with it, 0.10 s without).
    std::vector<Index> count;
    for(;;) {
      inverse_size_ = 1 / size;
      keys_.clear();
      ids_.clear();
      cell_ids_.clear();
      blocks_ = cells_ = 0;
      last_key_ = empty_key;
      count.clear();
      std::size_t entries = 0;
      bool too_many = false;
      for(Index f = 0; f < m.number_of_faces() && !too_many; ++f) {
        if(m.face_removed[f])
          continue;
        const Box b = cells_of_face(f);
        entries += std::size_t(b.high[0] - b.low[0] + 1) * std::size_t(b.high[1] - b.low[1] + 1) *
                   std::size_t(b.high[2] - b.low[2] + 1);
        too_many = entries > most_entries && size < extent;
        if(!too_many)
          for_each_cell(b, [&](const Cell& c) {
            const Index id = number(c, true);
            if(id == count.size())
              count.push_back(0);
            ++count[id];
          });
      }
      if(!too_many)
        break;
      size *= 2;
    }
    begin_.assign(count.size() + 1, 0);
    for(std::size_t i = 0; i < count.size(); ++i)
      begin_[i + 1] = begin_[i] + count[i];
    faces_.resize(begin_.back());
    quantized_normals_.assign(m.number_of_faces(), Quantized_normal{{0, 0, 0, 0}});
    Large_array<Index> next(begin_.begin(), begin_.end() - 1);
    for(Index f = 0; f < m.number_of_faces(); ++f)
      if(!m.face_removed[f]) {
        std::array<float, 3> n;
        if(unit_normals != nullptr) {
          n = (*unit_normals)[f];
        } else {
          std::array<double, 3> u{{0, 0, 0}};
          unit_face_normal(m, f, u);  // zero for a degenerate face
          n = {{float(u[0]), float(u[1]), float(u[2])}};
        }
        for(int k = 0; k < 3; ++k)
          quantized_normals_[f][k] = std::int8_t(std::lround(127 * (std::max)(-1.f, (std::min)(1.f, n[k]))));
        for_each_cell(cells_of_face(f), [&](const Cell& c) { faces_[next[number(c, false)]++] = f; });
      }
    // The faces of each cell then in the order of the octants of their
    // normals, those of an octant in the faces' order, with the box of their
    // rounded normals (a group): a counting sort of each cell's faces.
    group_begin_.assign(count.size() + 1, 0);
    std::vector<Index> sorted;
    for(std::size_t id = 0; id < count.size(); ++id) {
      std::array<Index, 9> start{};
      for(Index i = begin_[id]; i < begin_[id + 1]; ++i)
        ++start[octant(faces_[i]) + 1];
      group_begin_[id + 1] = group_begin_[id];
      for(Index o = 0; o < 8; ++o) {
        if(start[o + 1] > 0) {
          groups_.push_back(Normal_group());
          groups_.back().end = begin_[id] + start[o] + start[o + 1];
          ++group_begin_[id + 1];
        }
        start[o + 1] += start[o];
      }
      sorted.resize(begin_[id + 1] - begin_[id]);
      for(Index i = begin_[id]; i < begin_[id + 1]; ++i) {
        const Index f = faces_[i];
        sorted[start[octant(f)]++] = f;
      }
      std::copy(sorted.begin(), sorted.end(), faces_.begin() + begin_[id]);
      Index i = begin_[id];
      for(Index g = group_begin_[id]; g < group_begin_[id + 1]; ++g)
        for(; i < groups_[g].end; ++i)
          groups_[g].add(quantized_normals_[faces_[i]]);
    }
  }

  // Calls visit(f) once for each live face f whose bounding box is within r
  // of p (every face within r of p among them), from the cells that meet the
  // ball of radius r around p.
  // With `facing` (a unit vector), the cells none of whose faces may face
  // against it (their normals at less than 90 degrees from it, as far as the
  // cell's box of normals tells) are left out: the faces that may point
  // against `facing` are among those visited.
  template <typename Visit>
  void for_each_face_near(const Vec3& p, double r, const Visit& visit,
                          const Vec3* facing = nullptr) const
  {
    if(begin_.empty() || !(r >= 0))
      return;
    Box query;
    for(int k = 0; k < 3; ++k) {
      query.low[k] = coordinate(p[k] - r, k);
      query.high[k] = coordinate(p[k] + r, k);
    }
    // The faces of a group, in a cell c (number id): with `facing`, the
    // groups that surely face its way are passed over, as each of their faces
    // would be (most faces of a cell face the way of a face above them).
    auto in_group = [&](const Cell& c, Index first, Index last) {
      for(Index i = first; i < last; ++i) {
        const Index f = faces_[i];
        if(facing != nullptr && surely_facing(f, *facing))
          continue;
        const std::array<Vec3, 3> t = triangle(f);
        double squared = 0;
        bool own_cell = true;
        for(int k = 0; k < 3; ++k) {
          const double lo = (std::min)({t[0][k], t[1][k], t[2][k]});
          const double hi = (std::max)({t[0][k], t[1][k], t[2][k]});
          const double gap = p[k] < lo ? lo - p[k] : (p[k] > hi ? p[k] - hi : 0);
          squared += gap * gap;
          // A face met in several cells is visited in one of them: the cell
          // of the point of its box nearest to p, which is within r of p when
          // the box is, so that the cell is one that the query visits.
          own_cell = own_cell && c[k] == coordinate((std::min)((std::max)(p[k], lo), hi), k);
        }
        if(own_cell && squared <= r * r)
          visit(f);
      }
    };
    auto in_cell = [&](const Cell& c, Index id) {
      Index first = begin_[id];
      for(Index g = group_begin_[id]; g < group_begin_[id + 1]; ++g) {
        const Normal_group& group = groups_[g];
        if(facing == nullptr || !group.surely_facing(*facing))
          in_group(c, first, group.end);
        first = group.end;
      }
    };
    const std::size_t cells = std::size_t(query.high[0] - query.low[0] + 1) *
                              std::size_t(query.high[1] - query.low[1] + 1) *
                              std::size_t(query.high[2] - query.low[2] + 1);
    // Only the cells that meet the ball: where the input passes at about r
    // from p, as under a face well off the input, they are a thin shell of
    // the query's box.
    const double size = 1 / inverse_size_;
    auto meets_ball = [&](const Cell& c) {
      double squared = 0;
      for(int k = 0; k < 3; ++k) {
        // The cell's bounds widened by more than their rounding: the cell of
        // a face's nearest point (above), where the face is visited, must
        // meet the ball whenever the face does, a point that coordinate()
        // puts in the cell being possibly just outside the bounds computed.
        const double lo = low_[k] + double(c[k]) * size, hi = lo + size;
        const double slack = 1e-9 * (size + std::abs(lo) + std::abs(hi));
        const double gap = p[k] < lo - slack ? lo - slack - p[k] : (p[k] > hi + slack ? p[k] - hi - slack : 0);
        squared += gap * gap;
      }
      return squared <= r * r;
    };
    if(cells <= begin_.size()) {
      for_each_cell(query, [&](const Cell& c) {
        if(!meets_ball(c))
          return;
        const Index id = cell_number(c);
        if(id != nil)
          in_cell(c, id);
      });
      return;
    }
    // A query larger than the grid: every cell that has faces, once.
    for(std::size_t s = 0; s < keys_.size(); ++s)
      if(keys_[s] != empty_key) {
        const Cell b = cell_of_key(keys_[s]);
        for(Index i = 0; i < block_cells; ++i) {
          const Index id = cell_ids_[std::size_t(block_cells) * ids_[s] + i];
          const Cell c{{4 * b[0] + (i & 3), 4 * b[1] + ((i >> 2) & 3), 4 * b[2] + (i >> 4)}};
          if(id != nil && c[0] >= query.low[0] && c[0] <= query.high[0] && c[1] >= query.low[1] &&
             c[1] <= query.high[1] && c[2] >= query.low[2] && c[2] <= query.high[2] && meets_ball(c))
            in_cell(c, id);
        }
      }
  }

private:
  typedef Grid_cell Cell;
  struct Box
  {
    Cell low, high;
  };
  // A face's unit normal rounded to 127ths (the fourth byte pads): four
  // bytes a face, read in place of its three points to leave out most faces
  // of a search with `facing`. Most faces of a cell face the way of a face
  // above them: on triceratops at level 1, the searches read 100 faces each
  // and were a fifth of the call.
  typedef std::array<std::int8_t, 4> Quantized_normal;
  // Whether a rounded normal q is surely at less than 90 degrees from d, a
  // unit vector: each rounded component is within 1/254 of the float normal,
  // which is within 1e-6 of the face's, so that the dot product of the
  // rounded normal with d is within 0.007 of the face's; a margin of 0.01
  // covers it. (A degenerate face, of zero normal, is never left out.)
  static bool surely_facing(const Quantized_normal& q, const Vec3& d)
  {
    return d[0] * q[0] + d[1] * q[1] + d[2] * q[2] > 0.01 * 127;
  }
  bool surely_facing(Index f, const Vec3& d) const { return surely_facing(quantized_normals_[f], d); }
  // The octant of face f's rounded normal: the signs of its components.
  Index octant(Index f) const
  {
    const Quantized_normal& q = quantized_normals_[f];
    return Index(q[0] < 0) | Index(q[1] < 0) << 1 | Index(q[2] < 0) << 2;
  }
  // The faces of a cell of one octant, which end at faces_[end], and the box
  // of their rounded normals. (A box of the normals of a whole cell, as
  // before, left out none on triceratops at level 1: a cell of four edges
  // holds faces of many directions.)
  struct Normal_group
  {
    Quantized_normal low{{127, 127, 127, 0}}, high{{-127, -127, -127, 0}};
    Index end = 0;
    void add(const Quantized_normal& q)
    {
      for(int k = 0; k < 3; ++k) {
        low[k] = (std::min)(low[k], q[k]);
        high[k] = (std::max)(high[k], q[k]);
      }
    }
    // Whether every rounded normal in the box surely faces the way of d (a
    // unit vector), as Face_grid::surely_facing() tells of one: then so
    // does each of the group's faces.
    bool surely_facing(const Vec3& d) const
    {
      Quantized_normal least;
      for(int k = 0; k < 3; ++k)
        least[k] = d[k] > 0 ? low[k] : high[k];
      return Face_grid::surely_facing(least, d);
    }
  };
  static constexpr std::uint64_t empty_key = ~std::uint64_t(0);

  std::array<Vec3, 3> triangle(Index f) const
  {
    std::array<Vec3, 3> t;
    for(int i = 0; i < 3; ++i)
      t[i] = to_vec3(m_.point[m_.corner_vertex[3 * f + i]]);
    return t;
  }
  // The cell coordinate of x along axis k, clamped to the grid.
  std::int64_t coordinate(double x, int k) const { return grid_coordinate(x, low_[k], inverse_size_); }
  Box cells_of_face(Index f) const { return cells_of_triangle(triangle(f)); }
  Box cells_of_triangle(const std::array<Vec3, 3>& t) const
  {
    Box b;
    for(int k = 0; k < 3; ++k) {
      b.low[k] = coordinate((std::min)({t[0][k], t[1][k], t[2][k]}), k);
      b.high[k] = coordinate((std::max)({t[0][k], t[1][k], t[2][k]}), k);
    }
    return b;
  }
  template <typename F>
  static void for_each_cell(const Box& b, const F& f)
  {
    for_each_grid_cell(b.low, b.high, f);
  }

  static std::uint64_t key(const Cell& c) { return grid_key(c); }
  static Cell cell_of_key(std::uint64_t k)
  {
    const std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    return {{std::int64_t(k & mask), std::int64_t((k >> 21) & mask), std::int64_t(k >> 42)}};
  }
  std::size_t slot(std::uint64_t k) const { return grid_slot(k, keys_.size()); }
  // The cell's number; if it has no face, nil, or with `make` a new number
  // (the number of cells so far).
  // The block of the cell before is remembered: in the faces' order (along
  // a Morton curve, sort_spatially()) most cells of a face are in the block
  // of the one before, found without the table (the grid of the subdivided
  // bunny: 0.103 -> 0.094 s, medians of 5 in turn).
  Index number(const Cell& c, bool make)
  {
    const std::uint64_t k = key({{c[0] >> 2, c[1] >> 2, c[2] >> 2}});
    Index block = last_block_;
    if(k != last_key_) {
      block = find_block(k);
      if(block == nil) {
        if(!make)
          return nil;
        block = insert_block(k);
      }
      last_key_ = k;
      last_block_ = block;
    }
    Index& id = cell_ids_[std::size_t(block_cells) * block + Index((c[0] & 3) | ((c[1] & 3) << 2) | ((c[2] & 3) << 4))];
    if(id == nil && make)
      id = Index(cells_++);
    return id;
  }
  Index cell_number(const Cell& c) const
  {
    const Index block = find_block(key({{c[0] >> 2, c[1] >> 2, c[2] >> 2}}));
    return block == nil ? nil
                        : cell_ids_[std::size_t(block_cells) * block + Index((c[0] & 3) | ((c[1] & 3) << 2) | ((c[2] & 3) << 4))];
  }
  Index find_block(std::uint64_t k) const
  {
    if(keys_.empty())
      return nil;
    for(std::size_t s = slot(k);; s = (s + 1) & (keys_.size() - 1)) {
      if(keys_[s] == k)
        return ids_[s];
      if(keys_[s] == empty_key)
        return nil;
    }
  }
  Index insert_block(std::uint64_t k)
  {
    if(2 * (blocks_ + 1) > keys_.size())
      grow();
    for(std::size_t s = slot(k);; s = (s + 1) & (keys_.size() - 1))
      if(keys_[s] == empty_key) {
        keys_[s] = k;
        ids_[s] = Index(blocks_);
        cell_ids_.resize(cell_ids_.size() + block_cells, nil);
        return Index(blocks_++);
      }
  }
  void grow()
  {
    Large_array<std::uint64_t> keys(keys_.empty() ? 1024 : 2 * keys_.size(), empty_key);
    Large_array<Index> ids(keys.size(), nil);
    keys.swap(keys_);
    ids.swap(ids_);
    for(std::size_t s = 0; s < keys.size(); ++s)
      if(keys[s] != empty_key)
        for(std::size_t t = slot(keys[s]);; t = (t + 1) & (keys_.size() - 1))
          if(keys_[t] == empty_key) {
            keys_[t] = keys[s];
            ids_[t] = ids[s];
            break;
          }
  }

  const Working_mesh<Point>& m_;
  Vec3 low_, high_;
  double inverse_size_ = 1;
  // The cells are numbered in blocks of 4 x 4 x 4, so that the cells of
  // neighbouring faces are near in memory whatever the order of the faces
  // (with a hash table of cells, the look-ups missed the cache for half of
  // the faces of the subdivided bunny and made most of the grid's time).
  // The hash table of the blocks that have faces: key and block number by
  // slot; the numbers of a block's cells (nil without a face) follow each
  // other in cell_ids_.
  static constexpr Index block_cells = 64;
  Large_array<std::uint64_t> keys_;
  Large_array<Index> ids_;
  Large_array<Index> cell_ids_;
  std::size_t blocks_ = 0, cells_ = 0;
  // The block last found by number() and its key (the build only).
  std::uint64_t last_key_ = empty_key;
  Index last_block_ = nil;
  // The faces of cell i are faces_[begin_[i]] to faces_[begin_[i + 1] - 1],
  // in the groups groups_[group_begin_[i]] to groups_[group_begin_[i + 1] - 1].
  Large_array<Index> begin_, faces_, group_begin_;
  Large_array<Normal_group> groups_;
  Large_array<Quantized_normal> quantized_normals_;
};

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FACE_GRID_H
