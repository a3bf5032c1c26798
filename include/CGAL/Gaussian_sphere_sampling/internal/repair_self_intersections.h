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
// Stage 6 of an iteration: the self-intersection test of the contracted mesh.
// Only its live faces are tested (the output of the iteration, so the cost
// follows the output's size), and a pair of faces that the contraction left
// untouched is no defect of the contraction: the input intersected there
// already.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_REPAIR_SELF_INTERSECTIONS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_REPAIR_SELF_INTERSECTIONS_H

#include <CGAL/Gaussian_sphere_sampling/internal/Collapse_engine.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// The vertices of the faces that intersect, where at least one of the two
// faces was changed by a collapse.
template <typename ConcurrencyTag, typename Point>
std::vector<Index> vertices_of_new_intersections(const Collapse_engine<Point>& engine)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  const Working_mesh<Point>& w = const_cast<Collapse_engine<Point>&>(engine).mesh();
  Mesh sm;
  std::vector<typename Mesh::Vertex_index> vertex_of(w.number_of_vertices());
  std::vector<Index> working_vertex, working_face;
  for(Index v = 0; v < w.number_of_vertices(); ++v)
    if(w.vertex_corner[v] != nil) {
      vertex_of[v] = sm.add_vertex(w.point[v]);
      working_vertex.push_back(v);
    }
  for(Index f = 0; f < w.number_of_faces(); ++f)
    if(!w.face_removed[f]) {
      const auto added = sm.add_face(vertex_of[w.corner_vertex[3 * f]], vertex_of[w.corner_vertex[3 * f + 1]],
                                     vertex_of[w.corner_vertex[3 * f + 2]]);
      CGAL_assertion(added != Mesh::null_face());
      CGAL_USE(added);
      working_face.push_back(f);
    }
  std::vector<std::pair<typename Mesh::Face_index, typename Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections<ConcurrencyTag>(sm, std::back_inserter(pairs));
  std::vector<Index> result;
  for(const auto& p : pairs) {
    const Index f = working_face[p.first.idx()], g = working_face[p.second.idx()];
    if(!engine.changed(f) && !engine.changed(g))
      continue;
    for(Index k = 0; k < 3; ++k) {
      result.push_back(w.corner_vertex[3 * f + k]);
      result.push_back(w.corner_vertex[3 * g + k]);
    }
  }
  return result;
}

// Marks as anchors every vertex of the cells of `corners` (the vertices that
// were collapsed into them, directly or not). Returns how many were added.
inline std::size_t keep_cells(const std::vector<Index>& collapsed_into, const std::vector<Index>& corners,
                              std::vector<char>& is_anchor)
{
  std::vector<char> corner(is_anchor.size(), 0);
  for(Index v : corners)
    corner[v] = 1;
  std::size_t added = 0;
  for(Index v = 0; v < is_anchor.size(); ++v) {
    Index r = v;
    while(collapsed_into[r] != nil)
      r = collapsed_into[r];
    if(corner[r] && !is_anchor[v]) {
      is_anchor[v] = 1;
      ++added;
    }
  }
  return added;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_REPAIR_SELF_INTERSECTIONS_H
