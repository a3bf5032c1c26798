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

  void unite(Index i, Index j)
  {
    i = find(i);
    j = find(j);
    if(i == j)
      return;
    if(size_[i] < size_[j])
      std::swap(i, j);
    parent_[j] = i;
    size_[i] += size_[j];
  }

private:
  std::vector<Index> parent_, size_;
};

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
  for(Index c = 0; c < m.corner_vertex.size(); ++c)
    if(!m.feature[c] && m.opposite[c] != nil && c < m.opposite[c])
      sets.unite(face_of(c), face_of(m.opposite[c]));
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

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARTITION_FACES_H
