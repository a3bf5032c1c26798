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
// The input surface under an output face: the input face nearest to the
// face's centroid, found by walking the input from the face's corners, which
// are input vertices, and, where another sheet of a thin part may be nearer,
// by a search of a grid of the input faces (Face_grid.h). No face may point
// against it. The collapse engine's own
// bound, the input face that a face slot stood for (its reference normal),
// says little of the input under a face that collapses have stretched far
// from that slot: triceratops kept 10 to 14 faces of a few hundred pointing
// against the input face nearest to their centroid at level 1 (small faces
// standing nearly upright on the surface, 70 to 90 degrees from their
// reference normal, or faces across a thin part), and the faces assigned no
// input sample by the flips' assignment were most of them, so that the
// samples could not tell them either.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_INPUT_SURFACE_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_INPUT_SURFACE_H

#include <CGAL/Gaussian_sphere_sampling/internal/Face_grid.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Vec3.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// The distance from p to the triangle (a, b, c), by the regions of Ericson's
// Real-Time Collision Detection, 5.1.5.
inline double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = sub3(b, a), ac = sub3(c, a), ap = sub3(p, a);
  auto at = [&](double v, double w) {  // the distance to a + v ab + w ac
    const Vec3 q{{a[0] + v * ab[0] + w * ac[0], a[1] + v * ab[1] + w * ac[1], a[2] + v * ab[2] + w * ac[2]}};
    const Vec3 d = sub3(p, q);
    return std::sqrt(dot3(d, d));
  };
  const double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if(d1 <= 0 && d2 <= 0)
    return at(0, 0);
  const Vec3 bp = sub3(p, b);
  const double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if(d3 >= 0 && d4 <= d3)
    return at(1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0 && d1 >= 0 && d3 <= 0)
    return at(d1 / (d1 - d3), 0);
  const Vec3 cp = sub3(p, c);
  const double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
  if(d6 >= 0 && d5 <= d6)
    return at(0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0 && d2 >= 0 && d6 <= 0)
    return at(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);
  }
  const double denominator = va + vb + vc;
  if(!(denominator > 0))  // a degenerate triangle: its nearest corner
    return (std::min)({at(0, 0), at(1, 0), at(0, 1)});
  return at(vb / denominator, vc / denominator);
}

// The input as the flip pass and the test of faces against the input
// (below) read it, taken from the working mesh before the first
// collapse: its points and connectivity. The arrays that only the collapses
// read (input numbers, features, reference normals) are left out: the whole
// copy lives through the call and, on 4.8 million faces, was a quarter of its
// peak memory.
template <typename Point>
Working_mesh<Point> input_reference(const Working_mesh<Point>& w)
{
  Working_mesh<Point> r;
  r.point = w.point;
  r.vertex_corner = w.vertex_corner;
  r.corner_vertex = w.corner_vertex;
  r.opposite = w.opposite;
  r.face_removed = w.face_removed;
  return r;
}

// The inverse of input_reference(): w becomes the input working mesh again
// (input numbers, no feature, the reference normals), its arrays reused.
template <typename Point>
void restore_input(Working_mesh<Point>& w, const Working_mesh<Point>& reference)
{
  w.point = reference.point;
  w.vertex_corner = reference.vertex_corner;
  w.corner_vertex = reference.corner_vertex;
  w.opposite = reference.opposite;
  w.face_removed = reference.face_removed;
  w.input.resize(w.point.size());
  for(std::size_t i = 0; i < w.input.size(); ++i)
    w.input[i] = i;
  w.feature.assign(w.corner_vertex.size(), 0);
  set_reference_normals(w);
}

// The input working mesh (numbered by input number), asked which way the
// input faces near a point face.
template <typename Point>
class Input_surface
{
public:
  // `unit_normals`: as Face_grid's.
  explicit Input_surface(const Working_mesh<Point>& input,
                         const Large_array<std::array<float, 3>>* unit_normals = nullptr)
    : in_(input), grid_(input, unit_normals)
  {}

  const Working_mesh<Point>& mesh() const { return in_; }

  // Whether the triangle (a, b, c) points against the input near its
  // centroid: the input face nearest to the centroid has a normal at more
  // than 90 degrees from its own. The search starts at the vertex that a
  // descent from the start nearest to the centroid (among `starts`, its
  // corners) ends at, the vertex nearest to the centroid that no neighbour
  // improves on, and measures the faces around it: most often the nearest
  // face of the whole input, but a thin part may bring another sheet nearer.
  // Their least distance then bounds a search of the grid (Face_grid.h) for
  // a face as near that points against the triangle, which finds any such
  // face, of another sheet or of the ring beyond; only if there is one are
  // all faces within that distance measured. The faces around the vertex
  // thus only set the search's radius: measuring its second ring too, as
  // before, gave the same answers (the outputs of 11 of CGAL's meshes at
  // levels 1 to 3, bit for bit), and on triceratops at level 1 the walks
  // were a sixth of the call. (Descents from all three corners were 1.5
  // times slower on the subdivided bunny, and missed the other sheet as
  // well.) Faces at the least distance up to rounding (the two faces of the
  // edge nearest to the centroid, across a crease) all count: the one
  // nearest for another measure may be either.
  //
  // With `max_steps`, a descent that has not stopped after that many steps
  // ends the test, which returns true: the face may point against the input,
  // unknown. A face far from the input, as one across a long thin band, is
  // reached only by a descent along the band, as many steps as the band is
  // long (see Collapse_engine.h).
  bool points_against(const Vec3& a, const Vec3& b, const Vec3& c, std::initializer_list<Index> starts,
                      std::size_t max_steps = unlimited_steps) const
  {
    const Vec3 n = cross3(sub3(b, a), sub3(c, a));
    if(!(dot3(n, n) > 0))
      return false;  // a degenerate face has no side
    const Vec3 p{{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}};
    Index start = nil;
    double start_distance = (std::numeric_limits<double>::infinity)();
    for(Index s : starts)
      if(s != nil && in_.vertex_corner[s] != nil && squared_distance(p, s) < start_distance) {
        start = s;
        start_distance = squared_distance(p, s);
      }
    if(start == nil)
      return false;
    const Index v = descend(p, start, max_steps);
    if(v == nil)
      return true;  // not known within max_steps
    double best = (std::numeric_limits<double>::infinity)(), tie = 0;
    bool against = false;
    // Measuring a face twice changes nothing: it ties with itself.
    auto measure = [&](Index g) {
      const Vec3 x = corner_point(g, 0), y = corner_point(g, 1), z = corner_point(g, 2);
      const double d = point_triangle_distance(p, x, y, z);
      const bool opposed = dot3(n, cross3(sub3(y, x), sub3(z, x))) < 0;
      // the margin covers the rounding of the distances of a shared edge
      const double margin = 1e-9 * std::sqrt(dot3(sub3(y, x), sub3(y, x)) + dot3(sub3(z, x), sub3(z, x)));
      if(d < best - tie) {
        against = opposed;
        best = d;
        tie = margin;
      } else if(d <= best + (std::max)(tie, margin)) {
        against = against || opposed;
        tie = (std::max)(tie, margin);
      }
    };
    in_.for_each_corner_around(v, [&](Index corner) { measure(face_of(corner)); });
    if(!against) {
      // Most faces lie over one sheet of the input, whose faces all face
      // their way: only the cells that may hold a face against them are
      // searched for one nearer than the faces of the walk.
      const double length = std::sqrt(dot3(n, n));
      const Vec3 facing{{n[0] / length, n[1] / length, n[2] / length}};
      bool nearer = false;
      grid_.for_each_face_near(p, best + tie, [&](Index g) {
        const Vec3 x = corner_point(g, 0), y = corner_point(g, 1), z = corner_point(g, 2);
        nearer = nearer || (dot3(n, cross3(sub3(y, x), sub3(z, x))) < 0 &&
                            point_triangle_distance(p, x, y, z) <= best + tie);
      }, &facing);
      if(!nearer)
        return false;
    }
    grid_.for_each_face_near(p, best + tie, measure);
    return against;
  }

  // The same for the face (x, y, z) of a working mesh w made from the input,
  // whose vertices are input vertices (w.input).
  bool points_against(const Working_mesh<Point>& w, Index x, Index y, Index z,
                      std::size_t max_steps = unlimited_steps) const
  {
    return points_against(to_vec3(w.point[x]), to_vec3(w.point[y]), to_vec3(w.point[z]),
                          {Index(w.input[x]), Index(w.input[y]), Index(w.input[z])}, max_steps);
  }

  static constexpr std::size_t unlimited_steps = ~std::size_t(0);

private:
  Vec3 point(Index v) const { return to_vec3(in_.point[v]); }
  Vec3 corner_point(Index face, Index k) const { return point(in_.corner_vertex[3 * face + k]); }
  double squared_distance(const Vec3& p, Index v) const
  {
    const Vec3 d = sub3(point(v), p);
    return dot3(d, d);
  }

  // The input vertex where the descent from `start` to p stops: each step
  // goes to the neighbour nearest to p, while one is nearer than the vertex;
  // nil if it has not stopped after `max_steps` steps.
  Index descend(const Vec3& p, Index start, std::size_t max_steps) const
  {
    if(start == nil || in_.vertex_corner[start] == nil)
      return nil;
    Index v = start;
    double d = squared_distance(p, v);
    for(std::size_t step = 0;; ++step) {
      if(step == max_steps)
        return nil;
      Index next = v;
      in_.for_each_neighbor(v, [&](Index w, Index) {
        const double e = squared_distance(p, w);
        if(e < d) {
          d = e;
          next = w;
        }
      });
      if(next == v)
        return v;
      v = next;
    }
  }

  const Working_mesh<Point>& in_;
  Face_grid<Point> grid_;
};

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_INPUT_SURFACE_H
