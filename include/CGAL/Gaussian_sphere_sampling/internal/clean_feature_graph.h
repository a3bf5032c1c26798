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
// Stage 2 of an iteration: removal of the noise configurations of the paper's
// Figure 7 from the feature graph, before feature vertices are wired.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLEAN_FEATURE_GRAPH_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLEAN_FEATURE_GRAPH_H

#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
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
  std::size_t rounds = 0;
};

template <typename Point>
double edge_length(const Working_mesh<Point>& m, Index c)
{
  return CGAL::sqrt(CGAL::to_double(CGAL::squared_distance(m.point[m.vertex(c)], m.point[m.target(c)])));
}

// Case (c): a vertex with a single feature edge ends a dangling path (it does
// not occur in a manifold's raw feature graph, only after other removals); the
// path is removed edge by edge until a vertex with more edges is reached.
// `candidates` are the vertices to look at; `changed` receives the vertices
// whose feature edges changed.
template <typename Point>
std::size_t remove_dangling_feature_edges(Feature_graph<Point>& g, std::vector<Index> candidates,
                                          std::vector<Index>& changed)
{
  const Working_mesh<Point>& m = g.mesh;
  std::size_t removed = 0;
  while(!candidates.empty()) {
    const Index v = candidates.back();
    candidates.pop_back();
    if(g.degree[v] != 1)
      continue;
    Index edge = nil;
    g.for_each_feature_corner_at(v, [&](Index c) { edge = c; });
    if(m.opposite[edge] == nil)
      continue;  // the mesh boundary is always kept (it is closed, so never dangling)
    const Index other = m.vertex(edge) == v ? m.target(edge) : m.vertex(edge);
    g.remove(edge);
    ++removed;
    changed.push_back(v);
    changed.push_back(other);
    candidates.push_back(other);
  }
  return removed;
}

// Cases (a) and (b), then (c) again, until nothing changes. A boundary cycle
// of a partition with no or one feature vertex is removed whole (a): the
// partition is noise and merges with its neighbour. With two feature vertices
// (b), the cycle is two paths between them; the shorter is removed. Cycles
// that run along the mesh boundary are never touched: holes are kept, and
// handled by promoting vertices (select_anchors.h). Case (d), a feature vertex
// left with two feature edges, needs no work here: feature vertices are those
// with more than two feature edges, counted after the cleanup.
//
// The first round visits every cycle; each later round only the cycles
// through a vertex whose feature edges changed, so that the work after the
// first round is proportional to what changed.
template <typename Point>
Cleanup_statistics clean_feature_graph(Feature_graph<Point>& g)
{
  const Working_mesh<Point>& m = g.mesh;
  Cleanup_statistics stats;
  std::vector<Index> changed;
  {
    std::vector<Index> ones;
    for(Index v = 0; v < g.degree.size(); ++v)
      if(g.degree[v] == 1)
        ones.push_back(v);
    stats.dangling_edges += remove_dangling_feature_edges(g, std::move(ones), changed);
  }
  // By corner, the round that visited or touched it: in huge pages (two
  // arrays of 14 MB on the subdivided bunny, fresh in each call).
  Large_array<Index> visited(m.corner_vertex.size(), 0), touched(m.corner_vertex.size(), 0);
  // The first round starts from every corner, the next ones from `starts`.
  std::vector<Index> starts, removed_path, corners;
  for(Index round = 1; round == 1 ? !m.corner_vertex.empty() : !starts.empty(); ++round) {
    stats.rounds = round;
    std::vector<Index> next_changed;
    // A removal changes the cycles next to it: a round removes only from
    // cycles none of whose edges was touched earlier in the round; the others
    // are looked at again in the next round.
    auto clean_cycle = [&](const std::vector<Index>& cycle) {
      bool skip = false, retry = false;
      for(Index c : cycle) {
        skip = skip || m.opposite[c] == nil;
        retry = retry || touched[c] == round;
      }
      if(skip)
        return;
      if(retry) {
        next_changed.push_back(m.vertex(cycle.front()));
        return;
      }
      corners.clear();  // positions of the feature vertices on the cycle
      for(std::size_t i = 0; i < cycle.size() && corners.size() < 3; ++i)
        if(g.is_feature_vertex(m.target(cycle[i])))
          corners.push_back(Index(i));
      removed_path.clear();
      std::size_t* removed_edges = &stats.loop_edges;
      if(corners.size() <= 1) {
        removed_path = cycle;
      } else if(corners.size() == 2) {
        double first = 0, second = 0;
        for(std::size_t i = 0; i < cycle.size(); ++i) {
          const Index c = cycle[(corners[0] + 1 + i) % cycle.size()];
          (i < corners[1] - corners[0] ? first : second) += edge_length(m, c);
        }
        for(std::size_t i = 0; i < cycle.size(); ++i)
          if((i < corners[1] - corners[0]) == (first <= second))
            removed_path.push_back(cycle[(corners[0] + 1 + i) % cycle.size()]);
        removed_edges = &stats.digon_edges;
      } else {
        return;
      }
      for(Index c : cycle) {
        touched[c] = round;
        if(m.opposite[c] != nil)
          touched[m.opposite[c]] = round;
      }
      for(Index c : removed_path) {
        // A cycle may run along an edge both ways (an edge with the
        // partition on both sides): its second corner's edge is gone already
        // (it was removed twice, and its vertices' degrees wrapped round; on
        // b9_mesh, in the error-driven mode's skeleton).
        if(!g.feature(c))
          continue;
        g.remove(c);
        ++*removed_edges;
        next_changed.push_back(m.vertex(c));
        next_changed.push_back(m.target(c));
      }
    };
    if(round == 1)
      g.for_each_boundary_cycle(all_corners(m), visited, round, clean_cycle);
    else
      g.for_each_boundary_cycle(starts, visited, round, clean_cycle);
    std::vector<Index> dangling = next_changed;
    stats.dangling_edges += remove_dangling_feature_edges(g, std::move(dangling), next_changed);
    // The cycles to look at next: those through the vertices that changed.
    starts.clear();
    for(Index v : next_changed)
      g.for_each_feature_corner_at(v, [&](Index c) {
        starts.push_back(c);
        if(m.opposite[c] != nil)
          starts.push_back(m.opposite[c]);
      });
  }
  return stats;
}

// An added rule, after Figure 7 (not in the paper): a partition of a single
// face whose normal is within epsilon of the normal across one of its inner
// feature edges merges through the closest such edge. Figure 7 has no rule
// for noise with three corners, and on coarse inputs (triceratops: median
// dihedral angle 10 degrees) such one-face partitions are most of what an
// iteration keeps; the merged face stays within 2 epsilon of its new
// partition's Gauss triangle. Decisions are taken on one labelling and applied
// together, then the cleanup runs again. Returns the number of edges unmarked.
template <typename Point>
std::size_t merge_single_face_partitions(Feature_graph<Point>& g, const std::vector<Index>& partition,
                                         std::size_t number_of_partitions, double epsilon_degrees)
{
  const Working_mesh<Point>& m = g.mesh;
  std::vector<Index> size(number_of_partitions, 0);
  for(std::size_t f = 0; f < partition.size(); ++f)
    size[partition[f]] += !m.face_removed[f];
  auto normal = [&](Index f) {
    const auto n = CGAL::cross_product(m.point[m.corner_vertex[3 * f + 1]] - m.point[m.corner_vertex[3 * f]],
                                       m.point[m.corner_vertex[3 * f + 2]] - m.point[m.corner_vertex[3 * f]]);
    const double l = std::sqrt(CGAL::to_double(n * n));
    return std::array<double, 3>{{CGAL::to_double(n.x()) / l, CGAL::to_double(n.y()) / l, CGAL::to_double(n.z()) / l}};
  };
  const double bound = std::cos(epsilon_degrees * 3.14159265358979323846 / 180);
  std::vector<Index> unmark;
  for(Index f = 0; f < partition.size(); ++f) {
    if(m.face_removed[f] || size[partition[f]] != 1)
      continue;
    const auto n = normal(f);
    double best = -2;
    Index best_corner = nil;
    for(Index c = 3 * f; c < 3 * f + 3; ++c) {
      if(!g.feature(c) || m.opposite[c] == nil)
        continue;
      const auto o = normal(face_of(m.opposite[c]));
      const double cosine = n[0] * o[0] + n[1] * o[1] + n[2] * o[2];
      if(cosine > best) {
        best = cosine;
        best_corner = c;
      }
    }
    if(best_corner != nil && best >= bound)
      unmark.push_back(best_corner);
  }
  std::size_t removed = 0;
  for(Index c : unmark)
    if(g.feature(c)) {  // two one-face partitions may choose their shared edge
      g.remove(c);
      ++removed;
    }
  return removed;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CLEAN_FEATURE_GRAPH_H
