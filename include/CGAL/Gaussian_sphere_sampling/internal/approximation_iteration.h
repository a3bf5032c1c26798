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
// One iteration of the paper's Algorithm 1 on the working mesh. The driver is
// the stage list; each stage has its own header.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_APPROXIMATION_ITERATION_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_APPROXIMATION_ITERATION_H

#include <CGAL/Gaussian_sphere_sampling/Gauss_sphere.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Collapse_engine.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Input_surface.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/classify_working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/clean_feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/contract_partitions.h>
#include <CGAL/Gaussian_sphere_sampling/internal/flood_anchors.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parallel_for.h>
#include <CGAL/Gaussian_sphere_sampling/internal/partition_faces.h>
#include <CGAL/Gaussian_sphere_sampling/internal/repair_self_intersections.h>
#include <CGAL/Gaussian_sphere_sampling/internal/select_anchors.h>

#include <CGAL/Real_timer.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

struct Iteration_statistics
{
  std::size_t feature_edges = 0;
  Cleanup_statistics cleanup;
  std::size_t partitions = 0;            // after the cleanup
  Anchor_statistics anchors;
  Contraction_statistics contraction;
  std::size_t repair_rounds = 0;         // contractions redone to remove self-intersections or faces against the input
  double seconds_classification = 0, seconds_cleanup = 0, seconds_triangulation = 0, seconds_repair = 0;
};

// The stages after the anchors: flooding, contraction, and the test for
// self-intersections and for faces against the input surface (`surface`;
// none when null) that the contraction made; where there are some, the
// cells of the faces involved are kept as they are and the contraction
// redone from the iteration's cleaned mesh, until none is left or no vertex is
// left to keep (the input itself intersects there). `g` is the feature graph
// of the cleaned mesh w: the contraction reads its degrees, which the
// collapses leave as they were, and each round starts from that mesh again,
// so that one graph serves every round. `input`, if not null, is the input
// reference, whose connectivity w may still have
// (contract_without_new_intersections()).
template <typename ConcurrencyTag, typename Point>
void triangulate_partitions(Working_mesh<Point>& w, const Feature_graph<Point>& g, std::vector<char> is_anchor,
                            const Collapse_bounds& bounds, const Input_surface<Point>* surface,
                            Iteration_statistics& stats, const Working_mesh<Point>* input = nullptr)
{
  CGAL::Real_timer timer;
  stats.repair_rounds = contract_without_new_intersections<ConcurrencyTag>(
    w, is_anchor, bounds, surface,
    [&](Collapse_engine<Point>& engine) {
      timer.start();
      const Flood flood = flood_from_anchors(g, is_anchor);
      stats.contraction = contract_partitions<ConcurrencyTag>(engine, g, flood, is_anchor);
      timer.stop();
    },
    stats.seconds_repair, 1, Repair_unit::cells, input);
  stats.seconds_triangulation = timer.time();
}

// Whether Algorithm 1 has converged after an iteration that took `before`
// vertices to `after`: it removed none, or fewer than `min_removed_fraction`
// of them.
inline bool has_converged(std::size_t before, std::size_t after, double min_removed_fraction)
{
  const std::size_t removed = before - after;
  return removed == 0 || double(removed) < min_removed_fraction * double(before);
}

// What a user may change in an iteration.
struct Iteration_options
{
  Collapse_bounds bounds;
  bool merge_single_face_partitions = false;  // the rule after Figure 7 (clean_feature_graph.h)
  // The angle of that rule, in epsilons: 3/4 brought the counts of the
  // paper's Figure 8 within 0.82 to 1.17 times the paper's (median of seeds 0
  // to 4), where 1 left triceratops at 0.72 times at level 1 and 1/2 at 1.6.
  double merge_angle = 0.75;
};

// Replaces `w` by its approximation against `sphere`. The vertices of the
// result are vertices of `w`; none of its faces points against `surface`
// (the input of the first iteration; no such test when null) where the faces
// of `w` did not. `input`, if not null, is the input reference
// (Input_surface.h), which the first iteration's `w` is too.
template <typename ConcurrencyTag, typename GeomTraits, typename Point>
Iteration_statistics approximate_once(Working_mesh<Point>& w, const Gauss_sphere<GeomTraits>& sphere,
                                      const Iteration_options& options, const Input_surface<Point>* surface,
                                      const Working_mesh<Point>* input = nullptr)
{
  Iteration_statistics stats;
  CGAL::Real_timer timer;
  timer.start();
  stats.feature_edges = classify_working_mesh<ConcurrencyTag>(w, sphere);
  stats.seconds_classification = timer.time();

  timer.reset();
  std::vector<char> is_anchor;
  Feature_graph<Point> g(w);
  {
    stats.cleanup = clean_feature_graph(g);
    // The faces' partitions are read by the rule after Figure 7 only.
    if(options.merge_single_face_partitions) {
      std::vector<Index> partition;
      stats.partitions = partition_faces(w, partition);
      if(merge_single_face_partitions(g, partition, stats.partitions, options.merge_angle * sphere.epsilon()) > 0) {
        const Cleanup_statistics again = clean_feature_graph(g);
        stats.cleanup.dangling_edges += again.dangling_edges;
        stats.cleanup.loop_edges += again.loop_edges;
        stats.cleanup.digon_edges += again.digon_edges;
        stats.partitions = partition_faces(w, partition);
      }
    }
    // (the count of partitions, for the statistics, and the anchors only
    // read the cleaned graph)
    invoke_both<ConcurrencyTag>([&]() { stats.anchors = select_anchors(g, is_anchor, sphere.epsilon()); },
                                [&]() {
                                  if(!options.merge_single_face_partitions)
                                    stats.partitions = number_of_partitions(w);
                                });
  }
  stats.seconds_cleanup = timer.time();

  triangulate_partitions<ConcurrencyTag>(w, g, std::move(is_anchor), options.bounds, surface, stats, input);
  w.compact();
  return stats;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_APPROXIMATION_ITERATION_H
