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

#include <CGAL/assertions.h>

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

// The flooding's vertices by number into blocks of this many, each flooded
// from its seeds alone while its vertices are in the cache
// (flooding::flood_by_blocks()), on meshes of more than 16 blocks: in fewer,
// the one heap's reads stay in the cache too. On the 1.2 million faces of the
// subdivided bunny at level 3, the first iteration's flooding took 0.34 s on
// one heap and 0.25 s by blocks of 1024, 4096 or 16384 (the whole call 3.40
// -> 3.25 s, medians of 3, the programs in turn, the same output).
constexpr Index default_flood_block = 4096;

namespace flooding {

struct Node
{
  double distance;
  Index parent;
  Index first;  // the vertex's neighbours are reachable[first] on, up to a nil
};

// The moves of the flooding: x may reach y across corner c unless y is an
// anchor or lies on feature edges and c is no feature edge. Each corner is
// the edge to the next vertex of its face; a border edge has no corner the
// other way, so it also counts from its target. They are listed once, in one
// array by vertex (compressed sparse rows, built in passes over the corners
// in their order), instead of a rotation around each vertex through faces
// scattered in memory; each vertex's list ends with a nil, so that a vertex
// needs no second node to find its end. `node` receives every vertex at an
// infinite distance, no parent, and the start of its list.
template <typename Point>
std::vector<Index> moves(const Feature_graph<Point>& g, const std::vector<char>& is_anchor, std::vector<Node>& node)
{
  const Working_mesh<Point>& m = g.mesh;
  const std::size_t n = m.number_of_vertices();
  node.assign(n + 1, Node{std::numeric_limits<double>::infinity(), nil, 0});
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
  for_each_move([&](Index x, Index) { ++node[x + 1].first; });
  for(std::size_t v = 0; v < n; ++v)
    node[v + 1].first += node[v].first + 1;
  std::vector<Index> reachable(node[n].first, nil);
  std::vector<Index> end(n);
  for(std::size_t v = 0; v < n; ++v)
    end[v] = node[v].first;
  for_each_move([&](Index x, Index y) { reachable[end[x]++] = y; });
  return reachable;
}

// The length of the move from x to y, computed as every flooding computes it
// (the two floodings below must agree to the last bit).
template <typename Point>
double length(const Working_mesh<Point>& m, Index x, Index y)
{
  return CGAL::sqrt(CGAL::to_double(CGAL::squared_distance(m.point[x], m.point[y])));
}

// The heap's top, popped: its vertex, its distance and its list of moves,
// whose nodes and points are fetched ahead, as are the next top's list and
// point, so that their misses overlap. Each heap entry carries its vertex's
// `first`: what a pop reads then is the heap's top, its list and its point
// (the node of the vertex popped and its list were the one heap's slowest
// reads: a third of its time on the subdivided bunny).
struct Pop
{
  Index vertex;
  double distance;
  const Index *first, *last;
};

template <typename Point>
Pop pop(Vertex_heap<Numbered_ties>& queue, const std::vector<Index>& reachable, const std::vector<Node>& node,
        const Working_mesh<Point>& m)
{
  Pop p{queue.top(), queue.top_cost(), reachable.data() + queue.top_payload(), nullptr};
  queue.remove(p.vertex);
  if(!queue.empty()) {
    prefetch(reachable.data() + queue.top_payload());
    prefetch(&m.point[queue.top()]);
  }
  for(p.last = p.first; *p.last != nil; ++p.last) {
    prefetch(&node[*p.last]);
    prefetch(&m.point[*p.last]);
  }
  return p;
}

// The first vertex from `from` on that the flood has not reached and that is
// on a live face: the next part's anchor, the same in both floodings.
template <typename Point>
Index next_unreached(const Working_mesh<Point>& m, const std::vector<Node>& node, Index from)
{
  const std::size_t n = m.number_of_vertices();
  while(from < n && (node[from].distance < std::numeric_limits<double>::infinity() || m.vertex_corner[from] == nil))
    ++from;
  return from;
}

// Multi-source Dijkstra from the anchors on one binary heap (Vertex_heap.h)
// over the whole mesh; `order` receives the vertices in the order of their
// pops. A part that no anchor reaches (a closed component whose partitions
// all merged away) gets the lowest of its vertices as anchor.
//
// Its time is the cache misses, not the heap, as the pops jump around the
// mesh (pop() fetches ahead). Neither a done flag nor an anchor flag is
// needed: a vertex already popped, or an anchor, has a distance no
// relaxation can lower (the pops come by increasing distance and lengths are
// nonnegative). The pop order is that of a heap of (distance, vertex) pairs
// whatever the order of the relaxations, hence the same flood as a rotation
// around each vertex. Each vertex is in the heap at most once, its distance
// lowered in place: a queue of (distance, vertex) pairs pushed at each
// relaxation held about three entries per vertex, the largest allocation of
// the iteration on 4.8 million faces. Ties go to the lower number, as they
// did in that queue.
template <typename Point>
void flood_with_one_heap(const Working_mesh<Point>& m, const std::vector<Index>& reachable, std::vector<Node>& node,
                         std::vector<char>& is_anchor, std::vector<Index>& order, std::size_t& unreached)
{
  const std::size_t n = m.number_of_vertices();
  order.reserve(n);
  Vertex_heap<Numbered_ties> queue(n);
  auto seed = [&](Index a) {
    node[a].distance = 0;
    queue.set(a, 0.0, node[a].first);
  };
  for(Index v = 0; v < n; ++v)
    if(is_anchor[v] && m.vertex_corner[v] != nil)
      seed(v);
  for(Index unreached_vertex = 0;;) {
    while(!queue.empty()) {
      const Pop p = pop(queue, reachable, node, m);
      const Index x = p.vertex;
      const double dx = p.distance;
      order.push_back(x);
      for(const Index* y = p.first; y != p.last; ++y) {
        const double d = dx + length(m, x, *y);
        if(d < node[*y].distance) {
          node[*y].distance = d;
          node[*y].parent = x;
          queue.set(*y, d, node[*y].first);
        }
      }
    }
    // With the queue empty, the vertices reached are those at a finite distance.
    unreached_vertex = next_unreached(m, node, unreached_vertex);
    if(unreached_vertex == n)
      break;
    is_anchor[unreached_vertex] = 1;
    ++unreached;
    seed(unreached_vertex);
  }
}

// The contraction's order from the one heap's pop order `order`, by
// increasing distance, a parent before its children: grouped by anchor (a
// counting sort, stable) and reversed, farthest first within each cell, and
// one cell after the other, so that the collapses of a cell touch memory that
// is close together; no sort.
inline void group_pops_by_cells(const std::vector<Node>& node, std::vector<Index>& order)
{
  const std::size_t n = node.size() - 1;
  std::vector<Index> root(n, nil), start(n + 1, 0);
  for(Index x : order) {
    root[x] = node[x].parent == nil ? x : root[node[x].parent];
    ++start[root[x] + 1];
  }
  for(std::size_t i = 0; i < n; ++i)
    start[i + 1] += start[i];
  std::vector<Index> grouped(order.size());
  for(auto it = order.rbegin(); it != order.rend(); ++it)
    grouped[start[root[*it]]++] = *it;
  order.swap(grouped);
}

// The same order for a flood whose pops would have come in the order of
// (distance, vertex) pairs (flood_by_blocks()), from its distances and
// parents alone: within each cell, by decreasing (distance, vertex).
inline void order_by_cells(const std::vector<Node>& node, std::vector<Index>& order)
{
  const std::size_t n = node.size() - 1;
  const double infinity = std::numeric_limits<double>::infinity();
  // The anchor at the root of each vertex's tree, along the parents (whose
  // distances are less), each vertex's once.
  std::vector<Index> root(n, nil), path;
  for(Index x = 0; x < n; ++x) {
    if(!(node[x].distance < infinity) || root[x] != nil)
      continue;
    Index v = x;
    for(; root[v] == nil && node[v].parent != nil; v = node[v].parent)
      path.push_back(v);
    const Index r = root[v] != nil ? root[v] : v;
    root[v] = r;
    for(Index u : path)
      root[u] = r;
    path.clear();
  }
  std::vector<Index> start(n + 1, 0);
  for(Index x = 0; x < n; ++x)
    if(root[x] != nil)
      ++start[root[x] + 1];
  for(std::size_t i = 0; i < n; ++i)
    start[i + 1] += start[i];
  order.resize(start[n]);
  for(Index x = 0; x < n; ++x)
    if(root[x] != nil)
      order[start[root[x]]++] = x;
  // Each cell farthest first: sorts of a cell each, not of the mesh.
  auto farther = [&](Index a, Index b) {
    return node[a].distance > node[b].distance || (node[a].distance == node[b].distance && a > b);
  };
  for(std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while(j < order.size() && root[order[j]] == root[order[i]])
      ++j;
    std::sort(order.begin() + i, order.begin() + j, farther);
    i = j;
  }
}

// The same flood as flood_with_one_heap(), computed block by block: the
// vertices, numbered along a Morton curve (sort_spatially(); the compactions
// keep their order), are cut into blocks of `block` consecutive numbers, near
// each other on the surface, and each block is flooded on a heap of its own
// from the vertices whose distance was lowered since (at first its anchors)
// until its heap is empty; a move into another block lowers the distance
// there and makes the vertex one of that block's seeds. The block with the
// least seed distance goes next. The one heap jumped around the whole mesh at
// every pop; here the pops stay in a block, whose nodes and points are in the
// cache (on the subdivided bunny at level 3, 1.07 pops a vertex: the
// vertices near a block's border that another block reaches later by a
// shorter path are popped again).
//
// The distances are the least fixed point of the relaxations, the one heap's
// to the last bit: each is the least, over the paths from an anchor, of the
// lengths added in the path's order, whatever the order of the relaxations.
// Where every move lengthens the distance it starts from (d(x) + |xy| > d(x)
// in floating point), the one heap pops in the order of (distance, vertex)
// pairs, so the parent it gives y is the first popped of the vertices whose
// move gives y its distance: the one of least (distance, vertex). Each of
// them relaxes y again at its last pop, at its final distance, and takes the
// parent's place if it comes before it, hence the same parent here
// (order_by_cells() then makes the same order).
//
// Returns false, leaving the flood to flood_with_one_heap(), where a move does
// not lengthen its distance (points that coincide, or a length lost in the
// rounding) or where a part unreached from the anchors lowers the distance of
// a vertex reached before it (a feature cycle without anchors): there the one
// heap's order and parents depend on its history.
template <typename Point>
bool flood_by_blocks(const Working_mesh<Point>& m, const std::vector<Index>& reachable, std::vector<Node>& node,
                     std::vector<char>& is_anchor, std::size_t& unreached, Index block)
{
  const std::size_t n = m.number_of_vertices();
  const double infinity = std::numeric_limits<double>::infinity();
  CGAL_precondition(block > 0 && (block & (block - 1)) == 0);
  int shift = 0;  // a vertex's block is its number shifted right: no division in the relaxations
  while((Index(1) << shift) < block)
    ++shift;
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::vector<Index>> seeds(blocks);
  std::vector<double> least_seed(blocks, infinity);
  typedef std::pair<double, Index> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> next_block;
  auto add_seed = [&](Index v, double d) {
    const Index b = v >> shift;
    seeds[b].push_back(v);
    if(d < least_seed[b]) {
      least_seed[b] = d;
      next_block.push(Entry(d, b));
    }
  };
  // The part in which a vertex was reached last: 0 from the anchors, k from
  // the k-th vertex unreached from them (only made when there is one).
  std::vector<Index> part;
  Index current_part = 0;
  bool exact = true;
  Vertex_heap<Numbered_ties> queue(n);
  auto flood = [&]() {
    while(!next_block.empty() && exact) {
      const Entry e = next_block.top();
      next_block.pop();
      const Index b = e.second;
      if(e.first != least_seed[b] || seeds[b].empty())
        continue;  // an entry superseded by a lower one
      least_seed[b] = infinity;
      for(Index v : seeds[b])
        queue.set(v, node[v].distance, node[v].first);
      seeds[b].clear();
      while(!queue.empty()) {
        const Pop p = pop(queue, reachable, node, m);
        const Index x = p.vertex;
        const double dx = p.distance;
        for(const Index* y = p.first; y != p.last; ++y) {
          const double d = dx + length(m, x, *y);
          Node& ny = node[*y];
          if(!(d > dx))
            exact = false;
          if(d > ny.distance)
            continue;
          if(d == ny.distance) {  // a tie: x takes the parent's place if it comes first
            const Index parent = ny.parent;
            if(parent != nil && (current_part == 0 || part[*y] == current_part) &&
               (dx < node[parent].distance || (dx == node[parent].distance && x < parent)))
              ny.parent = x;
            continue;
          }
          if(current_part > 0) {
            if(ny.distance < infinity && part[*y] != current_part)
              exact = false;
            part[*y] = current_part;
          }
          ny.distance = d;
          ny.parent = x;
          if(*y >> shift == b)
            queue.set(*y, d, ny.first);
          else
            add_seed(*y, d);
        }
      }
    }
  };
  for(Index v = 0; v < n; ++v)
    if(is_anchor[v] && m.vertex_corner[v] != nil) {
      node[v].distance = 0;
      add_seed(v, 0);
    }
  flood();
  std::vector<Index> added;  // the anchors added, taken back if inexact
  for(Index unreached_vertex = 0; exact;) {
    unreached_vertex = next_unreached(m, node, unreached_vertex);
    if(unreached_vertex == n)
      break;
    if(part.empty())
      part.assign(n, 0);
    part[unreached_vertex] = ++current_part;
    is_anchor[unreached_vertex] = 1;
    added.push_back(unreached_vertex);
    node[unreached_vertex].distance = 0;
    add_seed(unreached_vertex, 0);
    flood();
  }
  if(exact) {
    unreached = added.size();
    return true;
  }
  for(Index a : added)
    is_anchor[a] = 0;
  for(std::size_t v = 0; v < n; ++v) {
    node[v].distance = infinity;
    node[v].parent = nil;
  }
  return false;
}

} // namespace flooding

// Every vertex is given to an anchor: the distance to it along the flood
// tree, its parent in the tree, and the contraction's order, a vertex after
// the subtree that hangs from it (flood_by_blocks(), or on a mesh of 16
// blocks or fewer, or one where it cannot tell, flood_with_one_heap()). A
// part that no anchor reaches (a closed component whose partitions all
// merged away) gets the lowest of its vertices as anchor, which `is_anchor`
// receives.
template <typename Point>
Flood flood_from_anchors(const Feature_graph<Point>& g, std::vector<char>& is_anchor,
                         Index block = default_flood_block)
{
  using namespace flooding;
  const Working_mesh<Point>& m = g.mesh;
  const std::size_t n = m.number_of_vertices();
  std::vector<Node> node;
  std::vector<Index> reachable = moves(g, is_anchor, node);
  Flood flood;
  const bool by_blocks = n / 16 > block && flood_by_blocks(m, reachable, node, is_anchor, flood.unreached, block);
  if(!by_blocks)
    flood_with_one_heap(m, reachable, node, is_anchor, flood.order, flood.unreached);
  reachable = std::vector<Index>();  // freed before the arrays below
  if(by_blocks)
    order_by_cells(node, flood.order);
  else
    group_pops_by_cells(node, flood.order);
  flood.distance.resize(n);
  flood.parent.resize(n);
  for(Index v = 0; v < n; ++v) {
    flood.distance[v] = node[v].distance;
    flood.parent[v] = node[v].parent;
  }
  return flood;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FLOOD_ANCHORS_H
