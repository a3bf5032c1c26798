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
// The skeleton of the error-driven mode: the vertices that the paper's
// Algorithm 1 converges to at one level (unless the level was given, those
// of them at a crease of the input), which the quadric collapses
// (complete_by_quadrics.h) keep while they choose the others.
//
// Why the converged vertex set and not the feature vertices of one
// classification: measured on fandisk, triceratops, bunny00, armadillo and
// elephant at 1, 3 and 10 % of their vertices and at the paper mode's counts
// of levels 2 and 3 (21 pairs with meshoptimizer at the same count), the
// median Hausdorff distance was 0.91x meshoptimizer's with the converged set,
// 1.00x with one classification's feature vertices, and 1.37x with those and
// their feature chains kept as polylines. One classification marks the noise
// of the features as well, and the chains held back the collapses of the
// smooth regions between them. The iterations remove that noise, as the paper
// intends them to. Persistence does not: locking the vertices that are
// feature vertices in at least half of 8 rotations (then those at a crease,
// as below) gave on CGAL's 11 meshes at the error-driven report's 55 targets
// a median Hausdorff distance 0.92x meshoptimizer's and 1.28x
// Garland-Heckbert's, against 0.85x and 1.19x with the converged set (higher
// in 20 outputs, lower in 4).

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_SKELETON_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_SKELETON_H

#include <CGAL/Gaussian_sphere_sampling/Gauss_sphere.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/approximation_iteration.h>

#include <CGAL/Random.h>
#include <CGAL/number_type_config.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

struct Skeleton_statistics
{
  std::size_t level = 0;           // the level whose converged vertices are the skeleton
  std::size_t vertices = 0;        // in the skeleton
  std::size_t iterations = 0;      // of Algorithm 1, over all the levels tried
  Iteration_statistics last;       // of the last iteration
};

struct Skeleton_settings
{
  std::size_t level = 2;           // the level, or the first one tried
  bool level_given = false;        // then no other level is tried
  std::size_t target_vertices = 0; // 0: no target
  // Per level; 8 was enough for the counts to settle on the meshes measured
  // (and the later iterations remove a few vertices each, at full cost).
  std::size_t max_iterations = 8;
  double min_removed_fraction = 0.001;
  unsigned int seed = 0;
  // Unless the level was given: only the vertices at a crease of the input
  // (keep_crease_vertices()) sharper than this stay in the skeleton.
  double crease_degrees = 60;
};

// Whether two of the input faces at v have normals more than the angle whose
// cosine is `cosine` apart (degenerate faces, with no normal, left out), or v
// is on the boundary. `input` is the input working mesh, whose reference
// normals are those of its faces: read, not computed again (half of the
// test's time on the subdivided bunny: 0.068 -> 0.034 s).
template <typename Point>
bool is_at_crease(const Working_mesh<Point>& input, Index v, double cosine)
{
  if(input.is_border_vertex(v))
    return true;
  std::array<std::array<float, 3>, 16> seen;
  std::size_t n = 0;
  bool crease = false;
  input.for_each_corner_around(v, [&](Index c) {
    const std::array<float, 3>& normal = input.reference_normal[face_of(c)];
    if(crease || (normal[0] == 0 && normal[1] == 0 && normal[2] == 0))
      return;
    for(std::size_t i = 0; i < n && !crease; ++i)
      crease = double(normal[0]) * seen[i][0] + double(normal[1]) * seen[i][1] + double(normal[2]) * seen[i][2] <
               cosine;
    if(n < seen.size())
      seen[n++] = normal;
  });
  return crease;
}

// Unlocks the vertices of `locked` (by input number) that are at no crease
// of the input sharper than `degrees` (is_at_crease()); returns how many
// stay locked.
// Why: the converged vertices of smooth regions are where the rotations of
// the Gauss sphere happened to put them, and locked they hold the quadrics'
// choice; those of creases are the features whatever the rotation. Measured
// on CGAL's 11 meshes at the paper mode's counts of levels 2 and 3 and at 1,
// 3 and 10 % of their vertices (55 outputs, with the moves and the flips):
// locking the whole skeleton gave a median Hausdorff distance 1.24 times
// Garland-Heckbert's and 0.88 times meshoptimizer's; locking nothing 1.22
// and 0.86, but 1.6 to 2.5 times the distance on mech-holes-shark at three
// counts and 1.8 on fandisk at 3 %; the crease vertices at 60 degrees 1.19
// and 0.84, the Hausdorff distance lower in 14 outputs and higher in 3 (by at
// most 1.32, lion at level 3; 0.959 in geometric mean). 40 to 80 degrees
// gave the same medians, 20 and 30 the whole skeleton's.
template <typename Point>
std::size_t keep_crease_vertices(const Working_mesh<Point>& input, std::vector<char>& locked, double degrees)
{
  const double cosine = std::cos(degrees * CGAL_PI / 180);
  std::size_t kept = 0;
  for(Index v = 0; v < locked.size(); ++v)
    if(locked[v]) {
      if(input.vertex_corner[v] != nil && is_at_crease(input, v, cosine))
        ++kept;
      else
        locked[v] = 0;
    }
  return kept;
}

// The skeleton's vertices in `locked` (by input number): Algorithm 1 run from
// w, the input working mesh, which becomes its result (a copy of it was
// the largest allocation of the mode; the caller restores the input from
// `input`, its reference, with restore_input()), at settings.level until it converges
// or max_iterations are done; unless the level was given, while the result
// has more than a quarter of the target, the iterations go on from it at the
// next coarser level, down to level 0. A quarter, not a half: with a half the
// median Hausdorff distance of the pairs above was 0.97x meshoptimizer's
// where a quarter gave 0.93x (before the flips' surface check).
template <typename ConcurrencyTag, typename GeomTraits, typename Point>
Skeleton_statistics select_skeleton(Working_mesh<Point>& w, const Working_mesh<Point>& input,
                                    const Skeleton_settings& settings, const Iteration_options& options,
                                    std::vector<char>& locked)
{
  Skeleton_statistics stats;
  // The crease vertices first: where there is none (the subdivided bunny,
  // whose sharpest fold is 12 degrees), no skeleton is left whatever the
  // iterations give, and they are not run (a third of the mode's time on the
  // bunny's 1.2 million faces).
  std::vector<char> at_crease;
  if(!settings.level_given) {
    at_crease.assign(input.number_of_vertices(), 1);
    if(keep_crease_vertices(w, at_crease, settings.crease_degrees) == 0) {
      stats.level = settings.level;
      locked.assign(input.number_of_vertices(), 0);
      return stats;
    }
  }
  CGAL::Random rng(settings.seed);
  std::size_t level = settings.level;
  std::size_t live = w.number_of_live_vertices();
  for(;; --level) {
    Gauss_sphere<GeomTraits> sphere(level, rng);
    for(std::size_t i = 1; i <= settings.max_iterations && w.number_of_faces() > 0; ++i) {
      if(i > 1)
        sphere.set_random_rotation(rng);
      // Without the test of faces against the input: only the vertices of
      // these iterations are kept, and with the test the error-driven mode
      // stopped far above its target (elephant to 28 vertices at 475
      // instead of 54, its skeleton released).
      stats.last = approximate_once<ConcurrencyTag>(w, sphere, options, static_cast<const Input_surface<Point>*>(nullptr),
                                                    &input);
      ++stats.iterations;
      const std::size_t before = live;
      live = w.number_of_vertices();
      if(has_converged(before, live, settings.min_removed_fraction))
        break;
    }
    if(settings.level_given || level == 0 || settings.target_vertices == 0 || 4 * live <= settings.target_vertices)
      break;
  }
  stats.level = level;
  stats.vertices = live;
  locked.assign(input.number_of_vertices(), 0);
  for(Index v = 0; v < w.number_of_vertices(); ++v)
    if(w.vertex_corner[v] != nil)
      locked[w.input[v]] = 1;
  if(!settings.level_given) {
    stats.vertices = 0;
    for(Index v = 0; v < locked.size(); ++v) {
      locked[v] = locked[v] && at_crease[v];
      stats.vertices += locked[v] ? 1 : 0;
    }
  }
  return stats;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_SELECT_SKELETON_H
