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
#include <CGAL/Gaussian_sphere_sampling/internal/Vertex_heap.h>
#include <CGAL/Gaussian_sphere_sampling/internal/clean_feature_graph.h>

#include <algorithm>
#include <cstddef>
#include <limits>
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

// Multi-source Dijkstra from the anchors, on a binary heap (Vertex_heap.h). A part that no
// anchor reaches (a closed component whose partitions all merged away) gets one
// of its vertices as anchor, which `is_anchor` receives.
//
// The flood jumps around the mesh, so its time is the cache misses, not the
// heap. Hence the neighbours that a vertex may reach are listed once, in one
// array by vertex (compressed sparse rows, built in passes over the corners in
// their order), instead of a rotation around each popped vertex through faces
// scattered in memory; what the flood reads of a vertex is one 16-byte node;
// and the neighbours of a vertex are prefetched before any is read, so that
// their misses overlap. Neither a done flag nor an anchor flag is needed: a
// vertex already popped, or an anchor, has a distance no relaxation can lower
// (the pops come by increasing distance and lengths are nonnegative). The pop
// order is that of a heap of (distance, vertex) pairs whatever the order of
// the relaxations, hence the same flood as a rotation around each vertex.
template <typename Point>
Flood flood_from_anchors(const Feature_graph<Point>& g, std::vector<char>& is_anchor)
{
  const Working_mesh<Point>& m = g.mesh;
  const std::size_t n = m.number_of_vertices();
  struct Node
  {
    double distance;
    Index parent;
    Index first;  // the vertex's neighbours are reachable[first] on, up to a nil
  };
  std::vector<Node> node(n + 1, Node{std::numeric_limits<double>::infinity(), nil, 0});
  std::vector<Index> reachable;
  {
    // x may reach y across corner c unless y is an anchor or lies on feature
    // edges and c is no feature edge. Each corner is the edge to the next
    // vertex of its face; a border edge has no corner the other way, so it
    // also counts from its target.
    auto for_each_move = [&](auto&& f) {
      auto move = [&](Index x, Index y, Index c) {
        if(!is_anchor[y] && (m.feature[c] || g.degree[y] == 0))
          f(x, y);
      };
      for(Index c = 0; c < m.corner_vertex.size(); ++c) {
        if(m.face_removed[face_of(c)])
          continue;
        move(m.vertex(c), m.target(c), c);
        if(m.opposite[c] == nil)
          move(m.target(c), m.vertex(c), c);
      }
    };
    // Each vertex's list ends with a nil, so that the pops need no second
    // node to find its end.
    for_each_move([&](Index x, Index) { ++node[x + 1].first; });
    for(std::size_t v = 0; v < n; ++v)
      node[v + 1].first += node[v].first + 1;
    reachable.assign(node[n].first, nil);
    std::vector<Index> end(n);
    for(std::size_t v = 0; v < n; ++v)
      end[v] = node[v].first;
    for_each_move([&](Index x, Index y) { reachable[end[x]++] = y; });
  }
  Flood flood;
  flood.order.reserve(n);
  // Each vertex at most once, its distance lowered in place: a queue of
  // (distance, vertex) pairs pushed at each relaxation held about three
  // entries per vertex, the largest allocation of the iteration on 4.8
  // million faces. Ties go to the lower number, as they did in that queue.
  // Each entry carries its vertex's `first`: what a pop reads then is the
  // heap's top, its list and its point, and the next top's list and point
  // are fetched ahead while the neighbours are relaxed (the node of the
  // vertex popped and its list were the flooding's slowest reads: a third
  // of its time on the subdivided bunny).
  Vertex_heap<Numbered_ties> queue(n);
  auto seed = [&](Index a) {
    node[a].distance = 0;
    queue.set(a, 0.0, node[a].first);
  };
  for(Index v = 0; v < n; ++v)
    if(is_anchor[v] && m.vertex_corner[v] != nil)
      seed(v);
  Index next_unreached = 0;
  for(;;) {
    while(!queue.empty()) {
      const Index x = queue.top();
      const Index* first = reachable.data() + queue.top_payload();
      const double dx = queue.top_cost();
      queue.remove(x);
      if(!queue.empty()) {
        prefetch(reachable.data() + queue.top_payload());
        prefetch(&m.point[queue.top()]);
      }
      flood.order.push_back(x);
      const Index* last = first;
      for(; *last != nil; ++last) {
        prefetch(&node[*last]);
        prefetch(&m.point[*last]);
      }
      const Point& px = m.point[x];
      for(const Index* y = first; y != last; ++y) {
        const double d = dx + CGAL::sqrt(CGAL::to_double(CGAL::squared_distance(px, m.point[*y])));
        if(d < node[*y].distance) {
          node[*y].distance = d;
          node[*y].parent = x;
          queue.set(*y, d, node[*y].first);
        }
      }
    }
    // With the queue empty, the vertices reached are those at a finite distance.
    while(next_unreached < n &&
          (node[next_unreached].distance < std::numeric_limits<double>::infinity() ||
           m.vertex_corner[next_unreached] == nil))
      ++next_unreached;
    if(next_unreached == n)
      break;
    is_anchor[next_unreached] = 1;
    ++flood.unreached;
    seed(next_unreached);
  }
  reachable = std::vector<Index>();  // freed before the copies below
  flood.distance.resize(n);
  flood.parent.resize(n);
  for(Index v = 0; v < n; ++v) {
    flood.distance[v] = node[v].distance;
    flood.parent[v] = node[v].parent;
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
