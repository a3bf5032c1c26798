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
// The error-reducing edge flips after the triangulation, in both modes: the
// output vertices are chosen, and flipping the diagonal of two faces changes
// only which of them are joined, so a flip that brings the surface closer to
// the input it covers is a free gain. The input is sampled at its vertices and
// face centroids; each sample is given to one output face, the nearest among
// the faces around the output vertex nearest to it along the input's edges
// (and the farthest sample of each face to the nearest face in space). A
// flip is made when the samples of its two faces get a lower sum of distances
// and no higher maximum, and its new diagonal is no farther from the input,
// until no flip improves.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FLIP_EDGES_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FLIP_EDGES_H

#include <CGAL/Gaussian_sphere_sampling/internal/Collapse_engine.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Face_grid.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Input_surface.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Vec3.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parallel_for.h>
#include <CGAL/Gaussian_sphere_sampling/internal/repair_self_intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <initializer_list>
#include <limits>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

struct Flip_statistics
{
  std::size_t flips = 0;
  std::size_t repair_rounds = 0;
  double sum_before = 0, sum_after = 0;  // of the distances of the input samples to their faces
};

template <typename ConcurrencyTag, typename Point>
class Edge_flipper
{
public:
  // `out` is the output working mesh (out.input[v] is the input number of its
  // vertex v), `surface` the input working mesh, numbered by input number.
  Edge_flipper(Working_mesh<Point>& out, const Input_surface<Point>& surface, const std::vector<char>& frozen,
               const Collapse_bounds& bounds = Collapse_bounds())
    : m_(out), in_(surface.mesh()), surface_(surface), frozen_(frozen), n_(Index(in_.number_of_vertices()))
  {
    fold_cosine_ = std::cos(bounds.max_fold_degrees * 3.14159265358979323846 / 180);
    min_sine_ = bounds.min_sine;
    for(const Point& p : m_.point)
      point_.push_back(to_vec3(p));
    assign(in_);
  }

  const Large_array<char>& changed() const { return changed_; }

  Flip_statistics run()
  {
    Flip_statistics stats;
    for(double d : distance_)
      stats.sum_before += d;
    std::deque<Index> queue;
    Large_array<char> queued(m_.corner_vertex.size(), 0);
    auto push = [&](Index c) {
      const Index o = m_.opposite[c];
      if(o == nil || m_.feature[c])
        return;
      const Index e = (std::min)(c, o);
      if(!queued[e]) {
        queued[e] = 1;
        queue.push_back(e);
      }
    };
    for(Index c = 0; c < m_.corner_vertex.size(); ++c)
      push(c);
    while(!queue.empty()) {
      const Index c = queue.front();
      queue.pop_front();
      queued[c] = 0;
      if(m_.opposite[c] == nil || m_.feature[c] || !try_flip(c))
        continue;
      ++stats.flips;
      const Index o = m_.opposite[c];
      for(Index k : {next_corner(c), prev_corner(c), next_corner(o), prev_corner(o)})
        push(k);
    }
    for(double d : distance_)
      stats.sum_after += d;
    return stats;
  }

private:
  const Vec3& P(Index v) const { return point_[v]; }
  Vec3 input_point(Index i) const { return to_vec3(in_.point[i]); }
  // The input sample i: vertex i, or for i >= n_ the centroid of face i - n_.
  // Computed where it is read rather than stored: an array of the samples
  // was, on 4.8 million faces, the largest allocation of the whole call.
  Vec3 sample(Index i) const
  {
    if(i < n_)
      return input_point(i);
    Vec3 centroid{{0, 0, 0}};
    for(Index k = 0; k < 3; ++k) {
      const Vec3 p = input_point(in_.corner_vertex[3 * (i - n_) + k]);
      for(int x = 0; x < 3; ++x)
        centroid[x] += p[x] / 3;
    }
    return centroid;
  }
  Vec3 normal(Index a, Index b, Index c) const { return cross3(sub3(P(b), P(a)), sub3(P(c), P(a))); }
  double distance_to_face(Index i, Index f) const
  {
    return point_triangle_distance(sample(i), P(m_.corner_vertex[3 * f]), P(m_.corner_vertex[3 * f + 1]),
                                   P(m_.corner_vertex[3 * f + 2]));
  }

  // Each input vertex goes to the nearest face of the two rings of faces
  // around the output vertex that a breadth-first search of the input's edges
  // from all output vertices at once reaches it from. The nearest face of the
  // whole output is nearly always among them (with one ring only, flips on
  // fandisk raised the true distances of the vertices given to other faces),
  // and a flip raises no true distance of the vertices given to other faces.
  void assign(const Working_mesh<Point>& in)
  {
    const std::size_t n = in.number_of_vertices();
    Large_array<Index> source(n, nil);
    std::vector<Index> queue;
    queue.reserve(n);
    for(Index v = 0; v < m_.number_of_vertices(); ++v)
      if(m_.vertex_corner[v] != nil) {
        source[m_.input[v]] = v;
        queue.push_back(Index(m_.input[v]));
      }
    // The search runs all over the input: what the vertices a few places
    // ahead in the queue will read is fetched now, their first corner, then
    // that corner's face and its twin.
    constexpr std::size_t ahead = 8;
    for(std::size_t k = 0; k < queue.size(); ++k) {
      const Index i = queue[k];
      if(k + 2 * ahead < queue.size())
        prefetch(&in.vertex_corner[queue[k + 2 * ahead]]);
      if(k + ahead < queue.size()) {
        const Index c = in.vertex_corner[queue[k + ahead]];
        if(c != nil) {
          prefetch(&in.corner_vertex[c]);
          prefetch(&in.opposite[c]);
        }
      }
      in.for_each_neighbor(i, [&](Index j, Index) {
        if(source[j] == nil) {
          source[j] = source[i];
          queue.push_back(j);
        }
      });
    }
    // The two rings of each output vertex, made once, each face with its
    // rank in the order of the search (the nearest face is the first of that
    // order at the least distance). The faces at the vertex come first: the
    // nearest is most often among them, and the faces farther than it are
    // then passed over below.
    struct Ring_face
    {
      Index face, rank;
    };
    std::vector<std::vector<Ring_face>> rings(m_.number_of_vertices());
    Large_array<Index> seen(m_.number_of_faces(), nil);
    std::vector<Ring_face> outer;
    for(Index v = 0; v < m_.number_of_vertices(); ++v) {
      if(m_.vertex_corner[v] == nil)
        continue;
      outer.clear();
      Index rank = 0;
      auto add = [&](Index c) {
        const Index f = face_of(c);
        if(seen[f] != v) {
          seen[f] = v;
          const Index* corner = &m_.corner_vertex[3 * f];
          (corner[0] == v || corner[1] == v || corner[2] == v ? rings[v] : outer).push_back({f, rank});
          ++rank;
        }
      };
      m_.for_each_neighbor(v, [&](Index w, Index) { m_.for_each_corner_around(w, add); });
      rings[v].insert(rings[v].end(), outer.begin(), outer.end());
    }
    // Two lower bounds of the distance to each face, by which most faces of
    // a ring are passed over without the exact distance: the distance to a
    // ball around it (its centroid and the distance to its farthest corner),
    // and the distance to its plane (its unit normal, and the centroid's
    // offset from the plane). A face farther than the best distance so far
    // is not chosen, so that the choice is the same.
    struct Bounds
    {
      Vec3 centroid;
      double radius;
      Vec3 normal;
      double offset;
    };
    Large_array<Bounds> bounds(m_.number_of_faces());
    for(Index f = 0; f < m_.number_of_faces(); ++f) {
      if(m_.face_removed[f])
        continue;
      const Vec3 &a = P(m_.corner_vertex[3 * f]), &b = P(m_.corner_vertex[3 * f + 1]), &c = P(m_.corner_vertex[3 * f + 2]);
      Bounds& x = bounds[f];
      x.centroid = {{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}};
      const Vec3 ga = sub3(a, x.centroid), gb = sub3(b, x.centroid), gc = sub3(c, x.centroid);
      x.radius = std::sqrt((std::max)({dot3(ga, ga), dot3(gb, gb), dot3(gc, gc)}));
      const Vec3 n = cross3(sub3(b, a), sub3(c, a));
      const double l = std::sqrt(dot3(n, n));
      x.normal = l > 0 ? Vec3{{n[0] / l, n[1] / l, n[2] / l}} : Vec3{{0, 0, 0}};  // no bound from a degenerate face
      x.offset = -dot3(x.normal, ga);
    }
    // The input is sampled at its vertices and at the centroids of its faces
    // (numbered n + g): with the vertices alone, the flips of the outputs
    // that keep most of the input vertices, whose faces cover one input
    // vertex or none, raised the Hausdorff distance (armadillo at 80 % of
    // its vertices: 0.062 -> 0.070 % of the diagonal). The centroids are
    // left out of the outputs of fewer than a twentieth of the input's
    // vertices, whose faces cover dozens of input vertices each: on CGAL's 11
    // meshes, none of the 22 outputs at 1 and 3 % changed without them, where
    // camel's at 18 % did (Hausdorff distance 0.21 -> 0.32 %); on the
    // subdivided bunny to 1 % the flips took 0.27 s instead of 0.6 s.
    const std::size_t faces = 20 * m_.number_of_live_vertices() > n ? in.number_of_faces() : 0;
    source.resize(n + faces, nil);
    for(Index g = 0; g < faces; ++g)
      if(!in.face_removed[g])
        source[n + g] = source[in.corner_vertex[3 * g]];
    face_points_.assign(m_.number_of_faces(), {});
    distance_.assign(n + faces, 0);
    changed_.assign(m_.number_of_faces(), 0);
    // The samples by output vertex (a counting sort), so that each ring and
    // the bounds of its faces are read from the cache for all the samples
    // it serves: in the input's order the rings were read all over memory,
    // and on 4.8 million faces this pass took longer than the collapses.
    // The faces' lists are then filled in the input's order, as before.
    Large_array<Index> first(m_.number_of_vertices() + 1, 0);
    for(Index i = 0; i < n + faces; ++i)
      if(source[i] != nil && !(i < n && in.vertex_corner[i] == nil))
        ++first[source[i] + 1];
      else
        source[i] = nil;  // a vertex of no face, or of a component the output lost
    for(std::size_t v = 0; v < m_.number_of_vertices(); ++v)
      first[v + 1] += first[v];
    Large_array<Index> by_source(first.back());
    {
      Large_array<Index> fill(first.begin(), first.end() - 1);
      for(Index i = 0; i < n + faces; ++i)
        if(source[i] != nil)
          by_source[fill[source[i]]++] = i;
    }
    Large_array<Index> chosen(n + faces, nil);
    // The search of each sample starts from the face chosen for the sample
    // before it of the same output vertex (neighbours in the input's order,
    // most often given the same face): with its distance as the bound from
    // the start, the other faces are passed over by their bounds alone. The
    // choice is the same, the nearest face and the first in rank among the
    // nearest, since a face is passed over only when farther than a distance
    // reached. (On the subdivided bunny, this pass was a fifth of the paper
    // mode's call.) nearest() sets `best` to that face's place in the ring
    // (on entry, the hint's, or nil) and best_distance to its distance.
    //
    // The ring of a vertex is copied, each face with its bounds and corners,
    // before its samples are searched, which then read it in place of the
    // faces' and points' arrays; and it is read in chunks: first the bounds
    // of a whole chunk against the best distance at its start, without a
    // branch, into a list of the faces they leave; then those faces, measured
    // where their bounds pass the best distance so far. Since the best
    // distance only falls, a face passed over in either step is farther than
    // the result, and the choice is the same as one face at a time. (On
    // triceratops at level 1, 31 ring faces a sample of which 2.7 measured,
    // the choice took 3.6 ms of the 6.8 ms flip pass.)
    struct Near_face
    {
      Bounds bounds;
      std::array<Vec3, 3> corners;
      Index face, rank;
    };
    auto nearest = [&](Index i, const std::vector<Near_face>& ring, Index& best, double& best_distance) {
      best_distance = 0;
      if(ring.empty())
        return;
      const Vec3 p = sample(i);
      auto distance = [&](Index j) {
        const std::array<Vec3, 3>& t = ring[j].corners;
        return point_triangle_distance(p, t[0], t[1], t[2]);
      };
      if(best == nil)
        best = 0;
      best_distance = distance(best);
      // Whether face j of the ring may be nearer than `bound` (the margins
      // cover the rounding of both sides).
      auto may_be_nearer = [&](Index j, double bound) {
        const Bounds& x = ring[j].bounds;
        const Vec3 d = sub3(p, x.centroid);
        const double reach = bound + x.radius;
        return !(dot3(d, d) > reach * reach * (1 + 1e-9)) &
               !(std::abs(dot3(x.normal, d) + x.offset) > bound * (1 + 1e-9) + 1e-9 * x.radius);
      };
      constexpr Index chunk = 32;
      std::array<Index, chunk> left;
      for(Index start = 0; start < ring.size(); start += chunk) {
        const Index end = (std::min)(Index(ring.size()), start + chunk);
        std::size_t count = 0;
        for(Index j = start; j < end; ++j) {
          left[count] = j;
          count += std::size_t(may_be_nearer(j, best_distance) & (j != best));
        }
        for(std::size_t k = 0; k < count; ++k) {
          const Index j = left[k];
          if(j == best || !may_be_nearer(j, best_distance))
            continue;
          const double d = distance(j);
          if(d < best_distance || (d == best_distance && ring[j].rank < ring[best].rank)) {
            best = j;
            best_distance = d;
          }
        }
      }
    };
    // The output vertices apart, by ranges: each writes the choices of its
    // own samples only, in the same order whatever the schedule.
    constexpr std::size_t range = 256;
    for_each_index<ConcurrencyTag>((m_.number_of_vertices() + range - 1) / range, [&](std::size_t r) {
      std::vector<Near_face> ring;
      for(std::size_t v = r * range; v < (std::min)(std::size_t(m_.number_of_vertices()), (r + 1) * range); ++v) {
        if(first[v] == first[v + 1])
          continue;
        ring.clear();
        for(const Ring_face& x : rings[v]) {
          const Index* c = &m_.corner_vertex[3 * x.face];
          ring.push_back({bounds[x.face], {{P(c[0]), P(c[1]), P(c[2])}}, x.face, x.rank});
        }
        Index best = nil;
        for(Index k = first[v]; k < first[v + 1]; ++k) {
          const Index i = by_source[k];
          nearest(i, ring, best, distance_[i]);
          chosen[i] = best == nil ? nil : ring[best].face;
        }
      }
    }, 1);
    for(Index i = 0; i < n + faces; ++i)
      if(chosen[i] != nil)
        face_points_[chosen[i]].push_back(i);
    verify_maxima();
  }

  // Where the input's edges lead a sample to an output vertex away from it
  // (long thin input faces, as fandisk's), the rings miss its nearest face,
  // and its distance is too large. The largest distance of each face is what
  // a flip may not raise: too large, it let flips take the other samples of
  // the face as far (fandisk at 10 % of its vertices: Hausdorff 0.14 -> 1.06 %
  // of the diagonal, after moves that changed which samples go where). So
  // the farthest sample of each face is searched for in space, within its
  // distance, and goes to the nearest face found (the lowest numbered among
  // the nearest; the face stays on a tie), until the farthest one of each
  // face is where it belongs. On the subdivided bunny (1.2 million faces,
  // level 2) this costs about 0.15 s of a 3.5 s call; a search for every
  // sample found 3 % of them nearer elsewhere and added 5 s.
  // The grid's cells are one mean edge of the output wide: a search reaches
  // about as far as a face's farthest sample from it, less than its edges,
  // and in cells of four edges it read a hundred faces (triceratops at level
  // 4: 49 -> 42 ms a call, medians of 15; the 1.2M-face bunny unchanged).
  void verify_maxima()
  {
    const Face_grid<Point> grid(m_, nullptr, 1);
    Large_array<char> moved(distance_.size(), 0);
    std::vector<std::size_t> order;
    for(Index f = 0; f < m_.number_of_faces(); ++f) {
      std::vector<Index>& points = face_points_[f];
      if(points.empty())
        continue;
      bool any_moved = false;
      // The samples from the farthest, the first of the list among equals
      // (the distances of those left do not change when one goes). Most
      // often the farthest stays and ends the loop: it is found by one scan,
      // and the others are sorted only once one has gone. (A new scan after
      // each loss was quadratic: on a flat grid of 980,000 faces to 100
      // vertices, where rounding sends thousands of samples of each face to
      // its neighbours, this pass took 2.8 s.)
      std::size_t first = 0;
      for(std::size_t k = 1; k < points.size(); ++k)
        if(distance_[points[k]] > distance_[points[first]])
          first = k;
      order.assign(1, first);
      for(std::size_t next = 0; next < order.size(); ++next) {
        const Index i = points[order[next]];
        double best = distance_[i];
        Index g = f;
        grid.for_each_face_near(sample(i), best, [&](Index h) {
          if(h == f)
            return;
          const double d = distance_to_face(i, h);
          if(d < best || (d == best && g != f && h < g)) {
            best = d;
            g = h;
          }
        });
        if(g == f)
          break;
        // The face it goes to has its farthest sample where it belongs
        // already, or it is checked later: this one is at its nearest face.
        distance_[i] = best;
        face_points_[g].push_back(i);
        moved[i] = 1;
        if(!any_moved) {
          any_moved = true;
          for(std::size_t k = 0; k < points.size(); ++k)
            if(k != first)
              order.push_back(k);
          std::stable_sort(order.begin() + 1, order.end(), [&](std::size_t a, std::size_t b) {
            return distance_[points[a]] > distance_[points[b]];
          });
        }
      }
      if(any_moved)
        points.erase(std::remove_if(points.begin(), points.end(), [&](Index i) {
          if(!moved[i])
            return false;
          moved[i] = 0;
          return true;
        }), points.end());
    }
  }

  // The distance from p to the input faces around the input vertices of
  // `near`: an upper bound of its distance to the input surface, and close to
  // it when one of them is near p.
  double distance_to_input(const Vec3& p, std::initializer_list<Index> near) const
  {
    double best = (std::numeric_limits<double>::infinity)();
    for(Index i : near)
      if(i != nil && in_.vertex_corner[i] != nil)
        in_.for_each_corner_around(i, [&](Index c) {
          const Index g = face_of(c);
          best = (std::min)(best, point_triangle_distance(p, input_point(in_.corner_vertex[3 * g]),
                                                          input_point(in_.corner_vertex[3 * g + 1]),
                                                          input_point(in_.corner_vertex[3 * g + 2])));
        });
    return best;
  }
  // The input vertex, among the samples given to the faces f1 and f2, nearest
  // to p.
  Index nearest_given(const Vec3& p, Index f1, Index f2) const
  {
    Index best = nil;
    double best_distance = 0;
    for(Index f : {f1, f2})
      for(Index i : face_points_[f]) {
        if(i >= in_.number_of_vertices())
          continue;  // a face centroid
        const Vec3 d = sub3(input_point(i), p);
        if(best == nil || dot3(d, d) < best_distance) {
          best = i;
          best_distance = dot3(d, d);
        }
      }
    return best;
  }
  // The largest distance to the input of the midpoint of the diagonal (x, y)
  // and of the centroids of the faces (x, y, z) and (y, x, w) around it.
  double diagonal_distance(Index x, Index y, Index z, Index w, Index f1, Index f2) const
  {
    auto mean = [&](std::initializer_list<Index> vs) {
      Vec3 r{{0, 0, 0}};
      for(Index v : vs)
        for(int k = 0; k < 3; ++k)
          r[k] += P(v)[k] / double(vs.size());
      return r;
    };
    const Index X = m_.input[x], Y = m_.input[y], Z = m_.input[z], W = m_.input[w];
    double d = 0;
    for(const Vec3& p : {mean({x, y}), mean({x, y, z}), mean({y, x, w})})
      d = (std::max)(d, distance_to_input(p, {X, Y, Z, W, nearest_given(p, f1, f2)}));
    return d;
  }

  bool edge_exists(Index x, Index y) const
  {
    bool found = false;
    m_.for_each_neighbor(x, [&](Index w, Index) { found = found || w == y; });
    return found;
  }

  static double cosine(const Vec3& p, const Vec3& q)
  {
    const double l = std::sqrt(dot3(p, p) * dot3(q, q));
    return l > 0 ? dot3(p, q) / l : 1.0;
  }
  bool folds(const Vec3& before_a, const Vec3& before_b, const Vec3& after_a, const Vec3& after_b) const
  {
    const double after = cosine(after_a, after_b);
    return after < fold_cosine_ && makes_fold(after, cosine(before_a, before_b), fold_cosine_, m_.input_fold_cosine);
  }
  Vec3 face_normal(Index f) const
  {
    return normal(m_.corner_vertex[3 * f], m_.corner_vertex[3 * f + 1], m_.corner_vertex[3 * f + 2]);
  }

  // The flip of the edge of corner c0 (a -> b in face (a, b, c)) whose twin
  // o0 is in face (b, a, d), into the faces (a, d, c) and (b, c, d).
  bool try_flip(Index c0)
  {
    const Index n1 = next_corner(c0), p1 = prev_corner(c0);
    const Index o0 = m_.opposite[c0], n2 = next_corner(o0), p2 = prev_corner(o0);
    const Index a = m_.vertex(c0), b = m_.vertex(n1), c = m_.vertex(p1), d = m_.vertex(p2);
    if(c == d || frozen_[a] || frozen_[b] || frozen_[c] || frozen_[d] || edge_exists(c, d))
      return false;
    const Index f1 = face_of(c0), f2 = face_of(o0);
    const Vec3 n_1 = normal(a, b, c), n_2 = normal(b, a, d);
    const Vec3 m_1 = normal(a, d, c), m_2 = normal(b, c, d);
    // no face reversed, none a sliver
    for(const Vec3& x : {m_1, m_2})
      if(!(dot3(x, n_1) > 0) || !(dot3(x, n_2) > 0))
        return false;
    auto sq = [&](Index x, Index y) { const Vec3 e = sub3(P(x), P(y)); return dot3(e, e); };
    if(!(std::sqrt(dot3(m_1, m_1)) > min_sine_ * (std::max)({sq(a, d), sq(d, c), sq(c, a)})) ||
       !(std::sqrt(dot3(m_2, m_2)) > min_sine_ * (std::max)({sq(b, c), sq(c, d), sq(d, b)})))
      return false;
    // no fold made, against each other and against the four faces around
    if(folds(n_1, n_2, m_1, m_2))
      return false;
    auto outer = [&](Index k, const Vec3& before, const Vec3& after) {
      const Index o = m_.opposite[k];
      if(o == nil)
        return false;
      const Vec3 g = face_normal(face_of(o));
      return folds(before, g, after, g);
    };
    if(outer(n2, n_2, m_1) || outer(p1, n_1, m_1) || outer(n1, n_1, m_2) || outer(p2, n_2, m_2))
      return false;
    // the distances of the input vertices of the two faces, before and after
    const Vec3 &A = P(a), &B = P(b), &C = P(c), &D = P(d);
    double before = 0, before_max = 0, after = 0, after_max = 0;
    for(Index f : {f1, f2})
      for(Index i : face_points_[f]) {
        before += distance_[i];
        before_max = (std::max)(before_max, distance_[i]);
      }
    // strictly lower by more than rounding, so that no sequence of flips
    // cycles; the partial sum and maximum only grow, so a flip is refused as
    // soon as they pass the bounds, before most distances are computed
    const double bound = before * (1 - 1e-9);
    moved_.clear();
    for(Index f : {f1, f2})
      for(Index i : face_points_[f]) {
        const Vec3 q = sample(i);
        const double x = point_triangle_distance(q, A, D, C), y = point_triangle_distance(q, B, C, D);
        after += (std::min)(x, y);
        after_max = (std::max)(after_max, (std::min)(x, y));
        if(!(after < bound) || after_max > before_max)
          return false;
        moved_.push_back({i, x <= y ? 0 : 1, (std::min)(x, y)});
      }
    if(!(after < bound))
      return false;  // no input sample at all
    // The other way round, the surface to the input: a flip may bring the
    // surface nearer to the few input vertices under it while its new
    // diagonal cuts across a concave region or between two sheets. Without
    // this check the flips raised the Hausdorff distance of the 10 % and finer
    // outputs up to 4.3 times (triceratops at 80 % of its vertices).
    if(diagonal_distance(c, d, a, b, f1, f2) > (std::max)(diagonal_distance(a, b, c, d, f1, f2), before_max))
      return false;
    // No new face against the input under it, as the contractions keep
    // (Input_surface.h): last, since it is the costliest test and few flips
    // reach it.
    if(surface_.points_against(m_, a, d, c) || surface_.points_against(m_, b, c, d))
      return false;

    const Index A_ = m_.opposite[n1], C_ = m_.opposite[n2];
    const char feature_A = m_.feature[n1], feature_C = m_.feature[n2];
    m_.corner_vertex[n1] = d;
    m_.corner_vertex[n2] = c;
    auto link = [&](Index x, Index y, char feature) {
      m_.opposite[x] = y;
      m_.feature[x] = feature;
      if(y != nil) {
        m_.opposite[y] = x;
        m_.feature[y] = feature;
      }
    };
    link(c0, C_, feature_C);  // a -> d
    link(o0, A_, feature_A);  // b -> c
    link(n1, n2, 0);          // d -> c and c -> d
    m_.vertex_corner[a] = c0;
    m_.vertex_corner[b] = o0;
    m_.vertex_corner[c] = p1;
    m_.vertex_corner[d] = p2;
    face_points_[f1].clear();
    face_points_[f2].clear();
    for(const Moved& x : moved_) {
      face_points_[x.face == 0 ? f1 : f2].push_back(x.i);
      distance_[x.i] = x.distance;
    }
    changed_[f1] = changed_[f2] = 1;
    return true;
  }

  struct Moved
  {
    Index i;
    int face;
    double distance;
  };

  Working_mesh<Point>& m_;
  const Working_mesh<Point>& in_;
  const Input_surface<Point>& surface_;
  const std::vector<char>& frozen_;
  const Index n_;  // the number of input vertices
  Large_array<Vec3> point_;
  std::vector<std::vector<Index>> face_points_;
  Large_array<double> distance_;
  Large_array<char> changed_;
  std::vector<Moved> moved_;
  double fold_cosine_, min_sine_;
};

// The flip pass on `out`, the output working mesh, against `in`, the input
// one; where flips made the output intersect itself, the vertices of the
// faces involved are frozen and the pass redone from the unflipped mesh.
template <typename ConcurrencyTag, typename Point>
Flip_statistics flip_edges(Working_mesh<Point>& out, const Input_surface<Point>& in)
{
  const Working_mesh<Point> unflipped = out;
  std::vector<char> frozen(out.number_of_vertices(), 0);
  std::size_t rounds = 0;
  for(;;) {
    Edge_flipper<ConcurrencyTag, Point> flipper(out, in, frozen);
    Flip_statistics stats = flipper.run();
    const Large_array<char>& changed = flipper.changed();
    const std::vector<Index> corners =
      stats.flips == 0 ? std::vector<Index>()
                       : vertices_of_new_intersections<ConcurrencyTag>(out, [&](Index f) { return changed[f] != 0; });
    std::size_t added = 0;
    for(Index v : corners)
      if(!frozen[v]) {
        frozen[v] = 1;
        ++added;
      }
    stats.repair_rounds = rounds;
    if(corners.empty())
      return stats;
    // Among them are the vertices of a flipped face, so that freezing them
    // forbids at least one flip made: the rounds end.
    ++rounds;
    out = unflipped;
    if(added == 0) {
      stats.flips = 0;
      stats.sum_after = stats.sum_before;
      stats.repair_rounds = rounds;
      return stats;
    }
  }
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FLIP_EDGES_H
