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
// Stage 5 of an iteration, wires and triangulation, as the paper's ordering
// policy of the collapse engine. Every vertex was given to an anchor by the
// flooding (flood_anchors.h); each anchor's cell is contracted onto the anchor
// by collapses along the flooding tree, farthest vertex first: a boundary
// path between two anchors becomes the wire joining them, and the partition
// the polygon that the wires bound, triangulated by the dual of the cells (an
// input face whose vertices went to three anchors is an output triangle). A
// collapse the engine refuses is retried, once the neighbourhood changed,
// towards any allowed neighbour; a vertex that none accepts stays as an extra
// anchor: the paper's remedy (Section 6.1, Figure 7 right) for polygons that
// would self-intersect, fold or make non-manifold edges.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CONTRACT_PARTITIONS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CONTRACT_PARTITIONS_H

#include <CGAL/Gaussian_sphere_sampling/internal/Collapse_engine.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/flood_anchors.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

struct Contraction_statistics
{
  std::size_t collapses = 0;
  std::size_t kept_for_validity = 0;  // vertices no valid collapse could remove
  std::size_t unreached = 0;          // anchors added where the flooding did not reach
};

// A vertex on feature edges (a chain) moves only along them, so that the
// partition boundaries contract into wires and stay features.
template <typename Point>
bool is_allowed_direction(const Feature_graph<Point>& g, const std::vector<char>& on_chain, Index v, Index c)
{
  return !on_chain[v] || g.feature(c);
}

template <typename Point>
Contraction_statistics contract_partitions(Collapse_engine<Point>& engine, const Feature_graph<Point>& g,
                                           const Flood& flood, const std::vector<char>& is_anchor)
{
  const Working_mesh<Point>& m = engine.mesh();
  Contraction_statistics stats;
  stats.unreached = flood.unreached;
  // Whether a vertex lies on feature edges does not change during the
  // contraction (merged edges stay features), so it is read once.
  std::vector<char> on_chain(m.number_of_vertices(), 0);
  for(Index v = 0; v < on_chain.size(); ++v)
    on_chain[v] = g.degree[v] > 0;

  std::vector<Index> kept;
  for(Index v : flood.order) {
    if(is_anchor[v])
      continue;
    if(!engine.try_collapse(v, flood.parent[v]))
      kept.push_back(v);
  }
  // Collapses refused once may be valid once the neighbourhood changed; any
  // allowed neighbour will do now, the nearest to its anchor first.
  std::vector<Index> targets;
  for(int pass = 0; pass < 2 && !kept.empty(); ++pass) {
    std::vector<Index> still_kept;
    for(Index v : kept) {
      targets.clear();
      m.for_each_neighbor(v, [&](Index u, Index c) {
        if(is_allowed_direction(g, on_chain, v, c))
          targets.push_back(u);
      });
      std::sort(targets.begin(), targets.end(),
                [&](Index a, Index b) { return flood.distance[a] < flood.distance[b]; });
      bool done = false;
      for(Index u : targets)
        if(engine.try_collapse(v, u)) {
          done = true;
          break;
        }
      if(!done)
        still_kept.push_back(v);
    }
    if(still_kept.size() == kept.size())
      break;
    kept.swap(still_kept);
  }
  stats.kept_for_validity = kept.size();
  stats.collapses = engine.collapses();
  return stats;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CONTRACT_PARTITIONS_H
