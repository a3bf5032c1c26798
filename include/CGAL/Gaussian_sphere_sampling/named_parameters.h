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
/// misses it stops with a `static_assert` saying so. The overlay relies on
/// `#include_next`, which GCC and Clang provide and MSVC does not. Within CGAL
/// itself the parameters would be in CGAL's own list and the overlay would go;
/// this header works either way.
/// `vertex_feature_degree_map` is CGAL's own (from
/// `CGAL::Polygon_mesh_processing::detect_sharp_edges()`), with the same meaning.

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// Registration is detected by its effect, a member `gauss_sphere_level()` of
// every named-parameter object, so that the same test holds whether the overlay
// or CGAL's own list (once the package is part of CGAL) declares the parameters.
template <typename NP, typename = void>
struct Has_gauss_sphere_level : std::false_type {};

template <typename NP>
struct Has_gauss_sphere_level<NP, decltype(void(std::declval<const NP&>().gauss_sphere_level(0)))>
  : std::true_type {};

static_assert(Has_gauss_sphere_level<CGAL::parameters::Default_named_parameters>::value,
              "Gaussian_sphere_sampling: its named parameters are not registered with CGAL. Put "
              "<prefix>/include/CGAL/Gaussian_sphere_sampling/internal/np_overlay on the include path "
              "before CGAL's headers (linking the CMake target CGAL::Gaussian_sphere_sampling does this).");

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_NAMED_PARAMETERS_H
