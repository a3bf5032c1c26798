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

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_DETECT_FEATURE_EDGES_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_DETECT_FEATURE_EDGES_H

#include <CGAL/Gaussian_sphere_sampling/internal/check_input.h>
#include <CGAL/Gaussian_sphere_sampling/internal/classify_faces.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {

/*!
\ingroup PkgGaussianSphereSamplingRef

\brief detects the feature edges of a triangle mesh against one orientation of
the Gauss sphere (paper, Section 4).

Each face is mapped to the Gauss triangle that its normal pierces. An edge is
a *feature edge* when its two faces pierce different Gauss triangles, and every
edge on the mesh boundary is a feature edge. A vertex with more than two incident
feature edges is a *feature vertex*.

A degenerate face (zero area, or so thin that the sine of its angle at its first
vertex is below 1e-10) has no reliable normal: it takes the Gauss triangle of a
neighbour, the one across its longest edge that has a Gauss triangle, so that it
never creates a feature edge of its own. The faces of a connected component
made of degenerate faces only get `Gauss_sphere::null_triangle` and make no
feature edge among themselves.

The Gauss sphere is the one given by `gauss_sphere`, or one of level
`gauss_sphere_level` in the random orientation drawn from `random_seed`: the
orientation of the first iteration of `approximate_triangle_mesh()` and the first
orientation of `compute_feature_persistence()` with the same seed and level.

A `Surface_mesh` with removed elements (before `collect_garbage()`) is
accepted as it is, with the result of its garbage-collected copy.

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (needs
TBB): the face normals and the point location run in parallel; the result is the
same.
\tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
\tparam EdgeIsFeatureMap a model of `WritablePropertyMap` with
`boost::graph_traits<TriangleMesh>::%edge_descriptor` as key and `bool` as value
\tparam NamedParameters a sequence of <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">Named Parameters</a>

\param tm the input triangle mesh
\param edge_is_feature_map receives `true` for every feature edge and `false`
for every other edge
\param np an optional sequence of <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">Named Parameters</a>
among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{gauss_sphere_level}
    \cgalParamDescription{the subdivision level of the Gauss sphere}
    \cgalParamType{`std::size_t`, from 0 to `Gauss_sphere::max_level` (8)}
    \cgalParamDefault{2 (128 Gauss triangles, \f$ \epsilon \f$ = 33.557 degrees)}
    \cgalParamExtra{ignored when `gauss_sphere` is given}
  \cgalParamNEnd
  \cgalParamNBegin{random_seed}
    \cgalParamDescription{the seed of the random orientation of the Gauss sphere}
    \cgalParamType{`unsigned int`}
    \cgalParamDefault{0; the same seed gives the same result}
    \cgalParamExtra{ignored when `gauss_sphere` is given}
  \cgalParamNEnd
  \cgalParamNBegin{gauss_sphere}
    \cgalParamDescription{an already oriented sphere to classify against, for
                          instance to classify several meshes against one orientation}
    \cgalParamType{`Gauss_sphere<GT>`, where `GT` is the type of the geometric traits below}
    \cgalParamDefault{`Gauss_sphere<GeomTraits>(level, rng)` with `level` from
                      `gauss_sphere_level` and `rng` seeded by `random_seed`}
  \cgalParamNEnd
  \cgalParamNBegin{face_gauss_triangle_map}
    \cgalParamDescription{receives, for each face, the Gauss triangle its normal
                          pierces (or inherits, for a degenerate face), an index
                          into the sphere's triangles or `Gauss_sphere::null_triangle`}
    \cgalParamType{a model of `WritablePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::%face_descriptor` as key and
                   `std::size_t` as value}
    \cgalParamDefault{unused}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_feature_degree_map}
    \cgalParamDescription{receives, for each vertex, its number of incident
                          feature edges; feature vertices have more than two}
    \cgalParamExtra{a named parameter of CGAL's own (see
                    `CGAL::Polygon_mesh_processing::detect_sharp_edges()`), with the
                    same meaning}
    \cgalParamType{a model of `WritablePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and
                   `std::size_t` as value}
    \cgalParamDefault{unused}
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

\returns the number of feature edges

\throws std::invalid_argument if `tm` is not a triangle mesh, if `gauss_sphere_level` exceeds 8, or if a point of
`vertex_point_map` has a NaN or infinite coordinate (in every build; nothing is
written to the output maps then)

\cgalHeading{Complexity}
Linear in the size of the mesh: `O(level)` per face, `O(1)` per edge, plus
the building of the sphere's triangulation the first time a level is used.

\sa `compute_feature_persistence()`
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag,
          typename TriangleMesh,
          typename EdgeIsFeatureMap,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
std::size_t detect_feature_edges(const TriangleMesh& tm,
                                 EdgeIsFeatureMap edge_is_feature_map,
                                 const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef typename internal::Parameter_types<TriangleMesh, CGAL_NP_CLASS>::Geom_traits Geom_traits;
  internal::check_triangle_mesh(tm, "detect_feature_edges");
  const auto vpm = internal::point_map_from_parameters(tm, np);
  internal::check_finite_points(tm, vpm, "detect_feature_edges");

  // One orientation: each edge is classified as it is read. The edge table
  // that persistence reuses over many orientations would make this a fifth
  // slower on fandisk.
  internal::Mesh_arrays<TriangleMesh, Geom_traits> arrays;
  const internal::Mesh_numbering number(tm, CGAL::get_initialized_vertex_index_map(tm, np),
                                        CGAL::get_initialized_face_index_map(tm, np), arrays);
  internal::fill_face_arrays<ConcurrencyTag>(tm, vpm, number, internal::geom_traits_from_parameters<TriangleMesh>(np),
                                             arrays);
  std::vector<std::size_t> pierced;
  internal::classify_faces<ConcurrencyTag>(arrays, internal::sphere_from_parameters<TriangleMesh>(np), pierced);

  constexpr bool wants_degree = !is_default_parameter<CGAL_NP_CLASS, internal_np::vertex_feature_degree_t>::value;
  std::vector<std::size_t> degree(wants_degree ? arrays.vertices.size() : 0, 0);
  std::size_t count = 0;
  internal::Edge_record record;
  for(auto e : edges(tm)) {
    number.edge(tm, e, record);
    const bool feature = internal::is_feature_edge(record, pierced);
    put(edge_is_feature_map, e, feature);
    count += feature;
    if constexpr(wants_degree) {
      if(feature) {
        ++degree[record.vertex[0]];
        ++degree[record.vertex[1]];
      }
    }
  }

  if constexpr(!is_default_parameter<CGAL_NP_CLASS, internal_np::face_gauss_triangle_t>::value) {
    auto face_map = get_parameter(np, internal_np::face_gauss_triangle);
    for(std::size_t f = 0; f < arrays.faces.size(); ++f)
      put(face_map, arrays.faces[f], pierced[f]);
  }
  if constexpr(wants_degree) {
    auto degree_map = get_parameter(np, internal_np::vertex_feature_degree);
    for(std::size_t v = 0; v < arrays.vertices.size(); ++v)
      put(degree_map, arrays.vertices[v], degree[v]);
  }
  return count;
}

} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_DETECT_FEATURE_EDGES_H
