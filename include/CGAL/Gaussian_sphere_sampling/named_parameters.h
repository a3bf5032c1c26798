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

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_NAMED_PARAMETERS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_NAMED_PARAMETERS_H

/// \file named_parameters.h
/// \brief Makes the package's named parameters members of `CGAL::parameters`.
///
/// `gauss_sphere_level`, `gauss_sphere`, `face_gauss_triangle_map`,
/// `max_normal_deviation` and `anchor_vertices` become named parameters like
/// CGAL's own, chainable with them in any order; their meanings are given with
/// the functions that read them. They are added to CGAL's list by an overlay
/// header in `include/CGAL/Gaussian_sphere_sampling/internal/np_overlay/`,
/// which must come before CGAL's headers on the include path; the CMake target
/// `CGAL::Gaussian_sphere_sampling` puts it there, and a translation unit that
/// misses it stops with an `#error` saying so. The overlay relies on
/// `#include_next`, which GCC and Clang provide and MSVC does not.
/// `vertex_feature_degree_map` is CGAL's own (from
/// `CGAL::Polygon_mesh_processing::detect_sharp_edges()`), with the same meaning.

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_NAMED_PARAMETERS_REGISTERED
#  error "Gaussian_sphere_sampling: its named parameters are not registered with CGAL. Put <prefix>/include/CGAL/Gaussian_sphere_sampling/internal/np_overlay on the include path before CGAL's headers (linking the CMake target CGAL::Gaussian_sphere_sampling does this)."
#endif

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_NAMED_PARAMETERS_H
