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
// Stage 2 of the approximation (paper, Section 6): the feature edges cut the
// mesh into featureless regions, the partitions.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARTITION_FACES_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARTITION_FACES_H

#include <CGAL/Gaussian_sphere_sampling/internal/Mesh_arrays.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// Disjoint sets over 0..n-1 with union by size and path halving: near-constant
// time per operation, whatever order the edges are visited in (the paper's
// reason for union-find over a flooding front). In 32 bits, as the working
// mesh numbers its faces: with 64, the partitions were the largest
// allocation of an iteration on 4.8 million faces.
class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), Index(0)); }

  Index find(Index i)
  {
    while(parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }

  // Joins the sets of i and j; returns whether they were two.
  bool unite(Index i, Index j)
  {
    i = find(i);
    j = find(j);
    if(i == j)
      return false;
    if(size_[i] < size_[j])
      std::swap(i, j);
    parent_[j] = i;
    size_[i] += size_[j];
    return true;
  }

private:
  std::vector<Index> parent_, size_;
};

// Joins the faces of each edge that is not a feature edge; returns how many
// unions joined two sets.
template <typename Point>
std::size_t unite_across_inner_edges(const Working_mesh<Point>& m, Union_find& sets)
{
  std::size_t joined = 0;
  for(Index c = 0; c < m.corner_vertex.size(); ++c)
    if(!m.feature[c] && m.opposite[c] != nil && c < m.opposite[c])
      joined += sets.unite(face_of(c), face_of(m.opposite[c]));
  return joined;
}

// Stage 2 of an iteration, after the cleanup: fills partition[f] with the
// partition of face f of the working mesh, faces joined by a chain of
// non-feature edges sharing one. Partitions are numbered 0, 1, ... in the order
// of their first face, so that the numbering is deterministic. Returns the
// number of partitions.
template <typename Point>
std::size_t partition_faces(const Working_mesh<Point>& m, std::vector<Index>& partition)
{
  const std::size_t n = m.number_of_faces();
  Union_find sets(n);
  unite_across_inner_edges(m, sets);
  std::vector<Index> number_of_root(n, nil);
  partition.resize(n);
  Index count = 0;
  for(Index f = 0; f < n; ++f) {
    Index& number = number_of_root[sets.find(f)];
    if(number == nil)
      number = count++;
    partition[f] = number;
  }
  return count;
}

// The number of partitions that partition_faces() numbers, where only their
// number is wanted (the iteration's statistics): each union that joins two
// sets leaves one fewer, and neither the numbering nor its two arrays of a
// number a face are made (on the subdivided bunny's first iteration, 1.2
// million faces, the partitions took 0.031 s).
template <typename Point>
std::size_t number_of_partitions(const Working_mesh<Point>& m)
{
  Union_find sets(m.number_of_faces());
  return m.number_of_faces() - unite_across_inner_edges(m, sets);
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARTITION_FACES_H
