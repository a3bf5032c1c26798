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
// The one classification routine of the package (paper, Section 4): every face
// gets the Gauss triangle its normal pierces, and every edge whose two faces
// got different Gauss triangles is a feature edge. Feature detection,
// persistence and approximation all call these functions.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLASSIFY_FACES_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLASSIFY_FACES_H

#include <CGAL/Gaussian_sphere_sampling/Gauss_sphere.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Mesh_arrays.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parallel_for.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// A degenerate face has no normal of its own; it takes the Gauss triangle of
// its neighbour across its longest edge, so that it never separates two faces
// that agree, and it creates no feature edge that its neighbours would not
// create. The propagation goes in rounds, each reading only what earlier
// rounds wrote, so that its result does not depend on the order of the
// faces. Faces with no non-degenerate face in their connected component keep
// `null`: they agree with each other and make no feature edge among
// themselves. Each of `degenerate_faces` has `face` and `neighbor`, its
// neighbours by decreasing length of the shared edge (npos across the
// boundary); `pierced` holds `null` for them on entry.
template <typename DegenerateFaces, typename Pierced>
void inherit_pierced_triangles(const DegenerateFaces& degenerate_faces, std::size_t null,
                               Pierced& pierced)
{
  std::vector<std::size_t> pending(degenerate_faces.size());
  for(std::size_t i = 0; i < pending.size(); ++i)
    pending[i] = i;
  std::vector<std::pair<std::size_t, std::size_t>> inherited;
  while(!pending.empty()) {
    std::vector<std::size_t> still_pending;
    inherited.clear();
    for(std::size_t d : pending) {
      const auto& df = degenerate_faces[d];
      std::size_t id = null;
      for(std::size_t neighbor : df.neighbor)
        if(neighbor != npos && pierced[neighbor] != null) {
          id = pierced[neighbor];
          break;
        }
      if(id == null)
        still_pending.push_back(d);
      else
        inherited.emplace_back(df.face, id);
    }
    if(inherited.empty())
      break;
    for(const auto& fi : inherited)
      pierced[fi.first] = fi.second;
    pending.swap(still_pending);
  }
}

// Fills `pierced[i]` with the Gauss triangle pierced by the normal of face i
// (null for degenerate faces, which then inherit one as above).
// `Arrays` is Mesh_arrays or any class with the same `face_normals` and
// `degenerate_faces` members.
template <typename ConcurrencyTag, typename Arrays, typename GeomTraits>
void classify_faces(const Arrays& a,
                    const Gauss_sphere<GeomTraits>& sphere,
                    std::vector<std::size_t>& pierced)
{
  pierced.resize(a.face_normals.size());
  for_each_index<ConcurrencyTag>(pierced.size(), [&](std::size_t i) {
    pierced[i] = sphere.pierced_triangle(a.face_normals[i]);
  });
  inherit_pierced_triangles(a.degenerate_faces, Gauss_sphere<GeomTraits>::null_triangle, pierced);
}

// Paper, Section 4 and Section 6 "Handling meshes with boundaries": an edge is a
// feature edge when its faces pierce different Gauss triangles, or when it lies
// on the mesh boundary.
// `second_face` is npos for a boundary edge.
template <typename Pierced>
bool is_feature_edge(std::size_t face, std::size_t second_face, const Pierced& pierced)
{
  return second_face == npos || pierced[face] != pierced[second_face];
}

template <typename Edge>
bool is_feature_edge(const Edge& e, const std::vector<std::size_t>& pierced)
{
  return is_feature_edge(e.face[0], e.face[1], pierced);
}

// Feature edge flags by edge number, the number of feature edges incident to
// each vertex, and the number of feature edges.
template <typename TriangleMesh, typename GeomTraits>
std::size_t mark_feature_edges(const Mesh_arrays<TriangleMesh, GeomTraits>& a,
                               const std::vector<std::size_t>& pierced,
                               std::vector<char>& edge_is_feature,
                               std::vector<std::size_t>& vertex_feature_degree)
{
  edge_is_feature.assign(a.edge_table.size(), 0);
  vertex_feature_degree.assign(a.vertices.size(), 0);
  std::size_t count = 0;
  for(std::size_t e = 0; e < a.edge_table.size(); ++e) {
    const auto& edge = a.edge_table[e];
    if(!is_feature_edge(edge, pierced))
      continue;
    edge_is_feature[e] = 1;
    ++vertex_feature_degree[edge.vertex[0]];
    ++vertex_feature_degree[edge.vertex[1]];
    ++count;
  }
  return count;
}

// Paper, Section 4: a feature vertex has more than two incident feature edges.
inline bool is_feature_vertex(std::size_t feature_degree) { return feature_degree > 2; }

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLASSIFY_FACES_H
