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
// The one edge collapse engine of the package: half-edge collapses v -> u on
// the working mesh, where u keeps its point, so that every output vertex is an
// input vertex with its coordinates untouched. As in CGAL's
// Surface_mesh_simplification, whether a collapse may be made is two named
// predicates, and the order in which collapses are tried is the caller's
// policy (contract_partitions.h for the paper's flooding order,
// complete_by_quadrics.h for the error-driven order). The error-driven mode
// also moves a vertex onto one that was collapsed into it, tested by the same
// geometric predicate.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_COLLAPSE_ENGINE_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_COLLAPSE_ENGINE_H

#include <CGAL/Gaussian_sphere_sampling/internal/Input_surface.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Vec3.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Working_mesh.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// The geometric bounds a collapse must keep.
struct Collapse_bounds
{
  // No fold: two adjacent faces whose normals are further apart than this
  // (degrees) are made only where the faces they replace were already at
  // least as far apart, or no further apart than the input's sharpest fold
  // (Working_mesh::input_fold_cosine), so that a crease of the input may be
  // followed but no fold is made that the input does not have.
  double max_fold_degrees = 150;
  // No sliver: twice the area of a new face over its longest edge squared (the
  // sine of its smallest angle, up to a factor of two at most) stays above
  // this.
  double min_sine = 1e-6;
  // Angle (degrees) between the normal of a face after and before the
  // collapse; 90 forbids reversal only.
  double max_normal_change_degrees = 90;
  // Angle (degrees) between the normal of a face after the collapse and that
  // of the input face it stands for (Working_mesh::reference_normal): 90 keeps
  // every face from turning against that input face, which small steps of
  // less than 90 degrees each could otherwise do over many collapses. The
  // input under a face stretched far from that input face may face another
  // way: that is the engine's `surface` test.
  double max_reference_deviation_degrees = 90;
  // Angle (degrees) between the normal of a new face and its reference
  // normal beyond which the face is tested against the input at once (with
  // the engine's `surface`), its collapse refused where it points against
  // it; the others are tested once the contraction is done, and a defect
  // there redoes the contraction (repair_self_intersections.h). See
  // early_input_test_degrees() for the value the iterations use.
  double early_input_test_degrees = 60;
  // No collapse removes a vertex with more faces around it than this: a
  // collapse renames every corner of the vertex it removes, and where a cell
  // is a strip (a thin band, as a ring of one face across), each collapse of
  // the paper's order hands the fan of all the vertices collapsed before it
  // to the next, so that the collapses cost the square of the cell's length
  // (a closed band of 20,000 faces, two boundary loops: 1.3 million faces
  // renamed and tested, 0.86 s at level 2; of 60,000 faces 19 s; of 200,000
  // more than two minutes). On CGAL's 11 meshes and the 1.2M-face bunny at
  // levels 0 to 3, and in the error-driven mode, no collapse tried had more
  // than 45.
  std::size_t max_faces_around_removed_vertex = 128;
};

// The early test's angle for an iteration of tolerance `epsilon` (degrees):
// 45.6 (a cosine of 0.7), and 60 on spheres as coarse as level 0's (epsilon
// above 75 degrees, between level 1's 60 and level 0's 90). At 60 degrees,
// the subdivided bunny (1.2M faces) at level 1 redid its first iteration
// twice, for 3 large faces 50 to 58 degrees from their reference normals,
// which took the call from 1.27 s to 2.34 s; at 45.6 it redoes none, and
// levels 2 and 3 give the same outputs, the first iteration 0.005 to 0.015 s
// (1 to 2 %) slower; cosines of 0.8 and 0.9 spared no more there, and
// testing every new face at once (a walk on the input per face of every
// collapse tried) made each first iteration 0.9 s longer. At level 0, whose
// faces stray far from their slots, 45.6 refused so many collapses that the
// Hausdorff distance of 6 of CGAL's 11 meshes rose by 11 to 74 %; at level 1
// it moved by -15.5 to +4.9 %.
inline double early_input_test_degrees(double epsilon)
{
  return epsilon > 75 ? 60 : 45.573;
}

// The fold rule of the collapses and of the flips, on the cosines of the
// angle between the normals of two adjacent faces after and before a change
// (`before` infinite for faces that were not adjacent): a fold beyond the
// bound is made only where the faces had it at least as sharp, or where the
// input has one as sharp. A fold may thus stay, and sharpen up to the input's
// sharpest, not beyond: letting it grow at will turned a 172-degree fold of
// mech-holes-shark into 179.96 degrees, two faces back to back.
inline bool makes_fold(double after, double before, double bound_cosine, double input_fold_cosine)
{
  return after < bound_cosine && after < before && after < input_fold_cosine;
}

template <typename Point>
class Collapse_engine
{
  typedef typename Kernel_traits<Point>::Kernel K;
  typedef Vec3 Vec;

public:
  // `surface`: the input, which no new face far from its reference normal
  // may point against (none such test when null).
  explicit Collapse_engine(Working_mesh<Point>& m, Collapse_bounds bounds = Collapse_bounds(),
                           const Input_surface<Point>* surface = nullptr)
    : m_(m), surface_(surface), records_(std::make_shared<Records>(m))
  {
    fold_cosine_ = std::cos(bounds.max_fold_degrees * 3.14159265358979323846 / 180);
    change_cosine_ = std::cos(bounds.max_normal_change_degrees * 3.14159265358979323846 / 180);
    reference_cosine_ = std::cos(bounds.max_reference_deviation_degrees * 3.14159265358979323846 / 180);
    min_sine_ = bounds.min_sine;
    suspect_cosine_ = std::cos(bounds.early_input_test_degrees * 3.14159265358979323846 / 180);
    max_ring_ = bounds.max_faces_around_removed_vertex;
    point_to_records();
  }

  // A worker of `main`, the `worker`-th of `workers`, for the collapses of
  // cells that no collapse of another worker reads or writes about
  // (contract_partitions.h), made on another thread at the same time: the
  // same mesh, bounds and records, and scratch of its own. The stamps of its
  // marks are those of main's next ones congruent to `worker`, so that it
  // shares main's marks (the workers mark disjoint vertices). join() it to
  // main once it is done.
  Collapse_engine(const Collapse_engine& main, Index worker, Index workers)
    : m_(main.m_), surface_(main.surface_), records_(main.records_), stamp_(main.stamp_ + worker),
      stamp_step_(workers), fold_cosine_(main.fold_cosine_), change_cosine_(main.change_cosine_),
      reference_cosine_(main.reference_cosine_), min_sine_(main.min_sine_), suspect_cosine_(main.suspect_cosine_),
      max_ring_(main.max_ring_)
  {
    CGAL_precondition(worker < workers);
    point_to_records();
  }

  // Counts the collapses of a worker done, whose marks main's stamps then
  // pass.
  void join(const Collapse_engine& worker)
  {
    CGAL_precondition(worker.records_ == records_);
    stamp_ = (std::max)(stamp_, worker.stamp_);
    collapses_ += worker.collapses_;
  }

  Collapse_engine(const Collapse_engine&) = delete;
  Collapse_engine& operator=(const Collapse_engine&) = delete;

  Working_mesh<Point>& mesh() { return m_; }
  const Working_mesh<Point>& mesh() const { return m_; }
  // The vertex each removed vertex was collapsed into; nil for the others.
  const Large_array<Index>& collapsed_into() const { return records_->collapsed_into; }
  // The cell of each vertex: the vertex that it went to in the end, through
  // collapsed_into(), a live one (itself for a vertex never removed). Linear,
  // each chain walked once.
  Large_array<Index> cell_roots() const
  {
    const std::size_t n = records_->collapsed_into.size();
    Large_array<Index> root(n, nil);
    for(Index v = 0; v < n; ++v) {
      Index r = v;
      while(root[r] == nil && collapsed_into_[r] != nil)
        r = collapsed_into_[r];
      if(root[r] == nil)
        root[r] = r;
      r = root[r];
      for(Index x = v; root[x] == nil; x = collapsed_into_[x])
        root[x] = r;
    }
    return root;
  }
  // Faces whose vertices a collapse changed.
  bool changed(Index f) const { return changed_[f] != 0; }
  std::size_t collapses() const { return collapses_; }

  // The collapse v -> u: the faces of the edge, through their corners of the
  // halfedges v -> u (h0) and u -> v (h1), nil where the edge has no such face;
  // and the corners around v, read once and shared by the predicates and the
  // collapse.
  struct Edge_faces
  {
    Index v = nil, u = nil, h0 = nil, h1 = nil;
    bool v_on_border = false;
    bool exists() const { return h0 != nil || h1 != nil; }
  };

  Edge_faces edge_faces(Index v, Index u)
  {
    Edge_faces e;
    e.v = v;
    e.u = u;
    ring_.clear();
    if(m_.vertex_corner[v] == nil || m_.vertex_corner[u] == nil)
      return e;
    m_.for_each_corner_around(v, [&](Index c) {
      ring_.push_back(c);
      const Index p = prev_corner(c);
      const Index t = m_.target(c), o = m_.opposite[next_corner(c)];
      if(t == u)
        e.h0 = c;
      if(m_.vertex(p) == u)
        e.h1 = p;
      e.v_on_border = e.v_on_border || m_.opposite[c] == nil || m_.opposite[p] == nil;
      // What the geometric predicate reads of this face, scattered over
      // arrays larger than the cache: fetched now, while the topological
      // predicate runs, rather than one miss after the other later.
      prefetch(&m_.reference_normal[face_of(c)]);
      prefetch(&m_.point[t]);
      if(o != nil)
        prefetch(&m_.corner_vertex[o]);
    });
    return e;
  }

  // The link condition (the neighbours common to v and u are the apexes of the
  // edge's faces), no pinching of two boundaries into one vertex, no
  // collapse of a tetrahedron or of a lone triangle.
  bool is_collapse_topologically_valid(const Edge_faces& e)
  {
    if(!e.exists())
      return false;
    const bool inner_edge = e.h0 != nil && e.h1 != nil;
    if(!inner_edge) {
      const Index h = e.h0 != nil ? e.h0 : e.h1;
      if(m_.is_border(next_corner(h)) && m_.is_border(prev_corner(h)))
        return false;  // the face is a whole component
    }
    const Index x = e.h0 != nil ? m_.vertex(prev_corner(e.h0)) : nil;
    const Index y = e.h1 != nil ? m_.vertex(prev_corner(e.h1)) : nil;
    stamp_ += stamp_step_;
    for(Index c : ring_) {
      mark_[m_.target(c)] = stamp_;
      mark_[m_.vertex(prev_corner(c))] = stamp_;
    }
    bool valid = true, u_on_border = false;
    std::size_t u_corners = 0;
    m_.for_each_corner_around(e.u, [&](Index c) {
      ++u_corners;
      const Index p = prev_corner(c);
      u_on_border = u_on_border || m_.opposite[c] == nil || m_.opposite[p] == nil;
      for(Index w : {m_.target(c), m_.vertex(p)})
        if(mark_[w] == stamp_ && w != x && w != y && w != e.v)
          valid = false;
    });
    if(!valid)
      return false;
    if(inner_edge && e.v_on_border && u_on_border)
      return false;  // an inner edge joining two boundary points
    // A closed tetrahedron would become two faces back to back.
    return !(inner_edge && !e.v_on_border && !u_on_border && ring_.size() == 3 && u_corners == 3);
  }

  // No face reversed or turned by more than the bound, no sliver, no fold
  // between adjacent faces that was not there before.
  bool is_collapse_geometrically_valid(const Edge_faces& e)
  {
    const Index v = e.v, u = e.u;
    const Index f0 = e.h0 != nil ? face_of(e.h0) : nil, f1 = e.h1 != nil ? face_of(e.h1) : nil;
    around_.clear();
    folded_ = false;
    // The apexes of the faces across the edges opposite v, for the folds
    // below (their corners were fetched by edge_faces()).
    for(Index c : ring_) {
      const Index o = m_.opposite[next_corner(c)];
      if(o != nil)
        prefetch(&m_.point[m_.vertex(prev_corner(o))]);
    }
    const Point& pu = m_.point[u];
    for(Index c : ring_) {
      const Index f = face_of(c);
      if(f == f0 || f == f1)
        continue;
      const Index a = m_.target(c), b = m_.vertex(prev_corner(c));
      Around r{c, f, normal(v, a, b), normal(u, a, b), 0, false};
      const double nb = norm(r.old_normal), na = norm(r.new_normal);
      r.new_norm = na;
      if(!(dot3(r.old_normal, r.new_normal) > change_cosine_ * nb * na))
        return false;
      const auto& ref = m_.reference_normal[f];
      const Vec reference{{ref[0], ref[1], ref[2]}};
      const double along = dot3(reference, r.new_normal);
      if(dot3(reference, reference) > 0 && !(along > reference_cosine_ * na))
        return false;
      r.suspect = surface_ != nullptr && !(along > suspect_cosine_ * na);
      const Point& pa = m_.point[a];
      const Point& pb = m_.point[b];
      const double longest = (std::max)({sq(pu, pa), sq(pu, pb), sq(pa, pb)});
      if(!(na > min_sine_ * longest))
        return false;
      around_.push_back(r);
    }
    // Folds: each new face against its three neighbours after the collapse.
    // Two of them are among the faces around v: searched in a list sorted by
    // face where v has many (at the apex of a cone of 100,000 faces, the scans
    // made one collapse 10^10 steps and the whole call 4.2 s).
    if(around_.size() > long_ring) {
      around_by_face_.clear();
      for(Index i = 0; i < around_.size(); ++i)
        around_by_face_.emplace_back(around_[i].face, i);
      std::sort(around_by_face_.begin(), around_by_face_.end());
    }
    for(const Around& a : around_) {
      const Index c = a.corner;
      // across the edge opposite v, the neighbour keeps its place
      check_pair(a, neighbor_normals(m_.opposite[next_corner(c)], nil, nil));
      // across (v, a): another face around v, or, if that is f0, the face
      // that f0's collapse glues to it
      check_pair(a, neighbor_normals(m_.opposite[c], f0, e.h0 != nil ? m_.opposite[next_corner(e.h0)] : nil));
      // across (b, v): likewise with f1
      check_pair(a, neighbor_normals(m_.opposite[prev_corner(c)], f1, e.h1 != nil ? m_.opposite[prev_corner(e.h1)] : nil));
      if(folded_)
        return false;
    }
    // Last, the costliest test, on the few faces that turned far from their
    // reference normal: whether they point against the input under them. A
    // face whose test would walk the input for more than 256 steps counts as
    // pointing against it: the faces of a cell that is a long thin strip (as
    // a closed band one face across) are so far from the input that each
    // walk follows the band, and the contraction was quadratic (a band of
    // 300,000 faces at level 2, with the bound on the faces around a removed
    // vertex: 14 s, 0.65 s with this one; 6 s with 1024 steps). On CGAL's 11
    // meshes and the 1.2M-face bunny at levels 0 to 3, no walk took more
    // than 168 steps.
    for(const Around& a : around_)
      if(a.suspect &&
         surface_->points_against(m_, u, m_.target(a.corner), m_.vertex(prev_corner(a.corner)), early_test_steps))
        return false;
    return true;
  }

  // Calls f(w) for each neighbour w of the vertex that the last collapse
  // removed, as they were before it (u among them, some more than once):
  // the corners around it, those of the two faces removed too, still hold
  // them.
  template <typename F>
  void for_each_neighbor_of_last_removed(const F& f) const
  {
    for(Index c : ring_) {
      f(m_.target(c));
      f(m_.vertex(prev_corner(c)));
    }
  }

  // Whether a collapse may remove v, the live vertex v: whether it has at
  // most Collapse_bounds::max_faces_around_removed_vertex faces, without
  // which try_collapse() refuses every target. An ordering that tries the
  // targets one after the other asks it first: the centre of a fan of 1000
  // faces, refused each of its 1000 targets after each collapse near it,
  // took the error-driven mode 12.9 s (cubic in the faces of the fan).
  bool may_remove(Index v) const
  {
    std::size_t faces = 0;
    m_.for_each_corner_around(v, [&](Index) { ++faces; });
    return faces <= max_ring_;
  }

  // Collapses v into u if both predicates allow it.
  bool try_collapse(Index v, Index u)
  {
    const Edge_faces e = edge_faces(v, u);
    if(ring_.size() > max_ring_ || !is_collapse_topologically_valid(e) || !is_collapse_geometrically_valid(e))
      return false;
    collapse(e);
    return true;
  }

  // The move of the live vertex u onto w, a vertex that a collapse removed
  // (most often into u): the faces around u take w in u's place, with w's
  // point, so that the vertices stay input vertices; w is then the vertex
  // that u and the vertices collapsed into it went to. Geometrically a
  // collapse u -> w that removes no face, and tested as one; the topology
  // does not change.
  bool try_move(Index u, Index w)
  {
    CGAL_precondition(m_.vertex_corner[u] != nil && m_.vertex_corner[w] == nil);
    Edge_faces e;
    e.v = u;
    e.u = w;
    ring_.clear();
    m_.for_each_corner_around(u, [&](Index c) { ring_.push_back(c); });
    if(ring_.size() > max_ring_ || !is_collapse_geometrically_valid(e))
      return false;
    for(Index c : ring_) {
      m_.corner_vertex[c] = w;
      changed_[face_of(c)] = 1;
    }
    m_.vertex_corner[w] = m_.vertex_corner[u];
    m_.vertex_corner[u] = nil;
    // The vertices whose chain ran through w stop at it; the others reach it
    // through u.
    collapsed_into_[w] = nil;
    collapsed_into_[u] = w;
    return true;
  }

  // The collapse itself, after edge_faces(v, u). The two edges of each
  // collapsed face merge into one: a feature edge if either was.
  void collapse(const Edge_faces& e)
  {
    CGAL_precondition(e.exists());
    const Index v = e.v, u = e.u;
    auto glue = [&](Index n, Index p) {  // the outer neighbours of the two surviving edges of a removed face
      const Index a = m_.opposite[n], b = m_.opposite[p];
      const char merged = m_.feature[n] || m_.feature[p];
      if(a != nil) {
        m_.opposite[a] = b;
        m_.feature[a] = merged;
      }
      if(b != nil) {
        m_.opposite[b] = a;
        m_.feature[b] = merged;
      }
    };
    Index x = nil, y = nil;
    if(e.h0 != nil) {
      x = m_.vertex(prev_corner(e.h0));
      glue(next_corner(e.h0), prev_corner(e.h0));
      m_.face_removed[face_of(e.h0)] = 1;
    }
    if(e.h1 != nil) {
      y = m_.vertex(prev_corner(e.h1));
      glue(next_corner(e.h1), prev_corner(e.h1));
      m_.face_removed[face_of(e.h1)] = 1;
    }
    renamed_.clear();
    for(Index c : ring_)
      if(!m_.face_removed[face_of(c)]) {
        m_.corner_vertex[c] = u;
        changed_[face_of(c)] = 1;
        renamed_.push_back(c);
      }
    m_.vertex_corner[v] = nil;
    collapsed_into_[v] = u;
    ++collapses_;
    // u, x and y may have lost the corner they pointed to.
    for(Index w : {u, x, y})
      if(w != nil && m_.face_removed[face_of(m_.vertex_corner[w])])
        m_.vertex_corner[w] = live_corner_at(w, e);
  }

private:
  struct Around
  {
    Index corner, face;
    Vec old_normal, new_normal;
    double new_norm;  // norm(new_normal)
    bool suspect;     // far enough from its reference normal to be tested against the input
  };
  struct Neighbor
  {
    bool exists = false, new_adjacency = false;
    Vec old_normal, new_normal;
  };

  static double norm(const Vec& a) { return std::sqrt(dot3(a, a)); }
  double sq(const Point& a, const Point& b) const { return CGAL::to_double(CGAL::squared_distance(a, b)); }

  Vec normal(Index a, Index b, Index c) const
  {
    const auto n = CGAL::cross_product(m_.point[b] - m_.point[a], m_.point[c] - m_.point[a]);
    return {{CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())}};
  }
  Vec face_normal(Index f) const
  {
    return normal(m_.corner_vertex[3 * f], m_.corner_vertex[3 * f + 1], m_.corner_vertex[3 * f + 2]);
  }

  // The normals before and after the collapse of the face across corner o (a
  // corner of the neighbour); if that face is `removed`, the face across
  // `glued` takes its place after the collapse.
  Neighbor neighbor_normals(Index o, Index removed, Index glued) const
  {
    Neighbor n;
    if(o == nil)
      return n;
    Index f = face_of(o);
    if(f == removed) {
      // A new adjacency: nothing was folded there before.
      if(glued == nil)
        return n;
      n.exists = true;
      n.new_adjacency = true;
      n.old_normal = n.new_normal = face_normal(face_of(glued));
      return n;
    }
    const Around* found = nullptr;
    if(around_.size() <= long_ring) {
      for(const Around& a : around_)
        if(a.face == f) {
          found = &a;
          break;
        }
    } else {
      const auto i = std::lower_bound(around_by_face_.begin(), around_by_face_.end(), std::make_pair(f, Index(0)));
      if(i != around_by_face_.end() && i->first == f)
        found = &around_[i->second];
    }
    n.exists = true;
    if(found != nullptr) {
      n.old_normal = found->old_normal;
      n.new_normal = found->new_normal;
    } else {
      n.old_normal = n.new_normal = face_normal(f);
    }
    return n;
  }

  void check_pair(const Around& a, const Neighbor& n)
  {
    if(!n.exists)
      return;
    auto cosine = [](const Vec& p, const Vec& q) {
      const double l = norm(p) * norm(q);
      return l > 0 ? dot3(p, q) / l : 1.0;
    };
    const double d = dot3(a.new_normal, n.new_normal);
    // With d >= 0 the cosine after is 1 or d over a positive length, at
    // least zero or NaN, so it is below no bound <= 0: the usual case, decided
    // without its two square roots (the full test below gives the same).
    if(d >= 0 && (fold_cosine_ <= 0 || m_.input_fold_cosine <= 0))
      return;
    const double l = a.new_norm * norm(n.new_normal);  // as cosine(a.new_normal, n.new_normal)
    const double after = l > 0 ? d / l : 1.0;
    if(!(after < fold_cosine_))
      return;  // before the square roots of the cosine before
    const double before =
      n.new_adjacency ? (std::numeric_limits<double>::infinity)() : cosine(a.old_normal, n.old_normal);
    if(makes_fold(after, before, fold_cosine_, m_.input_fold_cosine))
      folded_ = true;
  }

  Index live_corner_at(Index w, const Edge_faces& e) const
  {
    for(Index c : renamed_)
      if(m_.corner_vertex[c] == w)
        return c;
    for(Index h : {e.h0, e.h1}) {
      if(h == nil)
        continue;
      for(Index k : {next_corner(h), prev_corner(h)}) {
        const Index o = m_.opposite[k];
        if(o == nil)
          continue;
        for(Index c : {o, next_corner(o), prev_corner(o)})
          if(m_.corner_vertex[c] == w && !m_.face_removed[face_of(c)])
            return c;
      }
    }
    CGAL_assertion(!"a vertex lost its last face");
    return nil;
  }

  // What the collapses record, by vertex and by face, shared with the
  // workers: the marks of the link condition, into which vertex each
  // removed vertex went, and the faces changed.
  struct Records
  {
    explicit Records(const Working_mesh<Point>& m)
      : mark(m.number_of_vertices(), 0), collapsed_into(m.number_of_vertices(), nil), changed(m.number_of_faces(), 0)
    {}
    Large_array<Index> mark, collapsed_into;
    Large_array<char> changed;
  };
  void point_to_records()
  {
    mark_ = records_->mark.data();
    collapsed_into_ = records_->collapsed_into.data();
    changed_ = records_->changed.data();
  }

  Working_mesh<Point>& m_;
  const Input_surface<Point>* surface_;
  std::shared_ptr<Records> records_;
  // records_'s arrays, read in the collapses' loops
  Index* mark_ = nullptr;
  Index* collapsed_into_ = nullptr;
  char* changed_ = nullptr;
  Index stamp_ = 0, stamp_step_ = 1;
  std::vector<Around> around_;
  // around_'s faces with their places, sorted, where there are more than
  // long_ring of them.
  static constexpr std::size_t long_ring = 32;
  std::vector<std::pair<Index, Index>> around_by_face_;
  std::vector<Index> ring_, renamed_;
  double fold_cosine_, change_cosine_, reference_cosine_, min_sine_;
  double suspect_cosine_;  // Collapse_bounds::early_input_test_degrees
  std::size_t max_ring_;   // Collapse_bounds::max_faces_around_removed_vertex
  static constexpr std::size_t early_test_steps = 256;
  bool folded_ = false;
  std::size_t collapses_ = 0;
};

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_COLLAPSE_ENGINE_H
