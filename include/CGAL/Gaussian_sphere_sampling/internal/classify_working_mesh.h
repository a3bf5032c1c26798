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
// Stage 1 of an iteration (paper, Section 4): the feature edges of the working
// mesh against a rotated Gauss sphere, through the package's one
// classification routine (classify_faces.h).

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLASSIFY_WORKING_MESH_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLASSIFY_WORKING_MESH_H

#include <CGAL/Gaussian_sphere_sampling/Gauss_sphere.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Mesh_arrays.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/classify_faces.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// Fills `pierced[f]` with the Gauss triangle pierced by the normal of face f
// of m (classify_faces.h), each normal used where it is computed: an array of
// them was the largest allocation of an iteration (24 bytes a face, 115 MB
// on 4.8 million faces).
template <typename ConcurrencyTag, typename GeomTraits, typename Point>
void pierced_triangles(const Working_mesh<Point>& m, const Gauss_sphere<GeomTraits>& sphere,
                       Large_array<std::size_t>& pierced)
{
  typedef typename GeomTraits::Vector_3 Vector_3;
  const std::size_t null = Gauss_sphere<GeomTraits>::null_triangle;
  const std::size_t nf = m.number_of_faces();
  pierced.resize(nf);
  auto to_array = [](const Vector_3& v) {
    return std::array<double, 3>{{CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())}};
  };
  for_each_index<ConcurrencyTag>(nf, [&](std::size_t f) {
    const Point& p = m.point[m.corner_vertex[3 * f]];
    const Vector_3 u = m.point[m.corner_vertex[3 * f + 1]] - p;
    const Vector_3 v = m.point[m.corner_vertex[3 * f + 2]] - p;
    const Vector_3 n = CGAL::cross_product(u, v);
    pierced[f] = is_degenerate_normal(to_array(u), to_array(v), to_array(n)) ? null : sphere.pierced_triangle(n);
  });
  // A normal that is not degenerate pierces a triangle: null marks the
  // degenerate faces alone.
  struct Degenerate_face
  {
    std::size_t face;
    std::array<std::size_t, 3> neighbor;
  };
  std::vector<Degenerate_face> degenerate_faces;
  for(std::size_t f = 0; f < nf; ++f) {
    if(pierced[f] != null)
      continue;
    std::array<std::pair<double, std::size_t>, 3> by_length;
    for(Index k = 0; k < 3; ++k) {
      const Index c = Index(3 * f + k);
      const double length = CGAL::to_double(CGAL::squared_distance(m.point[m.vertex(c)], m.point[m.target(c)]));
      by_length[k] = {std::isfinite(length) ? -length : 0.0,
                      m.opposite[c] == nil ? npos : std::size_t(face_of(m.opposite[c]))};
    }
    // stable_sort: equal lengths keep the order around the face, deterministically.
    std::stable_sort(by_length.begin(), by_length.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    degenerate_faces.push_back({f, {{by_length[0].second, by_length[1].second, by_length[2].second}}});
  }
  inherit_pierced_triangles(degenerate_faces, null, pierced);
}

// Marks the feature edges of `m` against `sphere`: edges whose faces pierce
// different Gauss triangles, and the mesh boundary. Returns their number.
template <typename ConcurrencyTag, typename GeomTraits, typename Point>
std::size_t classify_working_mesh(Working_mesh<Point>& m, const Gauss_sphere<GeomTraits>& sphere)
{
  Large_array<std::size_t> pierced;
  pierced_triangles<ConcurrencyTag>(m, sphere, pierced);
  // By ranges of faces, each writing the marks of its own corners, in
  // parallel with Parallel_tag: sequential, this pass was a third of the
  // classification of the subdivided bunny's first iteration on 2 threads.
  constexpr std::size_t range = 4096;
  const std::size_t faces = m.number_of_faces(), ranges = (faces + range - 1) / range;
  std::vector<std::size_t> counts(ranges, 0);
  for_each_index<ConcurrencyTag>(ranges, [&](std::size_t r) {
    std::size_t count = 0;
    const Index end = Index(3 * (std::min)(faces, (r + 1) * range));
    for(Index c = Index(3 * r * range); c < end; ++c) {
      const Index o = m.opposite[c];
      m.feature[c] = is_feature_edge(face_of(c), o == nil ? npos : std::size_t(face_of(o)), pierced);
      count += m.feature[c] && (o == nil || c < o);
    }
    counts[r] = count;
  }, 1);
  std::size_t count = 0;
  for(std::size_t c : counts)
    count += c;
  return count;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLASSIFY_WORKING_MESH_H
