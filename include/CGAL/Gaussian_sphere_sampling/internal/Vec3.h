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
// Points and vectors in double precision, as the engine, the flips, the grid
// of the input faces and the test against the input compute with them,
// whatever the kernel of the mesh.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_VEC3_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_VEC3_H

#include <CGAL/number_utils.h>

#include <array>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

typedef std::array<double, 3> Vec3;

inline Vec3 sub3(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

template <typename P>
Vec3 to_vec3(const P& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_VEC3_H
