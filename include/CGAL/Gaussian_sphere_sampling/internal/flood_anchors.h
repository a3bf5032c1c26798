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
// Stage 4 of an iteration: every vertex is given to an anchor by flooding from
// the anchors, as VSA's discrete meshing does (a pseudo-CDT): vertices on
// feature edges are reached only along feature edges, so that a partition
// boundary path between two anchors goes to them alone and contracts into the
// wire joining them; the partitions' interiors are reached from anywhere.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FLOOD_ANCHORS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FLOOD_ANCHORS_H

#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/clean_feature_graph.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

struct Flood
{
  std::vector<double> distance;  // along the flood tree, to the vertex's anchor
  std::vector<Index> parent;     // nil for anchors
  std::vector<Index> order;      // every vertex, farthest first: a vertex after the subtree that hangs from it
  std::size_t unreached = 0;     // anchors added where the flooding did not reach
};

// Multi-source Dijkstra from the anchors, on a binary heap. A part that no
// anchor reaches (a closed component whose partitions all merged away) gets one
// of its vertices as anchor, which `is_anchor` receives.
template <typename Point>
Flood flood_from_anchors(const Feature_graph<Point>& g, std::vector<char>& is_anchor)
{
  const Working_mesh<Point>& m = g.mesh;
  const std::size_t n = m.number_of_vertices();
  Flood flood;
  flood.distance.assign(n, std::numeric_limits<double>::infinity());
  flood.parent.assign(n, nil);
  flood.order.reserve(n);
  typedef std::pair<double, Index> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<char> done(n, 0);
  auto seed = [&](Index a) {
    flood.distance[a] = 0;
    queue.emplace(0.0, a);
  };
  for(Index v = 0; v < n; ++v)
    if(is_anchor[v] && m.vertex_corner[v] != nil)
      seed(v);
  Index next_unreached = 0;
  for(;;) {
    while(!queue.empty()) {
      const Entry top = queue.top();
      queue.pop();
      const Index x = top.second;
      if(done[x])
        continue;
      done[x] = 1;
      flood.order.push_back(x);
      m.for_each_neighbor(x, [&](Index y, Index c) {
        if(done[y] || is_anchor[y] || (!g.feature(c) && g.degree[y] > 0))
          return;
        const double d = flood.distance[x] + edge_length(m, c);
        if(d < flood.distance[y]) {
          flood.distance[y] = d;
          flood.parent[y] = x;
          queue.emplace(d, y);
        }
      });
    }
    while(next_unreached < n && (done[next_unreached] || m.vertex_corner[next_unreached] == nil))
      ++next_unreached;
    if(next_unreached == n)
      break;
    is_anchor[next_unreached] = 1;
    ++flood.unreached;
    seed(next_unreached);
  }
  // Pop order is by increasing distance, a parent before its children.
  // Grouped by anchor (a counting sort, stable) and reversed, it is the
  // contraction's order with no sort: farthest first within each cell, and one
  // cell after the other, so that the collapses of a cell touch memory that is
  // close together.
  std::vector<Index> root(n, nil), start(n + 1, 0);
  for(Index x : flood.order) {
    root[x] = flood.parent[x] == nil ? x : root[flood.parent[x]];
    ++start[root[x] + 1];
  }
  for(std::size_t i = 0; i < n; ++i)
    start[i + 1] += start[i];
  std::vector<Index> grouped(flood.order.size());
  for(auto it = flood.order.rbegin(); it != flood.order.rend(); ++it)
    grouped[start[root[*it]]++] = *it;
  flood.order.swap(grouped);
  return flood;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FLOOD_ANCHORS_H
