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
// A min-heap of vertices by a cost, with at most one entry per vertex whose
// key can be changed or removed in place. A heap of lazily invalidated
// entries holds every entry ever pushed until it is popped: on the 1.2M-face
// bunny that is several times the vertex count, and its sifts miss the cache
// at every level. Here the heap never outgrows the vertices, and a key that
// an update leaves as it was costs no sift at all.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_VERTEX_HEAP_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_VERTEX_HEAP_H

#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// How a heap orders vertices of equal cost: by a key that is a bijection of
// the vertex number, so that the order of the pops is a total order that
// depends on the costs and numbers alone.
// Equal costs (zero all over a flat region) of the error-driven collapses are
// ordered by a scrambling of the vertex number rather than by the number
// itself: the vertices are numbered along a Morton curve (sort_spatially()),
// and in that order the collapses of a flat region swept it from one side,
// which measured worse on CGAL's 11 meshes (median Hausdorff distance over
// meshoptimizer's at the same count 0.95 against 0.93, geometric mean 0.93
// against 0.87).
struct Scrambled_ties
{
  static std::uint32_t key(Index v) { return std::uint32_t(v) * 2654435761u; }
};
// The lower number first (the flooding, whose ties are rare).
struct Numbered_ties
{
  static std::uint32_t key(Index v) { return std::uint32_t(v); }
};

// A binary heap of vertices by cost, each vertex at most once, whose cost
// may be changed in place. The costs are in the heap array itself, beside
// their vertices: a sift compares neighbouring entries without reading a
// vertex's array.
template <typename Ties = Scrambled_ties>
class Vertex_heap
{
public:
  explicit Vertex_heap(std::size_t n) : position_(n, nil) {}

  bool empty() const { return heap_.empty(); }
  Index top() const { return heap_.front().v; }
  // The cost and the payload (set()) of the top.
  double top_cost() const { return heap_.front().cost; }
  Index top_payload() const { return heap_.front().payload; }
  // The top after a pop, if nothing else changes: a guess of the next
  // vertex to be read, nil if there is none.
  Index second() const
  {
    if(heap_.size() < 3)
      return heap_.size() == 2 ? heap_[1].v : nil;
    return less(heap_[2], heap_[1]) ? heap_[2].v : heap_[1].v;
  }
  bool contains(Index v) const { return position_[v] != nil; }
  // The cost of v, which must be in the heap.
  double cost(Index v) const { return heap_[position_[v]].cost; }

  // Inserts v with `cost`, or moves it there if it is in the heap. A vertex
  // inserted carries `payload` with it, which a move keeps: a number that
  // the caller reads with the top, from the heap's own cache lines (where
  // the flooding's list of the vertex's neighbours starts, flood_anchors.h),
  // in what was the padding of the entry.
  void set(Index v, double cost, Index payload = 0)
  {
    const Index i = position_[v];
    if(i == nil) {
      heap_.push_back({cost, v, payload});
      up(Index(heap_.size() - 1));
      return;
    }
    const double old = heap_[i].cost;
    if(cost == old)
      return;
    heap_[i].cost = cost;
    if(cost < old)
      up(i);
    else
      down(i);
  }

  void remove(Index v)
  {
    const Index i = position_[v];
    if(i == nil)
      return;
    position_[v] = nil;
    const Entry last = heap_.back();
    heap_.pop_back();
    if(last.v == v)
      return;
    heap_[i] = last;
    // the moved entry may belong above or below the hole
    if(i > 0 && less(last, heap_[(i - 1) / 2]))
      up(i);
    else
      down(i);
  }

private:
  struct Entry
  {
    double cost;
    Index v, payload;
  };
  static bool less(const Entry& a, const Entry& b)
  {
    return a.cost < b.cost || (a.cost == b.cost && Ties::key(a.v) < Ties::key(b.v));
  }
  void place(Index i, const Entry& e)
  {
    heap_[i] = e;
    position_[e.v] = i;
  }
  void up(Index i)
  {
    const Entry e = heap_[i];
    while(i > 0) {
      const Index parent = (i - 1) / 2;
      if(!less(e, heap_[parent]))
        break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  void down(Index i)
  {
    const Entry e = heap_[i];
    const std::size_t size = heap_.size();
    for(;;) {
      std::size_t child = 2 * std::size_t(i) + 1;
      if(child >= size)
        break;
      if(child + 1 < size && less(heap_[child + 1], heap_[child]))
        ++child;
      if(!less(heap_[child], e))
        break;
      place(i, heap_[child]);
      i = Index(child);
    }
    place(i, e);
  }

  Large_array<Index> position_;  // in heap_, nil when not in it
  Large_array<Entry> heap_;
};

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_VERTEX_HEAP_H
