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

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_APPROXIMATE_TRIANGLE_MESH_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_APPROXIMATE_TRIANGLE_MESH_H

#include <CGAL/Gaussian_sphere_sampling/internal/Exact_rescaling.h>
#include <CGAL/Gaussian_sphere_sampling/internal/approximation_iteration.h>
#include <CGAL/Gaussian_sphere_sampling/internal/check_input.h>
#include <CGAL/Gaussian_sphere_sampling/internal/complete_by_quadrics.h>
#include <CGAL/Gaussian_sphere_sampling/internal/select_skeleton.h>
#include <CGAL/Gaussian_sphere_sampling/internal/flip_edges.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parameters.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>

#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <array>
#include <cstddef>
#include <iostream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {

/*!
\ingroup PkgGaussianSphereSamplingRef
\brief What a visitor of `approximate_triangle_mesh()` is told after each iteration.

The counts are those of the iteration that just ended; the times are
wall-clock seconds measured with `CGAL::Real_timer`. In the error-driven mode
the visitor is called once, at the end: the feature counts and `partitions` are
those of the skeleton's last iteration, `seconds_cleanup` is the time of the
skeleton's iterations, `seconds_triangulation` that of the quadric collapses,
`seconds_repair` that of their self-intersection test and repair, and
`seconds` the whole call.
*/
struct Approximation_iteration
{
  std::size_t iteration;          ///< 1 for the first
  std::size_t vertices;           ///< vertices after the iteration
  std::size_t faces;              ///< faces after the iteration
  std::size_t feature_edges;      ///< feature edges found in the iteration's input
  std::size_t feature_vertices;   ///< feature vertices after the cleanup of Figure 7
  std::size_t promoted_vertices;  ///< vertices promoted to keep holes and polygons
  std::size_t kept_vertices;      ///< vertices kept because removing them would break the surface
  std::size_t repair_rounds;      ///< contractions redone to remove self-intersections and faces
                                  ///< pointing against the input
  double seconds;                 ///< wall-clock time of the iteration
  double seconds_classification;  ///< of which classification
  double seconds_cleanup;         ///< of which partition cleanup and feature vertices
  double seconds_triangulation;   ///< of which wiring and triangulation (flooding and contraction)
  double seconds_repair;          ///< of which the self-intersection test and repair
  std::size_t partitions;         ///< featureless regions after the cleanup of Figure 7
  bool last;                      ///< whether this is the last iteration
  bool converged;                 ///< on the last iteration: whether the vertex set converged (`false` when
                                  ///< `number_of_iterations` stopped the iterations first)
  bool target_reached;            ///< on the last iteration: whether `target_number_of_vertices` (or
                                  ///< `max_error`) was met; always `true` in the paper's mode
  bool skeleton_released = false; ///< in the error-driven mode: whether the collapses stopped above the
                                  ///< target with the skeleton kept (with `max_error` alone: refused none
                                  ///< for its error), so that they were redone with no vertex locked (see
                                  ///< `target_number_of_vertices` and `max_error`)
  std::size_t level = 0;          ///< the level of the Gauss sphere; in the error-driven mode, the level
                                  ///< whose vertices are the skeleton (without `gauss_sphere_level`, the
                                  ///< one chosen from the target)
  std::size_t skeleton_iterations = 0; ///< in the error-driven mode: the iterations of the paper's mode, over
                                       ///< the levels tried, that chose the skeleton (0 in the paper's mode)
};

/*!
\ingroup PkgGaussianSphereSamplingRef
\brief The default visitor of `approximate_triangle_mesh()`: does nothing.

A visitor is any copyable class, or lambda, with
`void operator()(const Approximation_iteration&)`; it is copied into the
function and called once after each iteration, the last one included.
*/
struct Null_approximation_visitor
{
  /// does nothing.
  void operator()(const Approximation_iteration&) const {}
};

namespace internal {

constexpr std::size_t default_max_iterations = 100;

constexpr double default_min_removed_fraction = 0.001;

// How far above an angle a level's epsilon may be and the level still be the
// one max_normal_deviation chooses for it, in degrees: the epsilons are
// measured on the triangulation, level 1's as 60.000000000000007, which
// skipped it for 60.
constexpr double level_angle_tolerance = 1e-9;

template <typename TriangleMesh, typename GeomTraits>
struct Approximation
{
  Working_mesh<typename GeomTraits::Point_3> mesh;
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> input_vertices;
};

// The level of the Gauss sphere: gauss_sphere_level, or the coarsest level
// whose epsilon is at most max_normal_deviation (degrees).
template <typename GeomTraits, typename NamedParameters>
std::size_t approximation_level(const NamedParameters& np)
{
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  if constexpr(!is_default_parameter<NamedParameters, internal_np::max_normal_deviation_t>::value) {
    const double degrees = get_parameter(np, internal_np::max_normal_deviation);
    if(!(degrees > 0))
      throw std::invalid_argument("max_normal_deviation must be a positive angle in degrees");
    for(std::size_t level = 0; level < Gauss_sphere<GeomTraits>::max_level; ++level)
      if(Gauss_sphere<GeomTraits>::epsilon(level) <= degrees + level_angle_tolerance)
        return level;
    return Gauss_sphere<GeomTraits>::max_level;
  } else {
    return gauss_sphere_level(np);
  }
}

// Validity of the input, checked on the working mesh's arrays, in one linear
// pass: each face has three distinct vertices, and the corners of each edge
// between two faces are each other's opposite, along the same two vertices in
// opposite directions (a consistent orientation). This is what the working
// mesh is built from and what its walks around vertices need to end;
// CGAL::is_valid_polygon_mesh(), which checks every halfedge pointer, took
// 0.4 s of the 3.6 s of the 1.2 million face bunny at level 2.
template <typename Point>
bool has_consistent_faces(const Working_mesh<Point>& w)
{
  const std::size_t n = w.number_of_vertices(), corners = w.corner_vertex.size();
  for(Index f = 0; f < w.number_of_faces(); ++f) {
    const Index* v = &w.corner_vertex[3 * f];
    if(v[0] >= n || v[1] >= n || v[2] >= n || v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
      return false;
  }
  for(Index c = 0; c < corners; ++c) {
    const Index o = w.opposite[c];
    if(o != nil && (o >= corners || face_of(o) == face_of(c) || w.opposite[o] != c || w.vertex(o) != w.target(c) ||
                    w.target(o) != w.vertex(c)))
      return false;
  }
  return true;
}

// Validity of the input, checked on the working mesh's arrays: no vertex where
// two fans meet (the corners around it do not all connect).
template <typename Point>
bool has_pinched_vertex(const Working_mesh<Point>& w)
{
  std::vector<Index> seen(w.number_of_vertices(), 0);
  for(Index v = 0; v < w.number_of_vertices(); ++v)
    if(w.vertex_corner[v] != nil)
      w.for_each_corner_around(v, [&](Index) { ++seen[v]; });
  std::vector<Index> total(w.number_of_vertices(), 0);
  for(Index c = 0; c < w.corner_vertex.size(); ++c)
    ++total[w.corner_vertex[c]];
  return seen != total;
}

// Algorithm 1 of the paper: iterate, each time with a new random orientation
// of the sphere, until an iteration removes fewer than `min_removed_fraction`
// of the vertices (at least one), or `number_of_iterations` iterations are done.
template <typename ConcurrencyTag, typename TriangleMesh, typename NamedParameters>
Approximation<TriangleMesh, typename Parameter_types<TriangleMesh, NamedParameters>::Geom_traits>
approximate(const TriangleMesh& tm, const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Parameter_types<TriangleMesh, NamedParameters>::Geom_traits Geom_traits;
  if(faces(tm).empty())
    throw std::invalid_argument("approximate_triangle_mesh: the input has no face");
  check_triangle_mesh(tm, "approximate_triangle_mesh");

  using parameters::is_default_parameter;
  const std::size_t level = approximation_level<Geom_traits>(np);
  const bool level_given = !is_default_parameter<NamedParameters, internal_np::gauss_sphere_level_t>::value ||
                           !is_default_parameter<NamedParameters, internal_np::max_normal_deviation_t>::value;
  const bool error_driven = !is_default_parameter<NamedParameters, internal_np::target_number_of_vertices_t>::value ||
                            !is_default_parameter<NamedParameters, internal_np::max_error_t>::value;
  const std::size_t target = choose_parameter(get_parameter(np, internal_np::target_number_of_vertices), std::size_t(0));
  const double error_bound =
    choose_parameter(get_parameter(np, internal_np::max_error), (std::numeric_limits<double>::infinity)());
  if(error_driven && !is_default_parameter<NamedParameters, internal_np::target_number_of_vertices_t>::value &&
     target == 0)
    throw std::invalid_argument("approximate_triangle_mesh: target_number_of_vertices must be positive");
  if(!(error_bound >= 0))
    throw std::invalid_argument("approximate_triangle_mesh: max_error must be a nonnegative distance");
  const std::size_t max_iterations =
    choose_parameter(get_parameter(np, internal_np::number_of_iterations), default_max_iterations);
  const double min_removed =
    choose_parameter(get_parameter(np, internal_np::min_removed_fraction), default_min_removed_fraction);
  if(!(min_removed >= 0 && min_removed < 1))
    throw std::invalid_argument("approximate_triangle_mesh: min_removed_fraction must be in [0, 1)");
  const int verbose = choose_parameter(get_parameter(np, internal_np::verbose_level), 0);
  auto visitor = choose_parameter(get_parameter(np, internal_np::visitor), Null_approximation_visitor());
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));

  check_finite_points(tm, vpm, "approximate_triangle_mesh");
  Approximation<TriangleMesh, Geom_traits> result;
  read_working_mesh(tm, vpm, result.mesh, result.input_vertices);
  // The checks and the normals read the neighbours of each face and vertex:
  // in Morton order they are near in memory (sort_spatially() needs no
  // valid mesh, and keeps an invalid one invalid).
  sort_spatially(result.mesh, result.input_vertices);
  // In a unit where the input is neither very large nor very small; its
  // points come back in the result (Exact_rescaling.h).
  const Exact_rescaling<typename Geom_traits::Point_3> rescaling(result.mesh);
  if(!has_consistent_faces(result.mesh))
    throw std::invalid_argument("approximate_triangle_mesh: the input is not a valid polygon mesh");
  if(has_pinched_vertex(result.mesh))
    throw std::invalid_argument("approximate_triangle_mesh: the input has non-manifold vertices");
  set_reference_normals(result.mesh);

  const bool flip = choose_parameter(get_parameter(np, internal_np::flip_edges), true);
  // The input, numbered by input number, against which the flips measure and
  // which no face may point against (Input_surface.h).
  const Working_mesh<typename Geom_traits::Point_3> input_mesh = input_reference(result.mesh);
  const Input_surface<typename Geom_traits::Point_3> surface(input_mesh, &result.mesh.reference_normal);
  auto flip_pass = [&]() {
    if(flip)
      flip_edges<ConcurrencyTag>(result.mesh, surface);
  };

  Iteration_options options;
  options.merge_single_face_partitions =
    choose_parameter(get_parameter(np, internal_np::merge_single_face_partitions), false);
  if(error_driven) {
    CGAL::Real_timer timer;
    timer.start();
    Skeleton_settings skeleton_settings;
    skeleton_settings.level = level_given ? level : default_gauss_sphere_level;
    skeleton_settings.level_given = level_given;
    skeleton_settings.target_vertices = target;
    skeleton_settings.max_iterations = (std::min)(skeleton_settings.max_iterations, max_iterations);
    skeleton_settings.min_removed_fraction = min_removed;
    skeleton_settings.seed = random_seed(np);
    std::vector<char> locked;
    const Skeleton_statistics skeleton =
      select_skeleton<ConcurrencyTag, Geom_traits>(result.mesh, input_mesh, skeleton_settings, options, locked);
    // (Without a crease the iterations did not run: the input is unchanged.)
    if(skeleton.iterations > 0)
      restore_input(result.mesh, input_mesh);
    const double seconds_skeleton = timer.time();
    Completion_settings settings;
    settings.target_vertices = target;
    settings.max_error = rescaling.length(error_bound);
    // A user who gave the level asked for its skeleton; otherwise the target
    // comes first, even below the coarsest skeleton.
    settings.release_skeleton = !level_given;
    const Completion_statistics c = complete_by_quadrics<ConcurrencyTag>(result.mesh, std::move(locked), settings, &surface);
    flip_pass();
    const Iteration_statistics& s = skeleton.last;
    const Approximation_iteration report{1, result.mesh.number_of_vertices(), result.mesh.number_of_faces(),
                                         s.feature_edges, s.anchors.feature_vertices,
                                         s.anchors.boundary_corners + s.anchors.promoted + s.contraction.unreached,
                                         s.contraction.kept_for_validity, c.repair_rounds, timer.time(), 0,
                                         seconds_skeleton, c.seconds_collapses, c.seconds_repair, s.partitions,
                                         true, true, c.target_reached, c.skeleton_released, skeleton.level,
                                         skeleton.iterations};
    visitor(report);
    if(verbose > 0)
      std::cerr << "error-driven: skeleton of " << skeleton.vertices << " vertices (level " << skeleton.level << ", "
                << skeleton.iterations << " iterations), " << report.vertices << " vertices, " << report.faces
                << " faces, " << report.seconds << " s" << (c.skeleton_released ? ", skeleton released" : "")
                << (c.target_reached ? "" : ", target not reached") << "\n";
    rescaling.restore(result.mesh);
    return result;
  }

  CGAL::Random rng(random_seed(np));
  Gauss_sphere<Geom_traits> sphere(level, rng);
  options.bounds.early_input_test_degrees = early_input_test_degrees(sphere.epsilon());
  std::size_t live_vertices = result.mesh.number_of_live_vertices();
  for(std::size_t i = 1; i <= max_iterations && result.mesh.number_of_faces() > 0; ++i) {
    if(i > 1)
      sphere.set_random_rotation(rng);
    CGAL::Real_timer timer;
    timer.start();
    const std::size_t before = live_vertices;
    const Iteration_statistics s = approximate_once<ConcurrencyTag>(result.mesh, sphere, options, &surface, &input_mesh);
    live_vertices = result.mesh.number_of_vertices();
    const bool converged = has_converged(before, live_vertices, min_removed);
    const bool last = converged || i == max_iterations;
    // The flips belong to the last iteration's report (its time includes them).
    if(last)
      flip_pass();
    const Approximation_iteration report{i, live_vertices, result.mesh.number_of_faces(),
                                         s.feature_edges, s.anchors.feature_vertices,
                                         s.anchors.boundary_corners + s.anchors.promoted + s.contraction.unreached,
                                         s.contraction.kept_for_validity, s.repair_rounds, timer.time(),
                                         s.seconds_classification, s.seconds_cleanup, s.seconds_triangulation,
                                         s.seconds_repair, s.partitions, last, converged, true, false, level};
    visitor(report);
    if(verbose > 0)
      std::cerr << "iteration " << i << ": " << report.vertices << " vertices, " << report.faces << " faces, "
                << report.seconds << " s\n";
    if(converged)
      break;
  }
  rescaling.restore(result.mesh);
  return result;
}

template <typename Approximation>
bool is_valid_approximation(const Approximation& a)
{
  const auto& w = a.mesh;
  if(w.number_of_faces() == 0 || has_pinched_vertex(w))
    return false;
  for(Index c = 0; c < w.corner_vertex.size(); ++c) {
    const Index o = w.opposite[c];
    if(o != nil && (w.opposite[o] != c || w.vertex(o) != w.target(c) || w.target(o) != w.vertex(c)))
      return false;
    if(w.vertex(c) == w.target(c))
      return false;
  }
  return true;
}

// Empties `m`, keeping the property maps that a user added to it: the
// `vertex_point_map` of approximate_triangle_mesh_into()'s `np_out` may be
// one of them, which clear() of a Surface_mesh removed (the map then wrote
// into freed memory). A Surface_mesh is emptied by removing its elements and
// collecting them: clear_without_removing_property_maps() restarts the
// numbering of its dynamic maps, so that the next one shared the storage of
// one given as that vertex_point_map. (clear() of a Polyhedron_3 and of an
// OpenMesh mesh keeps them.)
template <typename Mesh>
void clear_keeping_property_maps(Mesh& m)
{
  clear(m);
}

template <typename P>
void clear_keeping_property_maps(CGAL::Surface_mesh<P>& m)
{
  for(auto f : faces(m))
    m.remove_face(f);
  for(auto e : edges(m))
    m.remove_edge(e);
  for(auto v : vertices(m))
    m.remove_vertex(v);
  m.collect_garbage();
}

} // namespace internal

/*!
\ingroup PkgGaussianSphereSamplingRef

\brief approximates a triangle mesh by sampling its Gaussian sphere (the paper's
Algorithm 1).

Each iteration maps the faces to a randomly rotated Gauss sphere, partitions
the mesh along the feature edges, removes the noise configurations of the
paper's Figure 7, takes the feature vertices as the vertices of the output,
wires them around each partition and triangulates each partition. The next
iteration starts from the output, until the vertex set converges (an
iteration removes fewer than `min_removed_fraction` of the vertices) or
`number_of_iterations` iterations are done.

Unlike the paper, no hole is ever filled, and the output keeps the topology of
the input: each connected component keeps its Euler characteristic and its
boundary cycles. Every output vertex is an input vertex, with the same
coordinates. The output does not depend on the input's unit: scaled by a
power of two, the input gives the same output vertices (`max_error` scaled
alike). A boundary cycle with fewer than three feature vertices gets
vertices promoted until it has three, and the stretches of the mesh boundary
between two output vertices are subdivided where they deviate from their chord
by more than the sagitta of an arc turning by \f$ \epsilon \f$; a boundary
vertex where the boundary turns by \f$ \epsilon \f$ or more is kept (the
corners of a flat sheet). The triangulation is made of half-edge collapses,
each of which keeps the surviving vertex where it is; a vertex whose removal
would break the link condition, reverse a face, make a sliver (the sine of a
smallest angle below \f$ 10^{-6} \f$) or fold two adjacent faces by more than
150 degrees (or sharpen a fold the faces they replace already had), is
kept; where the output of an iteration intersects itself, or has a face
whose normal is at more than 90 degrees from that of the input face nearest
to its centroid (that face found by a walk on the input from the face's
corners, and across the thin parts of the input by a search of a grid of its
faces), the vertices around those faces are kept and the iteration's
triangulation is redone. The flips make no such face either.

<b>Two modes.</b> With `gauss_sphere_level` or `max_normal_deviation` alone
(or no parameter), the function runs the paper's Algorithm 1 as described
above: the level decides the number of vertices. With
`target_number_of_vertices` or `max_error`, it runs the error-driven mode
instead. The Gauss sphere gives the skeleton: the vertices that the
paper's Algorithm 1 converges to at a level (at most 8 iterations per
level), which are kept. The other vertices are chosen from the input by
half-edge collapses in the order of the plane quadric error (the mean squared
distance to the planes of the input faces gathered into a vertex, with
constraint planes along the boundaries), the surviving endpoint keeping its
input point, and boundary vertices collapsing only along their boundary. The
feature chains of the Gauss sphere are not kept as polylines: measured,
that held back the collapses of the smooth regions between them and raised
the Hausdorff distance (see the manual). The collapses stop
at `target_number_of_vertices` vertices or when every collapse left would
exceed `max_error` or break the surface. Besides the checks of the paper's mode, no face may
turn by more than 45 degrees from the input face it descends from; where a face points
against the input after the collapses, the input vertex of its region nearest to its
centroid is kept and the collapses are redone, which may leave more vertices than asked. The
visitor is called once, with `Approximation_iteration::target_reached`
telling whether the count was met: it is not when the skeleton and the
validity of the surface leave more vertices. In both modes, the edges of the
result are then flipped where this brings the surface closer to the input
(`flip_edges`).

The results are given through the output iterators of the named parameters
`anchors`, `triangles` and `anchor_vertices`; `approximate_triangle_mesh_into()`
writes them into a mesh instead.

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the
classification, the contraction of the cells of meshes of more than 65,536
vertices, the tests of each contraction and the flips' assignment of the input
run in parallel with TBB; the result is the same)
\tparam TriangleMesh a model of `FaceListGraph`
\tparam NamedParameters a sequence of <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">Named Parameters</a>

\param tm the input triangle mesh: a valid polygon mesh, triangulated, with no
non-manifold vertex; it is not modified (the iterations work on a copy)
\param np an optional sequence of <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">Named Parameters</a>
among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{gauss_sphere_level}
    \cgalParamDescription{the subdivision level of the Gauss sphere: its
                          \f$ \epsilon \f$ bounds the normal deviation within one
                          output polygon, and a finer level keeps more vertices}
    \cgalParamType{`std::size_t`, from 0 to `Gauss_sphere::max_level` (8)}
    \cgalParamDefault{2 (128 Gauss triangles, \f$ \epsilon \f$ = 33.557 degrees)}
    \cgalParamExtra{ignored when `max_normal_deviation` is given}
  \cgalParamNEnd
  \cgalParamNBegin{max_normal_deviation}
    \cgalParamDescription{instead of the level, the largest angle in degrees
                          between two normals of one Gauss triangle: the
                          coarsest level whose \f$ \epsilon \f$ is at most this
                          angle (within \f$ 10^{-9} \f$ degrees) is used (level 8 when none is)}
    \cgalParamType{`double`, positive}
    \cgalParamDefault{unused: the level is `gauss_sphere_level`}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the largest number of iterations, each with a new
                          random orientation of the Gauss sphere}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{100}
    \cgalParamExtra{the iterations stop earlier when the vertex set converges
                    (see `min_removed_fraction`); with 0, in the paper's
                    mode, the output is the input and the visitor is not
                    called; the visitor's `converged` tells which rule
                    stopped them. In the error-driven mode it bounds the
                    iterations of each level of the skeleton (at most 8; see
                    `target_number_of_vertices`).}
  \cgalParamNEnd
  \cgalParamNBegin{min_removed_fraction}
    \cgalParamDescription{the vertex set is taken as converged, and the
                          iterations stop, after an iteration that removes no
                          vertex or fewer than this fraction of its input's
                          vertices}
    \cgalParamType{`double`, in [0, 1)}
    \cgalParamDefault{0.001: on CGAL's meshes the counts of the paper's Figure 8
                      are those of full convergence (below 1000 output vertices
                      the rule is "no vertex removed"), while large organic
                      meshes, which lose about 0.2 % of their vertices per
                      iteration for hundreds of iterations at about the same
                      Hausdorff distance, stop after a few dozen}
    \cgalParamExtra{0 iterates until an iteration removes no vertex, as the paper
                    does}
  \cgalParamNEnd
  \cgalParamNBegin{merge_single_face_partitions}
    \cgalParamDescription{a rule added after the cleanup of Figure 7, which the
                          paper does not have: a partition of a single face whose
                          normal is within \f$ 3\epsilon/4 \f$ of the normal of a
                          neighbour across one of its feature edges merges with
                          the closest such neighbour, and the cleanup runs again}
    \cgalParamType{`bool`}
    \cgalParamDefault{`false`}
    \cgalParamExtra{on coarse inputs one-face partitions are most of what the
                    iterations keep (triceratops: 46 % of the output faces at
                    level 1); with the rule the counts of the paper's Figure 8
                    are within 0.82 to 1.17 times the paper's (without it, up to
                    1.92 times), at a larger
                    Hausdorff distance for the same level (about the same for
                    the same number of vertices), and the normals of one
                    output polygon are within \f$ 2\epsilon \f$ of its Gauss
                    triangle instead of \f$ \epsilon \f$ (see the manual's section on
                    the paper's counts)}
  \cgalParamNEnd
  \cgalParamNBegin{target_number_of_vertices}
    \cgalParamDescription{switches on the error-driven mode and gives the
                          number of output vertices}
    \cgalParamType{`std::size_t`, positive}
    \cgalParamDefault{unused: the paper's mode}
    \cgalParamExtra{the skeleton is the vertex set of at most 8 iterations
                    of the paper's mode per level, without its test of faces
                    against the input (at a level given, often more vertices
                    than the paper's mode converges to there). Its level is
                    `gauss_sphere_level` or
                    `max_normal_deviation` if one is given; otherwise level 2,
                    and while its vertices are more than a quarter
                    of the target, the iterations go on from them at the next
                    coarser level, down to level 0, and of the converged
                    vertices only those at a crease of the input (two faces
                    at more than 60 degrees, or a boundary) are kept. When the collapses stop
                    above the target with the skeleton kept (the level-0
                    skeleton alone has more vertices, or the validity checks
                    hold the others), the collapses are redone from the input
                    with no vertex locked, in quadric order (the visitor's
                    `skeleton_released` is then `true`); with a level given,
                    the skeleton stays. When the skeleton, the boundaries and
                    the validity checks leave more vertices (the vertices of
                    the last collapses toward the target and those that the
                    repair of crossing faces, or of faces against the input,
                    kept), another target may leave a count nearer to it
                    (fandisk to 4 vertices kept 44, where a target of 5
                    gives 5; elephant-with-holes to 350 kept 364, to 175
                    350): the collapses are then redone toward half the
                    target, then toward twice it, four times, and so on
                    while that could come nearer, then between the largest
                    target missed and the smallest reached (at most 8
                    passes), and the result is the one nearest to the target
                    (the fewer vertices on a tie: fandisk to 1 to 4
                    vertices gives 5, elephant-with-holes to 349 to 351
                    gives 350). The visitor's `target_reached` tells whether
                    it has no more vertices than the target.}
  \cgalParamNEnd
  \cgalParamNBegin{max_error}
    \cgalParamDescription{switches on the error-driven mode, which then makes
                          no collapse whose quadric error exceeds this
                          distance (the collapses are ordered by the same
                          error): the error of a collapse
                          \f$ v \to u \f$ is the area-weighted root mean
                          square of the distances from \f$ u \f$ to the planes
                          of the input faces gathered into \f$ v \f$ (the
                          planes through boundary edges counted in the sum,
                          not in the area)}
    \cgalParamType{`double`, in the units of the mesh, nonnegative}
    \cgalParamDefault{unbounded}
    \cgalParamExtra{a mean over planes, not a bound of the Hausdorff
                    distance: the distance of the output to the input may
                    exceed it. Alone, without a level given, where the
                    collapses with the skeleton kept refused none for its
                    error (the bound would let go of more than the skeleton
                    does), they are redone with no vertex locked, as above.
                    With both parameters, the collapses stop at
                    whichever comes first; `target_reached` is then `false`
                    if the error bound stopped them above the target.}
  \cgalParamNEnd
  \cgalParamNBegin{flip_edges}
    \cgalParamDescription{after the last iteration (or the error-driven
                          pass), flips each edge that is not a feature or
                          boundary edge when the input vertices covered by its
                          two faces get closer to the surface in sum, none
                          farther than the farthest was, and no face is
                          reversed, folded, made to intersect another or to
                          point against the input face nearest to it}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
    \cgalParamExtra{the output vertices are the same either way}
  \cgalParamNEnd
  \cgalParamNBegin{random_seed}
    \cgalParamDescription{the seed of the sequence of orientations of the Gauss
                          sphere (the first one is the orientation that
                          `detect_feature_edges()` uses with the same seed)}
    \cgalParamType{`unsigned int`}
    \cgalParamDefault{0; the same seed gives the same output}
  \cgalParamNEnd
  \cgalParamNBegin{anchors}
    \cgalParamDescription{receives the points of the output vertices}
    \cgalParamType{an output iterator with `Point_3` of the geometric traits as value type}
    \cgalParamDefault{unused}
  \cgalParamNEnd
  \cgalParamNBegin{triangles}
    \cgalParamDescription{receives the output triangles, as indices into the
                          sequence of anchors, oriented as the input}
    \cgalParamType{an output iterator with `std::array<std::size_t, 3>` as value type}
    \cgalParamDefault{unused}
  \cgalParamNEnd
  \cgalParamNBegin{anchor_vertices}
    \cgalParamDescription{receives, for each anchor in the same order, the input
                          vertex that it is}
    \cgalParamType{an output iterator with
                   `boost::graph_traits<TriangleMesh>::vertex_descriptor` as value type}
    \cgalParamDefault{unused}
  \cgalParamNEnd
  \cgalParamNBegin{visitor}
    \cgalParamDescription{called with an `Approximation_iteration` after each
                          iteration}
    \cgalParamType{a class with `void operator()(const Approximation_iteration&)`}
    \cgalParamDefault{`Null_approximation_visitor`}
  \cgalParamNEnd
  \cgalParamNBegin{verbose_level}
    \cgalParamDescription{from 1 on, one line per iteration on `std::cerr`:
                          vertices, faces and seconds}
    \cgalParamType{`int`}
    \cgalParamDefault{0: nothing is printed}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a model of `ReadablePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key and
                   `Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{the geometric traits class; only its type is used}
    \cgalParamType{a class model of `Kernel`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns `true` if the output is a valid, 2-manifold, oriented triangle mesh
with no non-manifold vertex; `false` otherwise (the outputs are written all the
same).

\throws std::invalid_argument if `tm` has no face, is not a triangle mesh, is
not a valid polygon mesh (checked where the function reads it: each face has
three distinct vertices, each edge between two faces is met in opposite
directions, the faces' vertices are among `vertices(tm)`; the halfedges of the
vertices and of the border are not read, nor checked), has a non-manifold vertex or a non-finite
coordinate, if `gauss_sphere_level` exceeds 8, if `max_normal_deviation` is not
positive, if `target_number_of_vertices` is 0 or if `max_error` is negative.

\cgalHeading{Complexity}
The input is read once into flat arrays; each iteration is linear in the size
`n` of its input (classification, cleanup, feature vertices, one half-edge
collapse per removed vertex), plus `O(n log n)` for the flooding (a Dijkstra
search on a binary heap) and `O(k log k)` for the self-intersection test of the
`k` faces that the contraction changed; a repair round redoes the flooding and
the contraction. Iterations after the first work on the output of the
previous one, so their cost falls with the number of vertices.
The error-driven mode runs the iterations of the paper's mode for its
skeleton (the first on the input, the next ones on smaller meshes), then makes
its collapses from a binary heap, `O(n log n)`, plus the self-intersection test
of the faces the collapses changed; on a mesh of more than 100,000 vertices,
coarse passes come first, down to 4 times the target, each `O(n)` and each
removing at least a sixteenth of the vertices above that count. The flips
assign each input vertex to an output face once, `O(n)`, and then cost, per
flip tried, the number of input vertices of its two faces.

\sa `detect_feature_edges()`, `approximate_triangle_mesh_into()`
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag,
          typename TriangleMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
bool approximate_triangle_mesh(const TriangleMesh& tm, const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto a = internal::approximate<ConcurrencyTag>(tm, np);
  const auto& w = a.mesh;
  auto anchors = choose_parameter(get_parameter(np, internal_np::anchors), CGAL::Emptyset_iterator());
  auto triangles = choose_parameter(get_parameter(np, internal_np::triangles), CGAL::Emptyset_iterator());
  auto anchor_vertices = choose_parameter(get_parameter(np, internal_np::anchor_vertices), CGAL::Emptyset_iterator());
  for(std::size_t v = 0; v < w.number_of_vertices(); ++v) {
    *anchors++ = w.point[v];
    *anchor_vertices++ = a.input_vertices[w.input[v]];
  }
  for(std::size_t f = 0; f < w.number_of_faces(); ++f)
    *triangles++ = std::array<std::size_t, 3>{{w.corner_vertex[3 * f], w.corner_vertex[3 * f + 1],
                                               w.corner_vertex[3 * f + 2]}};
  return internal::is_valid_approximation(a);
}

/*!
\ingroup PkgGaussianSphereSamplingRef

\brief approximates `tm` as `approximate_triangle_mesh(tm, np)` does and writes
the result into `output`, which is cleared first. The property maps of a
`Surface_mesh`, a `Polyhedron_3` or an OpenMesh mesh are kept (without their
values), so that one of them may receive the points (`vertex_point_map` of
`np_out`).

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
\tparam TriangleMesh a model of `FaceListGraph`
\tparam OutputMesh a model of `MutableFaceGraph`
\tparam NamedParameters a sequence of <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">Named Parameters</a>
\tparam NamedParametersOut a sequence of <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">Named Parameters</a>

\param tm the input triangle mesh, as for `approximate_triangle_mesh()`
\param output the mesh that receives the approximation; it may not be `tm`
\param np an optional sequence of the named parameters of
`approximate_triangle_mesh()`: `gauss_sphere_level`, `max_normal_deviation`,
`number_of_iterations`, `min_removed_fraction`, `merge_single_face_partitions`,
`target_number_of_vertices`, `max_error`, `flip_edges`, `random_seed`, `visitor`, `verbose_level`,
`vertex_point_map` and `geom_traits`, with the same meanings and defaults
(`anchors`, `triangles` and `anchor_vertices` are ignored)
\param np_out an optional sequence of named parameters among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map that receives the points of the vertices of `output`}
    \cgalParamType{a model of `WritablePropertyMap` with `boost::graph_traits<OutputMesh>::%vertex_descriptor`
                   as key type and a point type that the input's points convert to as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, output)`}
    \cgalParamExtra{The points are the input's, and written exactly where the map stores them in
                    the same precision. CGAL 5.5's default map of an OpenMesh mesh does not: it
                    rounds each coordinate to `float`, whatever the mesh's point type; give a map
                    that writes the mesh's own point type to keep the coordinates.}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns `true` if `output` is a valid, 2-manifold, oriented triangle mesh with
no non-manifold vertex.

\throws std::invalid_argument as `approximate_triangle_mesh()`; `output` is then
left unchanged.

\cgalHeading{Complexity}
That of `approximate_triangle_mesh()`, plus a copy of the output.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag,
          typename TriangleMesh,
          typename OutputMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS,
          typename CGAL_NP_TEMPLATE_PARAMETERS_1>
bool approximate_triangle_mesh_into(const TriangleMesh& tm, OutputMesh& output,
                                    const CGAL_NP_CLASS& np = parameters::default_values(),
                                    const CGAL_NP_CLASS_1& np_out = parameters::default_values())
{
  const auto a = internal::approximate<ConcurrencyTag>(tm, np);
  const auto& w = a.mesh;
  std::vector<typename std::decay_t<decltype(w)>::Point_3> points(w.point.begin(), w.point.end());
  std::vector<std::array<std::size_t, 3>> triangles(w.number_of_faces());
  for(std::size_t f = 0; f < triangles.size(); ++f)
    triangles[f] = {{w.corner_vertex[3 * f], w.corner_vertex[3 * f + 1], w.corner_vertex[3 * f + 2]}};
  internal::clear_keeping_property_maps(output);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, output,
                                                              parameters::default_values(), np_out);
  return internal::is_valid_approximation(a);
}

} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_APPROXIMATE_TRIANGLE_MESH_H
