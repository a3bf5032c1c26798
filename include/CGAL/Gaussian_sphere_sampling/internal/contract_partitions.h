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
#include <CGAL/Gaussian_sphere_sampling/internal/parallel_for.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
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

// The cells of a large mesh in two blocks, whose collapses can be made at
// the same time. A cell goes to the block of its anchor (`block_of`, 0 or 1);
// it is free when every vertex within two edges of its own, in the mesh as it
// is, is of a cell of its block (a vertex of no cell is of neither). A collapse v -> u reads and writes only
// vertices within two edges of v in the mesh as it is then, and faces of
// them: v's ring, the faces across it (the folds), u's ring (the link
// condition), the faces that the removed ones glue together. While only free
// cells are contracted, those are vertices of v's block: a vertex that
// vertices of a free cell were collapsed into has their neighbours, within
// two edges of the cell, so of its block. The free cells of the two blocks
// thus share nothing.
struct Contraction_schedule
{
  std::array<std::vector<Index>, 2> free;  // by block, the vertices of its free cells, in the order given
  std::vector<Index> rest;                 // the vertices of the other cells, in that order
};

// The schedule of the cells of `order` (vertices of whole cells, a cell's in
// the flood's order), whose anchors are `anchor`, in m as it is.
template <typename Point, typename BlockOf>
Contraction_schedule schedule_by_blocks(const Working_mesh<Point>& m, const std::vector<Index>& anchor,
                                        const std::vector<Index>& order, const BlockOf& block_of)
{
  const std::size_t n = m.number_of_vertices();
  // Each vertex's block in a byte, read by the passes over the corners. The
  // schedule of the subdivided bunny (600,000 vertices) at level 3 takes
  // 28 ms, 3.4 % of the first iteration: the passes over the corners are
  // most of it (near 4.8 and 4.4 ms, within two edges 7.8 and 4.8 ms, in
  // the two rounds), which Sequential_tag pays too.
  std::vector<unsigned char> label(n, 2);
  for(Index v = 0; v < n; ++v)
    if(anchor[v] != nil)
      label[v] = static_cast<unsigned char>(block_of(anchor[v]));
  auto block = [&](Index v) { return label[v]; };
  // The vertices with a neighbour of the other block, then those within two
  // edges of one.
  std::vector<char> near(n, 0);
  for(Index c = 0; c < m.corner_vertex.size(); ++c)
    if(!m.face_removed[face_of(c)] && block(m.vertex(c)) != block(m.target(c)))
      near[m.vertex(c)] = near[m.target(c)] = 1;
  std::vector<char> within_two(near);
  for(Index c = 0; c < m.corner_vertex.size(); ++c)
    if(!m.face_removed[face_of(c)]) {
      within_two[m.target(c)] |= near[m.vertex(c)];
      within_two[m.vertex(c)] |= near[m.target(c)];
    }
  std::vector<char> bound(n, 0);  // by anchor: the cell is not free
  for(Index v : order)
    bound[anchor[v]] |= within_two[v];
  Contraction_schedule schedule;
  schedule.rest.reserve(order.size() / 8);
  for(Index v : order)
    (bound[anchor[v]] ? schedule.rest : schedule.free[block(v)]).push_back(v);
  return schedule;
}

// On meshes of more vertices than this, the cells are contracted in blocks
// (schedule_by_blocks()): first the free cells of the two halves of the
// vertices in their order along a Morton curve (sort_spatially(); the
// compactions keep it), two regions of space parted about the curve's first
// cut, across z; then the free cells of the two halves of space across x,
// which frees most of those near the first border; each block on a worker of
// the engine (Collapse_engine's second constructor), in parallel with
// Parallel_tag. Then the rest and the retries, on the engine. Sequential_tag
// runs the same schedule, one block after the other: the result is the same
// with both tags, and on meshes too small for blocks it is the flood's order.
// On the subdivided bunny (600,000 vertices) the rest is 2.7 % of the
// vertices at level 2 and 0.9 % at level 3 (16 % and 8 % after the first
// round alone; with 4 or 8 Morton blocks, 31 % and 45 % at level 2).
constexpr std::size_t contraction_blocks_from = std::size_t(1) << 16;

// `in_blocks`: whether the cells are contracted in blocks; by default on
// meshes of more than contraction_blocks_from vertices.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename Point>
Contraction_statistics contract_partitions(Collapse_engine<Point>& engine, const Feature_graph<Point>& g,
                                           const Flood& flood, const std::vector<char>& is_anchor,
                                           int in_blocks = -1)
{
  const Working_mesh<Point>& m = engine.mesh();
  Contraction_statistics stats;
  stats.unreached = flood.unreached;
  // Whether a vertex lies on feature edges does not change during the
  // contraction (merged edges stay features), so it is read once.
  std::vector<char> on_chain(m.number_of_vertices(), 0);
  for(Index v = 0; v < on_chain.size(); ++v)
    on_chain[v] = g.degree[v] > 0;

  auto contract = [&](Collapse_engine<Point>& e, const std::vector<Index>& order, std::vector<Index>& kept) {
    for(Index v : order) {
      if(is_anchor[v])
        continue;
      if(!e.try_collapse(v, flood.parent[v]))
        kept.push_back(v);
    }
  };
  std::vector<Index> kept;
  const std::size_t n = m.number_of_vertices();
  if(in_blocks < 0 ? n <= contraction_blocks_from : in_blocks == 0) {
    contract(engine, flood.order, kept);
  } else {
    // The anchor of each vertex: the flood's order reversed has a parent
    // before its children.
    std::vector<Index> anchor(n, nil);
    for(auto it = flood.order.rbegin(); it != flood.order.rend(); ++it) {
      Index r = *it;
      while(flood.parent[r] != nil && anchor[r] == nil)
        r = flood.parent[r];
      anchor[*it] = anchor[r] != nil ? anchor[r] : r;
    }
    std::array<double, 3> low, high;
    box_of_vertices_on_faces(m, low, high);
    const double middle = low[0] + (high[0] - low[0]) / 2;
    std::vector<Index> rest;
    for(int round = 0; round < 2; ++round) {
      Contraction_schedule schedule =
        round == 0 ? schedule_by_blocks(m, anchor, flood.order, [&](Index a) { return a < n / 2 ? 0 : 1; })
                   : schedule_by_blocks(m, anchor, rest, [&](Index a) { return CGAL::to_double(m.point[a].x()) < middle ? 0 : 1; });
      std::array<std::vector<Index>, 2> kept_in;
      std::array<std::unique_ptr<Collapse_engine<Point>>, 2> workers;
      for_each_index<ConcurrencyTag>(2, [&](std::size_t b) {
        workers[b] = std::make_unique<Collapse_engine<Point>>(engine, Index(b), Index(2));
        contract(*workers[b], schedule.free[b], kept_in[b]);
      }, 1);
      for(std::size_t b = 0; b < 2; ++b) {
        engine.join(*workers[b]);
        kept.insert(kept.end(), kept_in[b].begin(), kept_in[b].end());
      }
      rest = std::move(schedule.rest);
    }
    contract(engine, rest, kept);
  }
  // Collapses refused once may be valid once the neighbourhood changed; any
  // allowed neighbour will do now, the nearest to its anchor first.
  std::vector<Index> targets;
  for(int pass = 0; pass < 2 && !kept.empty(); ++pass) {
    std::vector<Index> still_kept;
    for(Index v : kept) {
      if(!engine.may_remove(v)) {
        still_kept.push_back(v);
        continue;
      }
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
