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
// Stage 4 of the approximation: removal of the noise configurations of the
// paper's Figure 7 from the feature graph, before feature vertices are wired.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLEAN_FEATURE_GRAPH_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLEAN_FEATURE_GRAPH_H

#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>

#include <CGAL/number_utils.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// How many edges each rule of Figure 7 removed, for tests and statistics.
struct Cleanup_statistics
{
  std::size_t dangling_edges = 0;  // case (c): a feature vertex with one feature edge
  std::size_t loop_edges = 0;      // case (a): a partition boundary with at most one feature vertex
  std::size_t digon_edges = 0;     // case (b): a partition boundary with two feature vertices
};

// Case (c): a vertex with a single feature edge ends a dangling path (it does
// not occur in a manifold's raw feature graph, only after other removals);
// the path is removed edge by edge until a vertex with more edges is reached.
template <typename Mesh>
std::size_t remove_dangling_feature_edges(Feature_graph<Mesh>& g)
{
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  const Mesh& m = *g.mesh;
  std::size_t removed = 0;
  std::vector<Vertex> stack;
  for(Vertex v : vertices(m))
    if(g.degree(v) == 1)
      stack.push_back(v);
  while(!stack.empty()) {
    const Vertex v = stack.back();
    stack.pop_back();
    if(g.degree(v) != 1)
      continue;
    for(Halfedge h : halfedges_around_target(v, m))
      if(g.feature(h)) {
        if(m.is_border(m.edge(h)))
          break;  // the mesh boundary is always kept (it is closed, so never dangling)
        g.set_feature(m.edge(h), false);
        ++removed;
        if(g.degree(m.source(h)) == 1)
          stack.push_back(m.source(h));
        break;
      }
  }
  return removed;
}

template <typename Mesh, typename Halfedges>
double length_of(const Mesh& m, const Halfedges& path)
{
  double l = 0;
  for(auto h : path)
    l += CGAL::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h)))));
  return l;
}

// Cases (a) and (b), then (c) again, until nothing changes. A boundary cycle
// of a partition with no or one feature vertex is removed whole (a): the
// partition is noise and merges with its neighbour. With two feature vertices
// (b), the cycle is two paths between them; the shorter is removed. Cycles
// that run along the mesh boundary are never touched: holes are kept, and
// handled by promoting vertices (select_anchors.h). Case (d), a feature vertex
// left with two feature edges, needs no work here: feature vertices are those
// with more than two feature edges, counted after the cleanup.
template <typename Mesh>
Cleanup_statistics clean_feature_graph(Feature_graph<Mesh>& g)
{
  typedef typename Mesh::Halfedge_index Halfedge;
  const Mesh& m = *g.mesh;
  Cleanup_statistics stats;
  stats.dangling_edges += remove_dangling_feature_edges(g);
  for(;;) {
    bool changed = false;
    // A removal changes the cycles next to it: each round removes only from
    // cycles none of whose edges was touched earlier in the round.
    std::vector<char> touched(m.number_of_edges(), 0);
    for(const std::vector<Halfedge>& cycle : partition_boundary_cycles(g)) {
      bool skip = false;
      for(Halfedge h : cycle)
        skip = skip || touched[m.edge(h).idx()] || m.is_border(m.edge(h)) || !g.feature(h);
      if(skip)
        continue;
      std::vector<std::size_t> corners;  // positions of the feature vertices on the cycle
      for(std::size_t i = 0; i < cycle.size() && corners.size() < 3; ++i)
        if(g.degree(m.target(cycle[i])) > 2)
          corners.push_back(i);
      std::vector<Halfedge> removed_path;
      if(corners.size() <= 1) {
        removed_path = cycle;
        stats.loop_edges += cycle.size();
      } else if(corners.size() == 2) {
        std::vector<Halfedge> first, second;
        for(std::size_t i = 0; i < cycle.size(); ++i) {
          const std::size_t k = (corners[0] + 1 + i) % cycle.size();
          (i < corners[1] - corners[0] ? first : second).push_back(cycle[k]);
        }
        removed_path = length_of(m, first) <= length_of(m, second) ? first : second;
        stats.digon_edges += removed_path.size();
      } else {
        continue;
      }
      for(Halfedge h : cycle)
        touched[m.edge(h).idx()] = 1;
      for(Halfedge h : removed_path)
        g.set_feature(m.edge(h), false);
      changed = true;
    }
    stats.dangling_edges += remove_dangling_feature_edges(g);
    if(!changed)
      return stats;
  }
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLEAN_FEATURE_GRAPH_H
