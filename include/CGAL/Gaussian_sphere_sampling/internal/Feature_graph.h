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
// The feature edges of the working mesh and the boundary cycles of its
// partitions (paper, Section 6: "the orientation of the partition boundaries is
// given by the half-edges of the feature edges"). The flags live in the working
// mesh, one per corner; this header keeps the number of feature edges at each
// vertex consistent with them.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FEATURE_GRAPH_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FEATURE_GRAPH_H

#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/classify_faces.h>

#include <boost/range/irange.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

template <typename Point>
struct Feature_graph
{
  Working_mesh<Point>& mesh;
  std::vector<Index> degree;  // feature edges at each vertex

  explicit Feature_graph(Working_mesh<Point>& m) : mesh(m), degree(m.number_of_vertices(), 0)
  {
    for(Index c = 0; c < m.corner_vertex.size(); ++c)
      if(m.feature[c] && (m.opposite[c] == nil || c < m.opposite[c])) {
        ++degree[m.vertex(c)];
        ++degree[m.target(c)];
      }
  }

  bool feature(Index c) const { return mesh.feature[c] != 0; }
  bool is_feature_vertex(Index v) const { return internal::is_feature_vertex(degree[v]); }

  // Unmarks the edge of corner c (both of its halfedges).
  void remove(Index c)
  {
    CGAL_assertion(feature(c));
    mesh.feature[c] = 0;
    if(mesh.opposite[c] != nil)
      mesh.feature[mesh.opposite[c]] = 0;
    --degree[mesh.vertex(c)];
    --degree[mesh.target(c)];
  }

  // The corner that follows c on the boundary of c's partition: turning around
  // target(c) through the partition's faces to the next feature edge. c must be
  // a corner of a feature edge; a non-feature edge is never on the mesh
  // boundary, so the turn always finds a face.
  Index next_on_boundary(Index c) const
  {
    Index g = next_corner(c);
    while(!feature(g)) {
      CGAL_assertion(mesh.opposite[g] != nil);
      g = next_corner(mesh.opposite[g]);
    }
    return g;
  }

  // Calls f(cycle) for the boundary cycle of each partition through a corner of
  // `starts` that is not yet visited, the cycle being its corners in order
  // (counterclockwise around the partition). A corner is visited when
  // visited[c] == stamp, so that rounds reuse the array with a new stamp
  // instead of clearing it. f may remove feature edges (clean_feature_graph.h):
  // the cycles walked after are those of the graph as it is then, and one of
  // them may go through corners of a cycle walked before, whose partition it
  // was merged with.
  template <typename Starts, typename Visited, typename F>
  void for_each_boundary_cycle(const Starts& starts, Visited& visited, typename Visited::value_type stamp,
                               const F& f) const
  {
    std::vector<Index> cycle;
    for(Index s : starts) {
      if(visited[s] == stamp || !feature(s) || mesh.face_removed[face_of(s)])
        continue;
      cycle.clear();
      Index c = s;
      do {
        // next_on_boundary() permutes the feature corners: the walk comes back to s
        CGAL_assertion(cycle.size() < mesh.corner_vertex.size());
        visited[c] = stamp;
        cycle.push_back(c);
        c = next_on_boundary(c);
      } while(c != s);
      f(cycle);
    }
  }

  // Calls f(c) for each corner c of a feature edge at v, outgoing (c) or
  // incoming (the edge of c ends at v).
  template <typename F>
  void for_each_feature_corner_at(Index v, const F& f) const
  {
    mesh.for_each_corner_around(v, [&](Index c) {
      if(feature(c))
        f(c);
      const Index p = prev_corner(c);
      if(feature(p) && mesh.opposite[p] == nil)
        f(p);  // a border edge ending at v: no face on its other side shows it as outgoing
    });
  }
};

// All corners, the start set that visits every boundary cycle (the corners
// of removed faces are skipped by for_each_boundary_cycle()): a range of
// numbers rather than an array of them, 4 bytes a corner less at the peak
// of an iteration.
template <typename Point>
boost::integer_range<Index> all_corners(const Working_mesh<Point>& m)
{
  return boost::irange(Index(0), Index(m.corner_vertex.size()));
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FEATURE_GRAPH_H
