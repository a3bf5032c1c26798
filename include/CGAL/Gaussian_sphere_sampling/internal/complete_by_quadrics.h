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
// The error-driven mode, the collapse engine's second ordering policy: the
// Gauss sphere gives the skeleton (select_skeleton.h), which is kept, and the
// other vertices are removed by half-edge collapses in the order of a plane
// quadric error, down to a vertex count or up to an error bound.
// Each collapse v -> u keeps u's point, so the output vertices are input
// vertices, bit for bit, as in the paper's mode.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_COMPLETE_BY_QUADRICS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_COMPLETE_BY_QUADRICS_H

#include <CGAL/Gaussian_sphere_sampling/internal/Collapse_engine.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Input_surface.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Vec3.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Vertex_heap.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/repair_self_intersections.h>

#include <CGAL/Real_timer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// A plane quadric, the sum of weight * (signed distance to a plane)^2 over
// planes gathered at one vertex, in a frame at that vertex's point o: at
// y = x - o, the form y.A.y + 2 b.y + c (A symmetric); and the area that its
// face planes carry. In float, 44 bytes instead of 88: on the subdivided bunny
// (1.2 million faces) to 1 % of its vertices, the quadrics were 53 MB of
// fresh pages, paged in at about 1.8 ms a MB, and the coarse passes read two
// cache lines of them for each collapse tried; the call took 2.005 -> 1.900 s
// (medians of 5 in turn). Of the error-driven report's 55 outputs of CGAL's
// meshes, 7 changed (fandisk 4, Hausdorff distance lower in 2, higher in 2;
// lion 3, the same), where costs tie to within the rounding.
// Why the frame at the vertex: the terms are then of the size of the
// distances near the vertex, and a float keeps the cost's relative
// precision. In a frame at the mesh's origin they would be of the size of
// the squared coordinates, and the small costs would be lost in their
// cancellation (which double precision survives, float does not).
struct Quadric
{
  float xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;  // A
  float x = 0, y = 0, z = 0;                              // b
  float c = 0;                                            // the value at o
  float area = 0;

  // A plane through o, of unit normal n.
  void add_plane_through_origin(double nx, double ny, double nz, double weight)
  {
    xx += float(weight * nx * nx); xy += float(weight * nx * ny); xz += float(weight * nx * nz);
    yy += float(weight * ny * ny); yz += float(weight * ny * nz); zz += float(weight * nz * nz);
  }
};

// A quadric in double precision with its frame's origin, for the points it
// is measured at.
struct Quadric_form
{
  double xx, xy, xz, yy, yz, zz, x, y, z, c, area;
  Vec3 o;

  Quadric_form(const Quadric& q, const Vec3& origin)
    : xx(q.xx), xy(q.xy), xz(q.xz), yy(q.yy), yz(q.yz), zz(q.zz), x(q.x), y(q.y), z(q.z), c(q.c), area(q.area),
      o(origin)
  {}
  // The sum of weighted squared distances from p to the planes.
  double operator()(const Vec3& p) const
  {
    const double dx = p[0] - o[0], dy = p[1] - o[1], dz = p[2] - o[2];
    const double e = xx * dx * dx + yy * dy * dy + zz * dz * dz + 2 * (xy * dx * dy + xz * dx * dz + yz * dy * dz) +
                     2 * (x * dx + y * dy + z * dz) + c;
    return (std::max)(e, 0.0);  // rounding may take a sum of squares below zero
  }
  // The cost of moving the vertex to p, which orders the collapses: the mean
  // squared distance to the planes, their sum divided by their area, as
  // meshoptimizer orders its collapses. With the converged skeleton
  // (select_skeleton.h) and no flips, over the 21 pairs with meshoptimizer
  // there, the median Hausdorff distance was 0.90x meshoptimizer's with this
  // cost and 0.92x with the area-weighted sum of Garland and Heckbert (which
  // the old skeleton of one classification preferred); with nothing locked,
  // 0.86x and 1.00x. The sum keeps the small faces of fine regions
  // collapsing first, whatever their curvature.
  double cost(const Vec3& p) const
  {
    const double e = (*this)(p);
    return area > 0 ? e / area : e;
  }
  // Adds these planes to `into`, the quadric of the vertex at `at`, in its frame.
  void add_to(Quadric& into, const Vec3& at) const
  {
    const double dx = at[0] - o[0], dy = at[1] - o[1], dz = at[2] - o[2];
    into.xx = float(into.xx + xx); into.xy = float(into.xy + xy); into.xz = float(into.xz + xz);
    into.yy = float(into.yy + yy); into.yz = float(into.yz + yz); into.zz = float(into.zz + zz);
    // b + A.d, and the value at the new origin
    into.x = float(into.x + x + xx * dx + xy * dy + xz * dz);
    into.y = float(into.y + y + xy * dx + yy * dy + yz * dz);
    into.z = float(into.z + z + xz * dx + yz * dy + zz * dz);
    into.c = float(into.c + (*this)(at));
    into.area = float(into.area + area);
  }
};

// Fetches both cache lines that a quadric (44 bytes) may span ahead of its
// reading.
inline void prefetch_quadric(const Quadric& x)
{
  prefetch(&x);
  prefetch(reinterpret_cast<const char*>(&x + 1) - 1);
}

// The quadric of each vertex of m: the planes of its faces weighted by their
// area, and through each boundary edge a plane perpendicular to
// the face, weighted by the edge's squared length, so that moving such an
// edge away from its line costs as much as a face of its size. (Each plane
// goes through the vertex, in its frame: b and c are zero.)
template <typename Point>
Large_array<Quadric> vertex_quadrics(const Working_mesh<Point>& m)
{
  Large_array<Quadric> q(m.number_of_vertices());
  auto P = [&](Index v) { return to_vec3(m.point[v]); };
  for(Index f = 0; f < m.number_of_faces(); ++f) {
    if(m.face_removed[f])
      continue;
    const Vec3 a = P(m.corner_vertex[3 * f]), b = P(m.corner_vertex[3 * f + 1]), c = P(m.corner_vertex[3 * f + 2]);
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
    if(!(length > 0))
      continue;  // a degenerate face has no plane
    nx /= length;
    ny /= length;
    nz /= length;
    const double area = length / 2;
    for(Index k = 0; k < 3; ++k) {
      Quadric& x = q[m.corner_vertex[3 * f + k]];
      x.add_plane_through_origin(nx, ny, nz, area);
      x.area += float(area);
    }
    for(Index k = 0; k < 3; ++k) {
      const Index c0 = 3 * f + k;
      if(!m.is_border(c0))
        continue;
      const Vec3 p = P(m.vertex(c0)), r = P(m.target(c0));
      const double ex = r[0] - p[0], ey = r[1] - p[1], ez = r[2] - p[2];
      double px = ey * nz - ez * ny, py = ez * nx - ex * nz, pz = ex * ny - ey * nx;
      const double pl = std::sqrt(px * px + py * py + pz * pz);
      if(!(pl > 0))
        continue;
      px /= pl;
      py /= pl;
      pz /= pl;
      const double weight = ex * ex + ey * ey + ez * ez;
      q[m.vertex(c0)].add_plane_through_origin(px, py, pz, weight);
      q[m.target(c0)].add_plane_through_origin(px, py, pz, weight);
    }
  }
  return q;
}

// The cost (Quadric_form::cost()) of moving vertex v of m, of quadric q, to p.
template <typename Point>
double quadric_cost(const Quadric& q, const Working_mesh<Point>& m, Index v, const Point& p)
{
  return Quadric_form(q, to_vec3(m.point[v])).cost(to_vec3(p));
}

// The error of moving vertex v of m, of quadric q, to p, in mesh units: the
// area-weighted root mean square distance from p to the planes of the input
// faces gathered into q (constraint planes included in the sum, not in the
// area). It is zero for a vertex of a flat region and bounds no distance to
// the surface itself (a vertex far from every plane may be near the surface
// elsewhere and conversely).
template <typename Point>
double quadric_error(const Quadric& q, const Working_mesh<Point>& m, Index v, const Point& p)
{
  return std::sqrt(quadric_cost(q, m, v, p));
}

// u's cell gathers v's after the collapse v -> u: q[u] += q[v], in u's frame.
template <typename Point>
void merge_quadrics(Large_array<Quadric>& q, const Working_mesh<Point>& m, Index u, Index v)
{
  Quadric_form(q[v], to_vec3(m.point[v])).add_to(q[u], to_vec3(m.point[u]));
}

struct Completion_settings
{
  std::size_t target_vertices = 0;  // 0: no target
  double max_error = (std::numeric_limits<double>::infinity)();
  double max_normal_degrees = 45;   // between a face and the input face it descends from
  // When the collapses stop above the target, they are redone with the
  // skeleton's vertices unlocked (complete_by_quadrics()).
  bool release_skeleton = false;
  // The coarse passes of collapse_by_quadrics(): on a mesh of more than
  // pass_min_vertices live vertices, while more than pass_factor times the
  // target remain. 0: the exact order from the start.
  std::size_t pass_factor = 4;
  std::size_t pass_min_vertices = 100000;
};

struct Completion_statistics
{
  std::size_t collapses = 0;
  std::size_t passes = 0, pass_collapses = 0;  // of the coarse passes, counted in `collapses` too
  std::size_t moved = 0;           // by move_to_best_cell_vertices()
  std::size_t vertices = 0;        // after the completion
  std::size_t repair_rounds = 0;
  bool target_reached = true;
  bool error_bound_met = false;    // a collapse was refused for an error above settings.max_error
  bool skeleton_released = false;
  double seconds_collapses = 0, seconds_repair = 0;
};

// What `locked` holds of a vertex in the error-driven mode.
enum Lock : char { unlocked = 0, in_skeleton = 1, kept_by_repair = 2 };

// The collapses of the error-driven mode on m (the input working mesh), the
// vertices of `locked` kept, in the order of quadric_cost() (on a large mesh,
// after coarse passes in an order close to it: settings.pass_factor). Stops when
// settings.target_vertices remain or when no valid collapse is left whose
// quadric_error() is within settings.max_error (a vertex of `locked` whose
// mark is not `unlocked` is never removed).
// Works on m in place and does not compact it; q, the vertices' quadrics,
// becomes that of the cells (each live vertex's, gathered from the vertices
// collapsed into it).
template <typename Point>
Completion_statistics collapse_by_quadrics(Collapse_engine<Point>& engine, Large_array<Quadric>& q,
                                           const std::vector<char>& locked, const Completion_settings& settings)
{
  Working_mesh<Point>& m = engine.mesh();
  const std::size_t n = m.number_of_vertices();
  Completion_statistics stats;
  // What the loop reads of each vertex, in one place so that a visit costs
  // one cache line: its current target and that target's rank among
  // find_candidates() (0 until a collapse into it fails), the collapse that
  // last saw it in a ring (below), two flags read once: locked, and on
  // the boundary, which collapses along the boundary do not change; and,
  // in the coarse passes, whether a collapse of the last pass may have
  // changed its best target.
  struct State
  {
    Index target = nil, rank = 0, seen = 0;
    char locked = 0, on_boundary = 0, changed = 1;
  };
  Large_array<State> state(n);
  for(Index v = 0; v < n; ++v)
    state[v].locked = locked[v];
  for(Index c = 0; c < m.corner_vertex.size(); ++c)
    if(!m.face_removed[face_of(c)] && m.is_border(c)) {
      state[m.vertex(c)].on_boundary = 1;
      state[m.target(c)].on_boundary = 1;
    }
  std::size_t live = m.number_of_live_vertices();

  // Each vertex is in the heap at most once, with the cost of its target.
  // The target is kept with it, so that a pop finds it without ranking the
  // neighbours again.
  Vertex_heap<> heap(n);
  std::vector<std::pair<double, Index>> candidates;
  auto allowed = [&](Index v, Index c) { return !state[v].on_boundary || m.is_border(c); };
  // The targets v may collapse into, by increasing error: a boundary vertex
  // only along its boundary, so that boundaries stay boundaries.
  auto find_candidates = [&](Index v) {
    candidates.clear();
    const Quadric_form qv(q[v], to_vec3(m.point[v]));
    m.for_each_neighbor(v, [&](Index u, Index c) {
      if(allowed(v, c))
        candidates.emplace_back(qv.cost(to_vec3(m.point[u])), u);
    });
    std::sort(candidates.begin(), candidates.end());
  };
  // The best target of v (the first of find_candidates(), ties to the lower
  // number as the sort has them) and its cost; nil if it has none.
  auto best_target = [&](Index v) {
    double best = (std::numeric_limits<double>::infinity)();
    Index best_u = nil;
    const Quadric_form qv(q[v], to_vec3(m.point[v]));
    m.for_each_neighbor(v, [&](Index u, Index c) {
      if(!allowed(v, c))
        return;
      const double cost = qv.cost(to_vec3(m.point[u]));
      if(cost < best || (cost == best && u < best_u)) {
        best = cost;
        best_u = u;
      }
    });
    return std::make_pair(best, best_u);
  };
  // v at its best target, or out of the heap if it has none.
  auto update = [&](Index v) {
    State& s = state[v];
    if(s.locked || m.vertex_corner[v] == nil || !engine.may_remove(v)) {
      heap.remove(v);
      return;
    }
    const std::pair<double, Index> best = best_target(v);
    if(best.second == nil) {
      heap.remove(v);
      return;
    }
    s.rank = 0;
    s.target = best.second;
    heap.set(v, best.first);
  };
  const std::size_t target = settings.target_vertices;
  const bool bounded_error = settings.max_error < (std::numeric_limits<double>::infinity)();
  // The coarse passes, while many more vertices remain than the target. In
  // the order of the heap, each collapse is a cache miss or more, the next
  // one being anywhere on the mesh: on the subdivided bunny (1.2 million
  // faces) to 1 % of its vertices, the collapses took 1.3 s, 2 us each, most
  // of it waiting for the first corners of the ring of v. A pass instead
  // takes each vertex at its best target, keeps those whose cost is within
  // 1.5 times that of the collapse halfway to the pass's goal (as
  // meshoptimizer bounds its passes), and tries them by classes of cost
  // (zero, then within 1/8, 1/4, 1/2 and all of the bound) and, in each
  // class, by vertex number, that is along the Morton order of the mesh
  // (sort_spatially()): 0.6 us a collapse. An entry whose vertex or target
  // a collapse of the pass removed or went into waits for the next pass.
  // (The cost of an entry into a vertex that took a collapse is still exact,
  // the target's point being the same; but taking such entries in the same
  // pass, as stars of collapses into one vertex, gave 1.09 times the
  // Hausdorff distance in geometric mean on the 12 outputs below, higher in
  // 8, for passes no faster in measure.)
  // On four Loop-subdivided meshes of 180,000 to 600,000 vertices (bunny00,
  // armadillo, fandisk, triceratops) at 0.3, 1 and 3 % of their vertices,
  // passes down to 4 times the target gave 0.91 times the exact order's
  // Hausdorff distance in geometric mean (0.67 to 1.29), 0.99 times its mean
  // distance, in 0.49 times its time (passes down to 16 times the target and
  // no lower than 100,000 vertices: 0.95, 0.67 to 1.36, 1.00, in 0.68).
  // Only on large meshes: on CGAL's 11 meshes (at most 38,000 vertices) at
  // the error-driven report's 55 targets, passes down to 4, 8 or 16 times
  // the target gave 1.08, 1.02 and 1.04 times the Hausdorff distance of the
  // exact order in geometric mean, and up to 3.2, 2.0 and 2.4 times on one
  // output; pass_min_vertices is above their sizes, and their outputs are
  // the exact order's.
  const std::size_t pass_until = settings.pass_factor * target;
  if(target != 0 && settings.pass_factor != 0 && live > settings.pass_min_vertices) {
    struct Entry
    {
      double cost;
      Index v, u;
    };
    constexpr int classes = 5;  // the cost 0 (class 0), then 1/8, 1/4, 1/2 and 1 of the bound
    // The entries are gathered from the vertices, by class, without a
    // first array of them all: 16 bytes a vertex less of fresh pages (no
    // change of the whole call's time could be measured).
    Large_array<Entry> order;
    Large_array<double> costs;
    Large_array<double> pass_cost(n);  // of the best target, state[v].target, of each vertex
    costs.reserve(live);  // grown by doubling, the first pass's were copied and paged in twice
    Index pass = 0;
    while(live > pass_until) {
      ++pass;
      costs.clear();
      // The best target of a vertex depends on its quadric, its neighbours
      // and which of its edges are on the boundary: a collapse v -> u changes
      // them for u and for the neighbours of v alone, which it marks. The
      // others keep the best target of the last pass, the same entry
      // without a search: on the subdivided bunny to 1 %, a third of the
      // vertices at the second pass, 4 to 15 % at the later ones, and the
      // searches of the passes took 0.28 s instead of 0.30 s.
      for(Index v = 0; v < n; ++v) {
        State& s = state[v];
        if(s.locked || m.vertex_corner[v] == nil)
          continue;
        if(s.changed) {
          const std::pair<double, Index> best = best_target(v);
          pass_cost[v] = best.first;
          s.target = best.second;
          s.changed = 0;
        }
        if(s.target != nil)
          costs.push_back(pass_cost[v]);
      }
      if(costs.empty())
        break;
      // The bound, from the cost at the goal of this pass: half the
      // collapses still wanted.
      const std::size_t goal = (std::min)(costs.size() - 1, (live - pass_until) / 2);
      std::nth_element(costs.begin(), costs.begin() + goal, costs.end());
      const double bound = 1.5 * costs[goal];
      auto class_of = [&](double cost) {
        if(!(cost > 0))
          return 0;
        if(cost > bound)
          return -1;
        return classes - 1 - (std::min)(std::ilogb(bound / cost), classes - 2);
      };
      // The class of v's entry; -1 if it has none or is out of the pass.
      auto class_at = [&](Index v) {
        const State& s = state[v];
        return !s.locked && m.vertex_corner[v] != nil && s.target != nil ? class_of(pass_cost[v]) : -1;
      };
      // A counting sort by class, stable: by vertex number in each class.
      std::array<std::size_t, classes + 1> first{};
      for(Index v = 0; v < n; ++v) {
        const int k = class_at(v);
        if(k >= 0)
          ++first[k + 1];
      }
      for(int k = 0; k < classes; ++k)
        first[k + 1] += first[k];
      order.resize(first[classes]);
      for(Index v = 0; v < n; ++v) {
        const int k = class_at(v);
        if(k >= 0)
          order[first[k]++] = {pass_cost[v], v, state[v].target};
      }
      const std::size_t wanted = live - pass_until;
      std::size_t made = 0;
      for(std::size_t k = 0; k < order.size(); ++k) {
        const Entry& e = order[k];
        if(live <= pass_until)
          break;
        // What the entries a few places ahead will read, fetched now in two
        // steps (their vertices' first corners, then those corners and
        // their quadrics): in a class the entries go along the mesh but skip
        // most of it, and the walks around v and u waited for one miss after
        // the other. On the subdivided bunny to 1 %, the passes took 0.80 s
        // without, 0.73 s with (medians of 6 in turn).
        if(k + 16 < order.size()) {
          const Entry& ahead = order[k + 16];
          prefetch(&m.vertex_corner[ahead.v]);
          prefetch(&m.vertex_corner[ahead.u]);
          prefetch(&state[ahead.v]);
          prefetch(&state[ahead.u]);
        }
        if(k + 8 < order.size())
          for(Index w : {order[k + 8].v, order[k + 8].u}) {
            const Index c = m.vertex_corner[w];
            if(c != nil) {
              prefetch(&m.corner_vertex[c]);
              prefetch(&m.opposite[c]);
            }
            prefetch_quadric(q[w]);
          }
        if(bounded_error && std::sqrt(e.cost) > settings.max_error) {
          // (an infinite cost is a collapse the costs forbid, not an error)
          stats.error_bound_met = stats.error_bound_met || e.cost < (std::numeric_limits<double>::infinity)();
          continue;
        }
        State& sv = state[e.v];
        State& su = state[e.u];
        if(sv.seen == pass || su.seen == pass || m.vertex_corner[e.v] == nil || m.vertex_corner[e.u] == nil ||
           !engine.try_collapse(e.v, e.u))
          continue;
        merge_quadrics(q, m, e.u, e.v);
        sv.seen = pass;
        su.seen = pass;
        su.changed = 1;
        engine.for_each_neighbor_of_last_removed([&](Index w) { state[w].changed = 1; });
        --live;
        ++made;
      }
      stats.collapses += made;
      stats.pass_collapses += made;
      // Where the best targets are refused, the heap tries the next ones;
      // a pass would go over the whole mesh again for a few collapses.
      if(16 * made < wanted)
        break;
    }
    stats.passes = pass;
    for(State& s : state)
      s.seen = 0;  // as the loop below numbers its collapses
  }
  for(Index v = 0; v < n; ++v)
    update(v);
  // The neighbours of v before a collapse v -> u, marked with the collapse's
  // number in `seen`: after it, they are the vertices that lost v and may
  // have gained u; the other neighbours of u kept theirs.
  std::vector<Index> ring;
  Index collapse_number = 0;
  for(;;) {
    if(heap.empty() || (target != 0 && live <= target))
      break;
    const Index v = heap.top();
    const Index u = state[v].target;
    // The vertex most likely to come next, fetched while this one is tried:
    // the heap's order is all over the mesh, each pop a miss otherwise.
    const Index guess = heap.second();
    if(guess != nil) {
      prefetch(&m.vertex_corner[guess]);
      prefetch(&state[guess]);
    }
    // The further candidates of v have the same area and a higher cost, so
    // a higher error too: v waits for a change of its neighbourhood.
    // (No error is above an infinite bound, not even that of an infinite cost.)
    const double error = bounded_error ? quadric_error(q[v], m, v, m.point[u]) : 0;
    if(error > settings.max_error) {
      stats.error_bound_met = stats.error_bound_met || error < (std::numeric_limits<double>::infinity)();
      heap.remove(v);
      continue;
    }
    ring.clear();
    m.for_each_neighbor(v, [&](Index w, Index) {
      if(w != u) {
        ring.push_back(w);
        // read by the updates after the collapse, which come after the
        // engine's tests: time enough to fetch them
        prefetch(&state[w]);
        prefetch_quadric(q[w]);
        prefetch(&m.vertex_corner[w]);
      }
    });
    const bool collapsed = engine.try_collapse(v, u);
    if(guess != nil && m.vertex_corner[guess] != nil) {
      const Index c = m.vertex_corner[guess];
      prefetch(&m.corner_vertex[c]);
      prefetch(&m.opposite[c]);
      prefetch(&m.point[state[guess].target]);
    }
    if(!collapsed) {
      find_candidates(v);
      const Index next = state[v].rank + 1;
      if(next < candidates.size()) {
        state[v].rank = next;
        state[v].target = candidates[next].second;
        heap.set(v, candidates[next].first);
      } else {
        heap.remove(v);
      }
      continue;
    }
    heap.remove(v);
    merge_quadrics(q, m, u, v);
    --live;
    ++stats.collapses;
    ++collapse_number;
    // Each vertex whose neighbours or quadric changed goes back to its best
    // target at rank 0, as update() puts it; the cheaper paths below give
    // the same entry.
    update(u);
    for(Index w : ring) {
      State& s = state[w];
      s.seen = collapse_number;
      // A vertex off the boundary may go to any neighbour: if its best was
      // not v, it is the better of that and u.
      if(!s.on_boundary && s.rank == 0 && s.target != v && heap.contains(w)) {
        const double cost = quadric_cost(q[w], m, w, m.point[u]);
        const double best = heap.cost(w);
        if(cost < best || (cost == best && u < s.target)) {
          s.target = u;
          heap.set(w, cost);
        }
      } else {
        update(w);
      }
    }
    // The other neighbours of u kept their candidates: only those off their
    // best one (a failed collapse) or out of the heap need an update.
    m.for_each_neighbor(u, [&](Index w, Index) {
      const State& s = state[w];
      if(s.seen != collapse_number && !s.locked && (s.rank != 0 || !heap.contains(w)))
        update(w);
    });
  }
  stats.vertices = live;
  stats.target_reached = target == 0 ? true : live <= target;
  return stats;
}

// After the collapses, each output vertex stands for a cell: itself and the
// input vertices collapsed into it, directly or not, whose quadrics its own
// has gathered. The collapses kept the endpoint of each edge that the order
// reached first, not the cell's best; as Garland and Heckbert place a vertex
// at the minimum of its quadric, each vertex off the boundary that `movable`
// allows moves to the vertex of its cell where the cell's quadric is least,
// or to the next best ones if the engine's predicates refuse it (at most
// `tries` of them), so that the output vertices stay input vertices. One pass
// in the vertices' order; q holds the cells' quadrics (as
// collapse_by_quadrics() leaves them). Returns the number of vertices moved.
// Measured on CGAL's 11 meshes at the targets of levels 2 and 3 and of 1, 3
// and 10 % (49 outputs of the same count with and without, flips after
// both): Hausdorff distance lower in 17, higher in 2 (by at most 1.04x),
// 0.965x in geometric mean; mean distance 0.96x; median Hausdorff distance
// over meshoptimizer's 0.95 -> 0.90, over Garland and Heckbert's 1.45 -> 1.24.
template <typename Point, typename Movable>
std::size_t move_to_best_cell_vertices(Collapse_engine<Point>& engine, const Large_array<Quadric>& q,
                                       const Movable& movable, std::size_t tries = 3)
{
  const Working_mesh<Point>& m = engine.mesh();
  const std::size_t n = m.number_of_vertices();
  // The cells as lists, by the live vertex they end in.
  const Large_array<Index> cell = engine.cell_roots();
  Large_array<Index> head(n, nil), next(n, nil);
  for(Index v = 0; v < n; ++v)
    if(cell[v] != v) {
      next[v] = head[cell[v]];
      head[cell[v]] = v;
    }
  std::size_t moved = 0;
  std::vector<std::pair<double, Index>> candidates;
  std::vector<std::array<Vec3, 2>> ring;  // the points of the other two corners of each face at u
  // The largest distance from the vertices of u's cell (u among them) to the
  // faces at u, were u at x; once above `limit`, some value above it. A
  // vertex within the largest distance so far of one face cannot raise it,
  // and its other faces are not measured: most vertices are that near to the
  // first face tried (the moves of the subdivided bunny to 1 % took 0.13 s
  // with every distance measured, 0.09 s so). The answer is the same.
  auto farthest = [&](Index u, const Vec3& x, double limit) {
    double largest = -(std::numeric_limits<double>::infinity)();
    auto raise = [&](Index v) {
      const Vec3 p = to_vec3(m.point[v]);
      double nearest = (std::numeric_limits<double>::infinity)();
      for(const auto& r : ring) {
        nearest = (std::min)(nearest, point_triangle_distance(p, x, r[0], r[1]));
        if(nearest <= largest)
          return;
      }
      largest = nearest;
    };
    raise(u);
    for(Index v = head[u]; v != nil && !(largest > limit); v = next[v])
      raise(v);
    return largest;
  };
  for(Index u = 0; u < n; ++u) {
    if(head[u] == nil || m.vertex_corner[u] == nil || !movable(u) || m.is_border_vertex(u))
      continue;
    const Quadric_form qu(q[u], to_vec3(m.point[u]));
    const double here = qu.cost(qu.o);
    candidates.clear();
    for(Index w = head[u]; w != nil; w = next[w]) {
      const double cost = qu.cost(to_vec3(m.point[w]));
      if(cost < here)
        candidates.emplace_back(cost, w);
    }
    const std::size_t k = (std::min)(tries, candidates.size());
    if(k == 0)
      continue;
    std::partial_sort(candidates.begin(), candidates.begin() + k, candidates.end());
    ring.clear();
    m.for_each_corner_around(u, [&](Index c) {
      ring.push_back({{to_vec3(m.point[m.target(c)]), to_vec3(m.point[m.vertex(prev_corner(c))])}});
    });
    // The quadric's least is where the planes of the cell are nearest on the
    // whole, not where its farthest vertex is: on a cell that spans a leg of
    // elephant at 1 % of its vertices, it lies on the leg's side and the move
    // cut the leg's tip off (Hausdorff distance 6.5 -> 15.3 % of the
    // diagonal). So no move takes the faces at u farther from the farthest
    // vertex of u's cell. (The same test on the cells of u's neighbours too,
    // whose vertices the faces at u also cover, measured worse: Hausdorff
    // distance higher in 12 of 51 outputs, lower in 5.)
    const double before = farthest(u, to_vec3(m.point[u]), (std::numeric_limits<double>::infinity)());
    for(std::size_t i = 0; i < k; ++i) {
      const Index w = candidates[i].second;
      if(farthest(u, to_vec3(m.point[w]), before) <= before && engine.try_move(u, w)) {
        ++moved;
        break;
      }
    }
  }
  return moved;
}

// One error-driven pass on m, the input working mesh, with the vertices of
// `locked` kept: collapses and moves, then, where two faces of the result
// intersect or one points against `surface` (the input; no such test when
// null), the vertex of the cells of its corners nearest to the face is kept
// (marked `kept_by_repair` in `locked`, apart from the skeleton), and the
// collapses are redone from the input. Does not compact m.
template <typename ConcurrencyTag, typename Point>
Completion_statistics collapse_without_new_intersections(Working_mesh<Point>& m, std::vector<char>& locked,
                                                         const Completion_settings& settings,
                                                         const Input_surface<Point>* surface)
{
  Collapse_bounds bounds;
  bounds.max_reference_deviation_degrees = settings.max_normal_degrees;
  Completion_statistics stats;
  double seconds_repair = 0, seconds_collapses = 0;
  // A face against the input surface (Input_surface.h) or across another
  // keeps one vertex under it, not the cells of its corners: these are large
  // after quadric collapses, and keeping them held triceratops to 28 vertices
  // at 1604 (faces against the input) and knot1 to 32 vertices at 2480, more
  // than at 96 (intersections). With the vertex, on CGAL's 11 meshes at the
  // targets of levels 2 and 3 and of 1, 3 and 10 % (with the moves below):
  // knot1 at 32 gives 85 vertices, camel at 98 gives 147 (from 806),
  // triceratops at 28 gives 49 (from 57); no output intersects itself more
  // than its input or has a face against the input.
  const std::size_t rounds = contract_without_new_intersections<ConcurrencyTag>(
    m, locked, bounds, surface,
    [&](Collapse_engine<Point>& engine) {
      CGAL::Real_timer timer;  // a new one each round: start() on a running timer is a precondition violation
      timer.start();
      // m is the input here, as at each redo: its quadrics are computed
      // again rather than copied, a copy as slow as the computation.
      Large_array<Quadric> cells = vertex_quadrics(engine.mesh());
      stats = collapse_by_quadrics(engine, cells, locked, settings);
      stats.moved = move_to_best_cell_vertices(engine, cells, [&](Index v) { return locked[v] == unlocked; });
      seconds_collapses += timer.time();
    },
    seconds_repair, kept_by_repair, Repair_unit::nearest_vertex, surface != nullptr ? &surface->mesh() : nullptr);
  stats.seconds_collapses = seconds_collapses;
  stats.repair_rounds = rounds;
  stats.seconds_repair = seconds_repair;
  return stats;
}

// Where a pass stopped above its target (the validity checks kept what
// the repair needed, `stats`), another target may leave a count nearer to
// it: the collapses to fandisk's 4 vertices crossed the surface, and the
// repair kept 44, where a pass to 5 ends at 5; elephant-with-holes to 350
// kept 364, where a pass to 175 ends at 350 (its holes' boundaries hold
// them). So passes are made from `start` (the locks the last pass started
// from): one toward half the target, then toward twice the target, four
// times, and so on while such a pass could come nearer (a pass toward t
// leaves t vertices or more), then halfway between the largest target missed
// and the smallest reached above the target; at most `max_passes` of them. m
// receives the result nearest to the target in vertices (the fewer on a
// tie, the earliest among equals), and `stats` its statistics, with
// target_reached if it has no more vertices than the target, adding up the
// passes' rounds and times. Measured on CGAL's 12 meshes and b9_mesh at
// targets 1 to 280 and 1 and 3 % (156 runs; before, no search): fandisk to
// 1-4 44 -> 5, bunny00 to 1-8 17 -> 14, armadillo to 3 124 -> 89 and to 28
// 124 -> 110 (1.3 times the time), elephant-with-holes to 350 364 -> 350,
// camel to 98 139 -> 104; triceratops, elephant and knot1 at the
// error-driven report's targets make one pass for no change (about twice
// the time of those calls).
template <typename ConcurrencyTag, typename Point>
void search_other_targets(Working_mesh<Point>& m, const Working_mesh_connectivity<Point>& input,
                          const std::vector<char>& start, const Completion_settings& settings,
                          const Input_surface<Point>* surface, Completion_statistics& stats,
                          std::size_t max_passes = 8)
{
  const std::size_t target = settings.target_vertices;
  auto off = [&](std::size_t vertices) { return vertices > target ? vertices - target : target - vertices; };
  // the largest target missed, the smallest reached above the target (0: none yet)
  std::size_t missed = target, reached = 0;
  auto next_up = [&]() { return reached == 0 ? 2 * missed : missed + (reached - missed) / 2; };
  const bool down = target >= 2;
  if(!down && next_up() - target >= off(stats.vertices))
    return;
  Working_mesh_connectivity<Point> best(m, nullptr);
  Completion_statistics kept = stats, total = stats;  // the result kept; the rounds and times of all passes
  // One pass toward t, kept if nearer; whether it reached t.
  auto pass = [&](std::size_t t) {
    input.restore(m);
    std::vector<char> locked = start;
    Completion_settings other = settings;
    other.target_vertices = t;
    const Completion_statistics s = collapse_without_new_intersections<ConcurrencyTag>(m, locked, other, surface);
    total.repair_rounds += s.repair_rounds;
    total.seconds_collapses += s.seconds_collapses;
    total.seconds_repair += s.seconds_repair;
    if(off(s.vertices) < off(kept.vertices) || (off(s.vertices) == off(kept.vertices) && s.vertices < kept.vertices)) {
      kept = s;
      best = Working_mesh_connectivity<Point>(m, nullptr);
    }
    return s.target_reached;
  };
  std::size_t passes = 0;
  if(down) {
    pass(target / 2);
    ++passes;
  }
  for(; passes < max_passes; ++passes) {
    const std::size_t next = next_up();
    if(next - target >= off(kept.vertices) || next <= missed)
      break;
    (pass(next) ? reached : missed) = next;
  }
  kept.skeleton_released = stats.skeleton_released;
  kept.repair_rounds = total.repair_rounds;
  kept.seconds_collapses = total.seconds_collapses;
  kept.seconds_repair = total.seconds_repair;
  kept.target_reached = kept.vertices <= target;
  stats = kept;
  best.restore(m);
}

// The whole error-driven pass on m, the input working mesh, with the
// skeleton's vertices in `locked` (collapse_without_new_intersections());
// with settings.release_skeleton, a pass that stops above the target (or,
// with no target, that refused no collapse for its error) is redone from the
// input with nothing locked (not even what its repair kept, which that
// pass's order needed). Compacts m at the end.
// Why redone and not gone on from where the locked pass stopped: that pass
// removes every vertex it can around the skeleton first, whatever their
// errors, and the skeleton's vertices go after, into what is left. On the 14
// outputs of CGAL's 11 meshes at 1 and 3 % of their vertices that released
// the skeleton, going on gave 1.0 to 1.9 times the Hausdorff distance of the
// redo (median 1.57, mean distance 1.44) in the 9 where both reached the
// target, and the redo came nearer the target in 3 of the 5 others (elephant
// to 28: 52 vertices instead of 86; knot1 to 32: 50 instead of 76). Keeping
// the first pass's repairs in the redo held elephant at 88 vertices for 83.
template <typename ConcurrencyTag, typename Point>
Completion_statistics complete_by_quadrics(Working_mesh<Point>& m, std::vector<char> locked,
                                           const Completion_settings& settings,
                                           const Input_surface<Point>* surface = nullptr)
{
  const Working_mesh_connectivity<Point> input(m, surface != nullptr ? &surface->mesh() : nullptr);
  // Without a skeleton (an input with no crease, select_skeleton.h) the
  // redo would be the same pass again.
  const bool has_skeleton = std::find(locked.begin(), locked.end(), char(in_skeleton)) != locked.end();
  std::vector<char> start = locked;  // what the last pass started from
  Completion_statistics stats =
    collapse_without_new_intersections<ConcurrencyTag>(m, locked, settings, surface);
  // What held the collapses: the skeleton, where they stopped above the
  // target, or, with an error bound alone, where none was refused for its
  // error (the bound let go of more than the skeleton did: with an error
  // bound of 10^12, fandisk kept 65 vertices at its level-2 skeleton's
  // creases and triceratops 461, where they now have 44 and 47).
  const bool held_by_skeleton = !stats.target_reached || (settings.target_vertices == 0 && !stats.error_bound_met);
  if(settings.release_skeleton && has_skeleton && held_by_skeleton) {
    input.restore(m);
    std::fill(start.begin(), start.end(), char(unlocked));
    locked = start;
    const Completion_statistics locked_pass = stats;
    stats = collapse_without_new_intersections<ConcurrencyTag>(m, locked, settings, surface);
    stats.skeleton_released = true;
    stats.repair_rounds += locked_pass.repair_rounds;
    stats.seconds_collapses += locked_pass.seconds_collapses;
    stats.seconds_repair += locked_pass.seconds_repair;
  }
  if(settings.target_vertices > 0 && !stats.target_reached)
    search_other_targets<ConcurrencyTag>(m, input, start, settings, surface, stats);
  m.compact();
  return stats;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_COMPLETE_BY_QUADRICS_H
