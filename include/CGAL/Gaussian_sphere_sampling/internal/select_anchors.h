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
// Stage 3 of the approximation: the feature vertices, which become the
// vertices (anchors) of the output.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_ANCHORS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_ANCHORS_H

#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/classify_faces.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// Chord subdivision of the stretches of `cycle` between consecutive corners
// that run along the mesh boundary (see select_anchors()).
template <typename Mesh>
std::size_t subdivide_boundary_chords(const Mesh& m, const std::vector<typename Mesh::Halfedge_index>& cycle,
                                      const std::vector<std::size_t>& corners, double epsilon_degrees,
                                      std::vector<char>& is_anchor)
{
  typedef typename Kernel_traits<typename Mesh::Point>::Kernel K;
  const double ratio = std::tan(epsilon_degrees * 3.14159265358979323846 / 720) / 2;
  const std::size_t n = cycle.size();
  std::size_t promoted = 0;
  for(std::size_t k = 0; k < corners.size(); ++k) {
    const std::size_t a = corners[k], b = corners[(k + 1) % corners.size()];
    const std::size_t steps = b > a ? b - a : n - a + b;
    bool on_boundary = true;
    for(std::size_t s = 1; s <= steps && on_boundary; ++s)
      on_boundary = m.is_border(m.edge(cycle[(a + s) % n]));
    if(!on_boundary)
      continue;
    // stretches still to check, as (start, number of steps) along the cycle
    std::vector<std::pair<std::size_t, std::size_t>> todo{{a, steps}};
    while(!todo.empty()) {
      const auto [start, length] = todo.back();
      todo.pop_back();
      if(length < 2)
        continue;
      const auto& p = m.point(m.target(cycle[start]));
      const auto& q = m.point(m.target(cycle[(start + length) % n]));
      const double chord = CGAL::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
      double farthest = -1;
      std::size_t at = 0;
      for(std::size_t s = 1; s < length; ++s) {
        const auto& r = m.point(m.target(cycle[(start + s) % n]));
        const double d = chord > 0 ? CGAL::to_double(CGAL::squared_distance(r, typename K::Segment_3(p, q)))
                                   : CGAL::to_double(CGAL::squared_distance(r, p));
        if(d > farthest) {
          farthest = d;
          at = s;
        }
      }
      if(!(CGAL::sqrt(farthest) > ratio * chord))
        continue;
      is_anchor[m.target(cycle[(start + at) % n]).idx()] = 1;
      ++promoted;
      todo.emplace_back(start, at);
      todo.emplace_back((start + at) % n, length - at);
    }
  }
  return promoted;
}

// Feature vertices: more than two feature edges (paper, Section 4), which
// includes the vertices where a partition boundary meets the mesh boundary.
// Then every partition boundary cycle with fewer than three of them (after the
// cleanup, only cycles along the mesh boundary, such as a hole inside one
// partition) gets vertices promoted until it has three, each at the
// middle, by length, of the longest stretch between two anchors: a polygon
// needs three vertices, and a hole must stay a hole.
// Last, the stretches of the mesh boundary between two anchors are subdivided
// as VSA subdivides chords: at the vertex farthest from the chord, while that
// distance exceeds tan(epsilon/4)/2 of the chord's length, the sagitta of an
// arc turning by epsilon. The normals say nothing of how the boundary curves
// within a surface; this bounds it at the sphere's angular resolution.
// Returns the number of promoted vertices.
template <typename Mesh>
std::size_t select_anchors(const Feature_graph<Mesh>& g, std::vector<char>& is_anchor,
                           double epsilon_degrees = 0)
{
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  const Mesh& m = *g.mesh;
  is_anchor.assign(m.number_of_vertices(), 0);
  for(Vertex v : vertices(m))
    is_anchor[v.idx()] = is_feature_vertex(g.degree(v));

  std::size_t promoted = 0;
  for(const std::vector<Halfedge>& cycle : partition_boundary_cycles(g)) {
    const std::size_t n = cycle.size();
    // arc[i]: length along the cycle from target(cycle[0]) to target(cycle[i])
    std::vector<double> arc(n + 1, 0);
    for(std::size_t i = 1; i <= n; ++i) {
      const Halfedge h = cycle[i % n];
      arc[i] = arc[i - 1] + CGAL::sqrt(CGAL::to_double(
                 CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h)))));
    }
    auto corners = [&] {
      std::vector<std::size_t> c;
      for(std::size_t i = 0; i < n; ++i)
        if(is_anchor[m.target(cycle[i]).idx()])
          c.push_back(i);
      return c;
    };
    std::vector<std::size_t> c = corners();
    if(c.empty() && n >= 3) {
      is_anchor[m.target(cycle[0]).idx()] = 1;
      ++promoted;
      c = corners();
    }
    while(c.size() < 3 && c.size() < n) {
      // the longest stretch between consecutive corners, from c[k] to c[k+1]
      std::size_t best = 0;
      double best_length = -1;
      for(std::size_t k = 0; k < c.size(); ++k) {
        const std::size_t a = c[k], b = c[(k + 1) % c.size()];
        const double l = b > a ? arc[b] - arc[a] : arc[n] - arc[a] + arc[b];
        if(l > best_length) {
          best_length = l;
          best = k;
        }
      }
      const std::size_t a = c[best], b = c[(best + 1) % c.size()];
      const std::size_t steps = b > a ? b - a : n - a + b;
      if(steps < 2)
        break;  // no vertex strictly between: the cycle is as small as it gets
      std::size_t middle = (a + 1) % n;
      double middle_gap = -1;
      for(std::size_t s = 1; s < steps; ++s) {
        const std::size_t i = (a + s) % n;
        const double along = i >= a ? arc[i] - arc[a] : arc[n] - arc[a] + arc[i];
        const double gap = -CGAL::abs(along - best_length / 2);
        if(gap > middle_gap) {
          middle_gap = gap;
          middle = i;
        }
      }
      is_anchor[m.target(cycle[middle]).idx()] = 1;
      ++promoted;
      c = corners();
    }
    if(epsilon_degrees > 0 && c.size() >= 2)
      promoted += subdivide_boundary_chords(m, cycle, c, epsilon_degrees, is_anchor);
  }
  return promoted;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_ANCHORS_H
