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
// Stage 3 of an iteration: the feature vertices, which become the vertices
// (anchors) of the output.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_ANCHORS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_ANCHORS_H

#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/clean_feature_graph.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

struct Anchor_statistics
{
  std::size_t feature_vertices = 0;   // more than two feature edges
  std::size_t boundary_corners = 0;   // where the mesh boundary turns by epsilon or more
  std::size_t promoted = 0;           // to give each polygon three vertices and to bound boundary chords
};

constexpr double pi = 3.14159265358979323846;

// The angle in degrees by which a polyline turns at b, going from a to c.
template <typename Point>
double turning_angle(const Point& a, const Point& b, const Point& c)
{
  const auto u = b - a, v = c - b;
  const double uu = CGAL::to_double(u * u), vv = CGAL::to_double(v * v);
  if(!(uu > 0) || !(vv > 0))
    return 0;
  const double cosine = CGAL::to_double(u * v) / std::sqrt(uu * vv);
  return std::acos((std::max)(-1.0, (std::min)(1.0, cosine))) * 180 / pi;
}

// Chord subdivision of the stretches of `cycle` between consecutive corners
// that run along the mesh boundary (see select_anchors()).
template <typename Point>
std::size_t subdivide_boundary_chords(const Working_mesh<Point>& m, const std::vector<Index>& cycle,
                                      const std::vector<std::size_t>& corners, double epsilon_degrees,
                                      std::vector<char>& is_anchor)
{
  typedef typename Kernel_traits<Point>::Kernel K;
  const double ratio = std::tan(epsilon_degrees * pi / 720) / 2;
  const std::size_t n = cycle.size();
  std::size_t promoted = 0;
  for(std::size_t k = 0; k < corners.size(); ++k) {
    const std::size_t a = corners[k], b = corners[(k + 1) % corners.size()];
    const std::size_t steps = b > a ? b - a : n - a + b;
    bool on_boundary = true;
    for(std::size_t s = 1; s <= steps && on_boundary; ++s)
      on_boundary = m.is_border(cycle[(a + s) % n]);
    if(!on_boundary)
      continue;
    // stretches still to check, as (start, number of steps) along the cycle
    std::vector<std::pair<std::size_t, std::size_t>> todo{{a, steps}};
    while(!todo.empty()) {
      const auto [start, length] = todo.back();
      todo.pop_back();
      if(length < 2)
        continue;
      const Point& p = m.point[m.target(cycle[start])];
      const Point& q = m.point[m.target(cycle[(start + length) % n])];
      const double chord = CGAL::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
      double farthest = -1;
      std::size_t at = 0;
      for(std::size_t s = 1; s < length; ++s) {
        const Point& r = m.point[m.target(cycle[(start + s) % n])];
        const double d = chord > 0 ? CGAL::to_double(CGAL::squared_distance(r, typename K::Segment_3(p, q)))
                                   : CGAL::to_double(CGAL::squared_distance(r, p));
        if(d > farthest) {
          farthest = d;
          at = s;
        }
      }
      if(!(CGAL::sqrt(farthest) > ratio * chord))
        continue;
      is_anchor[m.target(cycle[(start + at) % n])] = 1;
      ++promoted;
      todo.emplace_back(start, at);
      todo.emplace_back((start + at) % n, length - at);
    }
  }
  return promoted;
}

// Feature vertices: more than two feature edges (paper, Section 4), which
// includes the vertices where a partition boundary meets the mesh boundary.
// The mesh boundary is a feature of its own: a boundary vertex where the
// boundary turns by epsilon or more is kept too, as the corners of a flat
// sheet, whose normals say nothing of its outline.
// Then every partition boundary cycle with fewer than three of them (after the
// cleanup, only cycles along the mesh boundary, such as a hole inside one
// partition) gets vertices promoted until it has three, each at the middle, by
// length, of the longest stretch between two anchors: a polygon needs three
// vertices, and a hole must stay a hole.
// Last, the stretches of the mesh boundary between two anchors are subdivided
// as VSA subdivides chords: at the vertex farthest from the chord, while that
// distance exceeds tan(epsilon/4)/2 of the chord's length, the sagitta of an
// arc turning by epsilon. This bounds how the boundary curves within a surface
// at the sphere's angular resolution.
template <typename Point>
Anchor_statistics select_anchors(const Feature_graph<Point>& g, std::vector<char>& is_anchor,
                                 double epsilon_degrees = 0)
{
  const Working_mesh<Point>& m = g.mesh;
  Anchor_statistics stats;
  is_anchor.assign(m.number_of_vertices(), 0);
  for(Index v = 0; v < is_anchor.size(); ++v)
    if(g.is_feature_vertex(v)) {
      is_anchor[v] = 1;
      ++stats.feature_vertices;
    }

  Large_array<char> visited(m.corner_vertex.size(), 0);
  std::vector<double> arc;
  std::vector<std::size_t> c;
  g.for_each_boundary_cycle(all_corners(m), visited, char(1), [&](const std::vector<Index>& cycle) {
    const std::size_t n = cycle.size();
    // Most cycles run inside the mesh and have three feature vertices or
    // more: nothing below changes them, and they are passed over before
    // their lengths are measured.
    {
      std::size_t anchors = 0;
      bool border = false;
      for(std::size_t i = 0; i < n && !border; ++i) {
        border = m.is_border(cycle[i]);
        anchors += is_anchor[m.target(cycle[i])];
      }
      if(!border && anchors >= 3)
        return;
    }
    if(epsilon_degrees > 0)
      for(std::size_t i = 0; i < n; ++i) {
        const Index in = cycle[i], out = cycle[(i + 1) % n];
        const Index b = m.target(in);
        if(m.is_border(in) && m.is_border(out) && !is_anchor[b] &&
           turning_angle(m.point[m.vertex(in)], m.point[b], m.point[m.target(out)]) >= epsilon_degrees * (1 - 1e-9)) {
          is_anchor[b] = 1;
          ++stats.boundary_corners;
        }
      }
    // arc[i]: length along the cycle from target(cycle[0]) to target(cycle[i])
    arc.assign(n + 1, 0);
    for(std::size_t i = 1; i <= n; ++i)
      arc[i] = arc[i - 1] + edge_length(m, cycle[i % n]);
    auto corners = [&] {
      c.clear();
      for(std::size_t i = 0; i < n; ++i)
        if(is_anchor[m.target(cycle[i])])
          c.push_back(i);
    };
    corners();
    if(c.empty() && n >= 3) {
      is_anchor[m.target(cycle[0])] = 1;
      ++stats.promoted;
      corners();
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
      is_anchor[m.target(cycle[middle])] = 1;
      ++stats.promoted;
      corners();
    }
    if(epsilon_degrees > 0 && c.size() >= 2)
      stats.promoted += subdivide_boundary_chords(m, cycle, c, epsilon_degrees, is_anchor);
  });
  return stats;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_ANCHORS_H
