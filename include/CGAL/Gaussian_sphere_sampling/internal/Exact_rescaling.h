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
// The working mesh's points scaled by a power of two where the input is very
// large or very small, so that the approximation does not depend on the
// input's unit. The computations take up to fourth powers of lengths (squared
// areas, normals normalized, the error-driven quadrics' area-weighted squared
// distances, in float): a mesh of coordinates beyond about 1e77 or below
// 1e-77 came back unchanged or coarser than asked without a word, and one of
// coordinates of 1e15 stopped the error-driven mode at three times the vertex
// count asked for. A scaling by a power of two is exact and commutes with
// every rounded operation (but where one underflows or overflows): the result
// is the one of the same mesh in a unit where its bounding box's largest side
// is between 1/2 and 1. The input's own points come back at the end, so that
// the output's coordinates are the input's bit for bit.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_EXACT_RESCALING_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_EXACT_RESCALING_H

#include <CGAL/Gaussian_sphere_sampling/internal/Large_array.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

template <typename Point>
class Exact_rescaling
{
public:
  // Meshes whose bounding box's largest side is within [2^-16, 2^16] are
  // left as they are: their results are the same in any unit of that range
  // (both modes were measured the same, vertex for vertex, on triceratops
  // scaled by 2^-20 and 2^20), and stay byte for byte what they were.
  static constexpr int largest_unscaled_exponent = 16;

  // Scales the points of w, the first working mesh (by input number), if
  // its extent is outside that range.
  explicit Exact_rescaling(Working_mesh<Point>& w)
  {
    // The vertices on faces: one on none, which an input may have, can be
    // anywhere (a vertex at 1e100 scaled fandisk to 1e-100, and its
    // approximation came back unchanged). Those are left unscaled: nothing
    // reads their points, and restore() gives every vertex its own.
    std::array<double, 3> low, high;
    box_of_vertices_on_faces(w, low, high);
    double half_extent = 0, largest = 0;
    for(int k = 0; k < 3; ++k) {
      // halved: the difference of two coordinates of 1e308 overflows
      half_extent = (std::max)(half_extent, high[k] / 2 - low[k] / 2);
      largest = (std::max)({largest, std::abs(low[k]), std::abs(high[k])});
    }
    if(!(half_extent > 0) || !std::isfinite(half_extent))
      return;  // no point, or all on one point: nothing to measure
    int e = std::ilogb(half_extent) + 2;  // the extent is in [2^(e-1), 2^e)
    if(e >= -largest_unscaled_exponent && e <= largest_unscaled_exponent)
      return;
    // No coordinate may overflow: a tiny mesh far from the origin is scaled
    // up only as far as its coordinates allow.
    e = (std::max)(e, std::ilogb(largest) - 1000);
    if(e == 0)
      return;
    exponent_ = -e;
    original_ = w.point;
    for(Index v = 0; v < w.number_of_vertices(); ++v) {
      Point& p = w.point[v];
      if(w.vertex_corner[v] != nil)
        p = Point(std::ldexp(CGAL::to_double(p.x()), exponent_), std::ldexp(CGAL::to_double(p.y()), exponent_),
                  std::ldexp(CGAL::to_double(p.z()), exponent_));
    }
  }

  // The exponent k of the scaling by 2^k, 0 if none.
  int exponent() const { return exponent_; }
  // A length of the input's unit in the scaled one.
  double length(double x) const { return std::ldexp(x, exponent_); }
  // Gives the vertices of w, a working mesh made from the scaled one, their
  // input points back.
  void restore(Working_mesh<Point>& w) const
  {
    if(exponent_ == 0)
      return;
    for(std::size_t v = 0; v < w.point.size(); ++v)
      w.point[v] = original_[w.input[v]];
  }

private:
  int exponent_ = 0;
  Large_array<Point> original_;  // by input number, when scaled
};

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_EXACT_RESCALING_H
