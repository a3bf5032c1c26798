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

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_COMPUTE_FEATURE_PERSISTENCE_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_COMPUTE_FEATURE_PERSISTENCE_H

#include <CGAL/Gaussian_sphere_sampling/internal/check_input.h>
#include <CGAL/Gaussian_sphere_sampling/internal/classify_faces.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parameters.h>

#include <CGAL/Random.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {

/*!
\ingroup PkgGaussianSphereSamplingRef
\brief The default visitor of `compute_feature_persistence()`: does nothing.

A visitor is any copyable class, or lambda, with
`void operator()(std::size_t done, std::size_t total)`; it is copied into the
function and called after each orientation with the number of orientations
done so far and `number_of_iterations`, so that a long computation (a
thousand orientations of a mesh of a million faces take about half a minute)
can report its progress.
*/
struct Null_persistence_visitor
{
  /// does nothing.
  void operator()(std::size_t, std::size_t) const {}
};

/*!
\ingroup PkgGaussianSphereSamplingRef

\brief computes the persistence of the feature edges and feature vertices of a
triangle mesh (paper, Section 5 and Figure 5).

The Gauss sphere is put in `number_of_iterations` orientations drawn uniformly
at random; in each, the feature edges and feature vertices are detected as by
`detect_feature_edges()`. The *persistence* of an edge or a vertex is the
fraction of these orientations in which it is a feature. For the same
`random_seed` the result is the same; the first orientation is the one
`detect_feature_edges()` uses with the same seed and level. A boundary edge is a
feature edge in every orientation: its persistence is 1.

The mesh is read once: face normals and adjacency are gathered before the first
orientation, and each orientation costs one point location per face and one
comparison per edge.

A `Surface_mesh` with removed elements (before `collect_garbage()`) is
accepted as it is, with the result of its garbage-collected copy.

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (needs
TBB): the point location of each orientation runs in parallel; the result is the same
\tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
\tparam EdgePersistenceMap a model of `WritablePropertyMap` with
`boost::graph_traits<TriangleMesh>::%edge_descriptor` as key and `double` as value
\tparam VertexPersistenceMap a model of `WritablePropertyMap` with
`boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and `double` as value
\tparam NamedParameters a sequence of <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">Named Parameters</a>

\param tm the input triangle mesh
\param edge_persistence_map receives, for each edge, its persistence in `[0,1]`
\param vertex_persistence_map receives, for each vertex, its persistence in `[0,1]`
\param np an optional sequence of <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">Named Parameters</a>
among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the number of random orientations of the Gauss sphere}
    \cgalParamType{`std::size_t`, positive}
    \cgalParamDefault{100: persistence is then known to within 0.05 (one
                      standard deviation of a frequency over 100 draws is at most 0.05)}
  \cgalParamNEnd
  \cgalParamNBegin{gauss_sphere_level}
    \cgalParamDescription{the subdivision level of the Gauss sphere}
    \cgalParamType{`std::size_t`, from 0 to `Gauss_sphere::max_level` (8)}
    \cgalParamDefault{2 (128 Gauss triangles, \f$ \epsilon \f$ = 33.557 degrees)}
  \cgalParamNEnd
  \cgalParamNBegin{random_seed}
    \cgalParamDescription{the seed of the sequence of random orientations}
    \cgalParamType{`unsigned int`}
    \cgalParamDefault{0; the same seed gives the same result}
  \cgalParamNEnd
  \cgalParamNBegin{visitor}
    \cgalParamDescription{called after each orientation with the number of
                          orientations done and `number_of_iterations`}
    \cgalParamType{a class with `void operator()(std::size_t, std::size_t)`}
    \cgalParamDefault{`Null_persistence_visitor`}
    \cgalParamExtra{the output maps are written after the last call: a
                    visitor that throws ends the computation with the maps
                    as they were}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a model of `ReadablePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and
                   `%Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class, which computes the face normals}
    \cgalParamType{a class model of `Kernel`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
    \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and `std::size_t` as value type}
    \cgalParamDefault{an automatically indexed internal map}
  \cgalParamNEnd
  \cgalParamNBegin{face_index_map}
    \cgalParamDescription{a property map associating to each face of `tm` a unique index between `0` and `num_faces(tm) - 1`}
    \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%face_descriptor` as key and `std::size_t` as value type}
    \cgalParamDefault{an automatically indexed internal map}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws std::invalid_argument if `tm` is not a triangle mesh, if `number_of_iterations` is 0, if
`gauss_sphere_level` exceeds 8, or if a point of `vertex_point_map` has a NaN or
infinite coordinate (in every build; nothing is written to the output maps then)

\cgalHeading{Complexity}
`O(number_of_iterations * (level * #faces + #edges))`, plus `O(#faces)` once.

\sa `detect_feature_edges()`
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag,
          typename TriangleMesh,
          typename EdgePersistenceMap,
          typename VertexPersistenceMap,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
void compute_feature_persistence(const TriangleMesh& tm,
                                 EdgePersistenceMap edge_persistence_map,
                                 VertexPersistenceMap vertex_persistence_map,
                                 const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename internal::Parameter_types<TriangleMesh, CGAL_NP_CLASS>::Sphere Sphere;
  internal::check_triangle_mesh(tm, "compute_feature_persistence");

  const std::size_t iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations),
                                                  internal::default_persistence_iterations);
  // A frequency over no orientation is 0/0.
  if(iterations == 0)
    throw std::invalid_argument("compute_feature_persistence: number_of_iterations must be positive");
  internal::check_finite_points(tm, internal::point_map_from_parameters(tm, np), "compute_feature_persistence");
  auto visitor = choose_parameter(get_parameter(np, internal_np::visitor), Null_persistence_visitor());

  const auto arrays = internal::mesh_arrays_from_parameters<ConcurrencyTag>(tm, np);
  CGAL::Random rng(internal::random_seed(np));
  Sphere sphere(internal::gauss_sphere_level(np), rng);

  std::vector<std::size_t> edge_count(arrays.edges.size(), 0), vertex_count(arrays.vertices.size(), 0);
  std::vector<std::size_t> pierced, degree;
  std::vector<char> edge_is_feature;
  for(std::size_t i = 0; i < iterations; ++i) {
    if(i > 0)
      sphere.set_random_rotation(rng);
    internal::classify_faces<ConcurrencyTag>(arrays, sphere, pierced);
    internal::mark_feature_edges(arrays, pierced, edge_is_feature, degree);
    for(std::size_t e = 0; e < edge_count.size(); ++e)
      edge_count[e] += edge_is_feature[e];
    for(std::size_t v = 0; v < vertex_count.size(); ++v)
      vertex_count[v] += internal::is_feature_vertex(degree[v]);
    visitor(i + 1, iterations);
  }

  const double n = double(iterations);
  for(std::size_t e = 0; e < arrays.edges.size(); ++e)
    put(edge_persistence_map, arrays.edges[e], double(edge_count[e]) / n);
  for(std::size_t v = 0; v < arrays.vertices.size(); ++v)
    put(vertex_persistence_map, arrays.vertices[v], double(vertex_count[v]) / n);
}

} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_COMPUTE_FEATURE_PERSISTENCE_H
