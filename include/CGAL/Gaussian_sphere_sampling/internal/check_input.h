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
// Checks of the input that the public functions make in every build, not only
// in debug: bad input is rejected with an exception that names the function.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CHECK_INPUT_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CHECK_INPUT_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// A NaN or infinite coordinate gives NaN normals and NaN distances that no
// comparison orders: classification and the error bounds would then be
// silently meaningless. One pass over the points.
template <class TriangleMesh, class VertexPointMap>
void check_finite_points(const TriangleMesh& tm, VertexPointMap vpm, const char* function_name)
{
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    if(!(CGAL::is_finite(p.x()) && CGAL::is_finite(p.y()) && CGAL::is_finite(p.z())))
      throw std::invalid_argument(std::string(function_name) + ": the input has a non-finite coordinate");
  }
}

// A face of more than three sides has no one normal: its edges'
// classification would mean nothing (all 12 edges of a cube of quads came out
// features, with assertions off). One pass over the faces (is_triangle_mesh()
// tests next(next(next(h))) == h: a halfedge that is its own next passes,
// which read_working_mesh() refuses).
template <class TriangleMesh>
void check_triangle_mesh(const TriangleMesh& tm, const char* function_name)
{
  if(!CGAL::is_triangle_mesh(tm))
    throw std::invalid_argument(std::string(function_name) + ": the input is not a triangle mesh");
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CHECK_INPUT_H
