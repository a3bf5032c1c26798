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
// One iteration of the paper's Algorithm 1: classify against a rotated
// sphere, partition, clean, select the feature vertices, wire and triangulate.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_APPROXIMATION_ITERATION_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_APPROXIMATION_ITERATION_H

#include <CGAL/Gaussian_sphere_sampling/Gauss_sphere.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/classify_faces.h>
#include <CGAL/Gaussian_sphere_sampling/internal/clean_feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/contract_partitions.h>
#include <CGAL/Gaussian_sphere_sampling/internal/select_anchors.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

struct Iteration_statistics
{
  std::size_t feature_edges = 0;
  Cleanup_statistics cleanup;
  std::size_t feature_vertices = 0;      // after cleanup, before promotion
  std::size_t promoted_vertices = 0;     // to keep holes and polygons at least triangles
  Contraction_statistics contraction;
  std::size_t repair_rounds = 0;         // contractions redone to remove self-intersections
  double seconds_classification = 0, seconds_cleanup = 0, seconds_triangulation = 0;  // repair included
};

// The feature edges of the working mesh against `sphere`, by edge index.
template <typename ConcurrencyTag, typename GeomTraits>
std::vector<char> classify_working_mesh(const Working_mesh<GeomTraits>& w, const Gauss_sphere<GeomTraits>& sphere)
{
  const auto arrays = mesh_arrays_from_parameters<ConcurrencyTag>(w.mesh, CGAL::parameters::geom_traits(GeomTraits()));
  std::vector<std::size_t> pierced, degree;
  std::vector<char> feature;
  classify_faces<ConcurrencyTag>(arrays, sphere, pierced);
  mark_feature_edges(arrays, pierced, feature, degree);
  return feature;  // Mesh_arrays numbers the edges of a garbage-free Surface_mesh by index
}

// Replaces `w` by its approximation against `sphere`. The vertices of the
// result are vertices of `w`.
template <typename ConcurrencyTag, typename GeomTraits>
Iteration_statistics approximate_once(Working_mesh<GeomTraits>& w, const Gauss_sphere<GeomTraits>& sphere)
{
  typedef typename Working_mesh<GeomTraits>::Mesh Mesh;
  typedef typename Mesh::Face_index Face;
  Iteration_statistics stats;
  CGAL::Real_timer timer;

  // Stage 1 (paper, Section 4): feature edges, the mesh boundary included.
  timer.start();
  Feature_graph<Mesh> features(w.mesh, classify_working_mesh<ConcurrencyTag>(w, sphere));
  for(char f : features.is_feature)
    stats.feature_edges += f;
  stats.seconds_classification = timer.time();

  // Stages 2 to 4: the feature edges bound the partitions; the noise
  // configurations of Figure 7 go; what remains gives the feature vertices.
  timer.reset();
  stats.cleanup = clean_feature_graph(features);
  std::vector<char> is_anchor;
  stats.promoted_vertices = select_anchors(features, is_anchor, sphere.epsilon());
  for(char a : is_anchor)
    stats.feature_vertices += a;
  stats.feature_vertices -= stats.promoted_vertices;
  stats.seconds_cleanup = timer.time();

  // Stages 5 and 6: wires and triangulation. Where the result intersects
  // itself, the cells of the anchors of the faces involved are kept as they
  // are and the contraction is redone, until no intersection is left or no
  // vertex is left to keep (the input itself intersects there).
  timer.reset();
  const Working_mesh<GeomTraits> before = w;
  std::vector<char> anchors = is_anchor;

  // The repair's look-ups, built on its first round only: the vertex number in
  // `before` (no garbage there) of each input vertex, and the faces of `before`.
  std::vector<std::pair<std::size_t, std::size_t>> number_by_input;
  std::set<std::array<std::size_t, 3>> input_faces;
  auto number_of = [&](std::size_t input) {
    return std::lower_bound(number_by_input.begin(), number_by_input.end(),
                            std::make_pair(input, std::size_t(0)))->second;
  };
  auto triple = [](const Working_mesh<GeomTraits>& m, Face f) {
    std::array<std::size_t, 3> t;
    std::size_t i = 0;
    for(auto v : vertices_around_face(m.mesh.halfedge(f), m.mesh))
      t[i++] = get(m.input, v);
    std::sort(t.begin(), t.end());
    return t;
  };

  for(;;) {
    w = before;
    Feature_graph<Mesh> g = features;
    g.mesh = &w.mesh;
    Partition_contraction<Mesh> contraction(w.mesh, g, anchors, w.input);
    stats.contraction = contraction.run();
    const std::vector<std::size_t>& collapsed_into = contraction.collapsed_into();

    std::vector<std::pair<Face, Face>> pairs;
    if(stats.contraction.collapses > 0)
      CGAL::Polygon_mesh_processing::self_intersections(w.mesh, std::back_inserter(pairs));
    if(pairs.empty())
      break;

    if(number_by_input.empty()) {
      for(auto v : vertices(before.mesh))
        number_by_input.emplace_back(get(before.input, v), v.idx());
      std::sort(number_by_input.begin(), number_by_input.end());
      for(Face f : faces(before.mesh))
        input_faces.insert(triple(before, f));
    }
    // Two faces that are both faces of this iteration's input intersected
    // already there: nothing to repair. Otherwise keep every vertex of the
    // cells of the corners of the intersecting faces.
    std::vector<char> corner(anchors.size(), 0);
    for(const auto& fp : pairs) {
      if(input_faces.count(triple(w, fp.first)) && input_faces.count(triple(w, fp.second)))
        continue;
      for(Face f : {fp.first, fp.second})
        for(auto v : vertices_around_face(w.mesh.halfedge(f), w.mesh))
          corner[number_of(get(w.input, v))] = 1;
    }
    std::size_t added = 0;
    for(std::size_t v = 0; v < anchors.size(); ++v) {
      std::size_t r = v;
      while(collapsed_into[r] != npos)
        r = collapsed_into[r];
      if(corner[r] && !anchors[v]) {
        anchors[v] = 1;
        ++added;
      }
    }
    ++stats.repair_rounds;
    if(added == 0)
      break;
  }
  stats.seconds_triangulation = timer.time();
  w.mesh.collect_garbage();
  return stats;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_APPROXIMATION_ITERATION_H
