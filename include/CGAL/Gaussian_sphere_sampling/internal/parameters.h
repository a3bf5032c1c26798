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
// Reading of the named parameters shared by the public functions, with their
// documented defaults in one place.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARAMETERS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARAMETERS_H

#include <CGAL/Gaussian_sphere_sampling/named_parameters.h>
#include <CGAL/Gaussian_sphere_sampling/Gauss_sphere.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Mesh_arrays.h>

#include <CGAL/Random.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

constexpr std::size_t default_gauss_sphere_level = 2;
constexpr unsigned int default_random_seed = 0;
constexpr std::size_t default_persistence_iterations = 100;

template <typename TriangleMesh, typename NamedParameters>
struct Parameter_types
{
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef Gauss_sphere<Geom_traits> Sphere;
};

template <typename NamedParameters>
std::size_t gauss_sphere_level(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  return choose_parameter(get_parameter(np, internal_np::gauss_sphere_level), default_gauss_sphere_level);
}

template <typename NamedParameters>
unsigned int random_seed(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  return choose_parameter(get_parameter(np, internal_np::random_seed), default_random_seed);
}

// The sphere passed with gauss_sphere(), or one of level gauss_sphere_level()
// in the orientation drawn from random_seed().
template <typename TriangleMesh, typename NamedParameters>
typename Parameter_types<TriangleMesh, NamedParameters>::Sphere
sphere_from_parameters(const NamedParameters& np)
{
  typedef typename Parameter_types<TriangleMesh, NamedParameters>::Sphere Sphere;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  if constexpr(!is_default_parameter<NamedParameters, internal_np::gauss_sphere_t>::value) {
    return get_parameter(np, internal_np::gauss_sphere);
  } else {
    CGAL::Random rng(random_seed(np));
    return Sphere(gauss_sphere_level(np), rng);
  }
}

template <typename TriangleMesh, typename NamedParameters>
auto point_map_from_parameters(const TriangleMesh& tm, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  return choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
}

template <typename TriangleMesh, typename NamedParameters>
typename Parameter_types<TriangleMesh, NamedParameters>::Geom_traits
geom_traits_from_parameters(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Parameter_types<TriangleMesh, NamedParameters>::Geom_traits Geom_traits;
  return choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));
}

template <typename ConcurrencyTag, typename TriangleMesh, typename NamedParameters>
Mesh_arrays<TriangleMesh, typename Parameter_types<TriangleMesh, NamedParameters>::Geom_traits>
mesh_arrays_from_parameters(const TriangleMesh& tm, const NamedParameters& np)
{
  return make_mesh_arrays<ConcurrencyTag>(tm, point_map_from_parameters(tm, np),
                                          CGAL::get_initialized_vertex_index_map(tm, np),
                                          CGAL::get_initialized_face_index_map(tm, np),
                                          geom_traits_from_parameters<TriangleMesh>(np));
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARAMETERS_H
