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
// Stage 6 of an iteration: the self-intersection test of the contracted mesh.
// Only the faces that a collapse changed are tested, against every live face
// near them (the pairs of overlapping boxes, Overlapping_boxes.h): a pair of
// faces that the contraction left as they were is no defect of the
// contraction, the input intersected there already. The cost follows the
// output's size: one pass over its faces, and the pairs near the changed
// ones. The same faces are tested against the input surface under them
// (Input_surface.h), and the faces that point against it repaired the same
// way. A redone contraction tests only what it made anew (Tested_faces).

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_REPAIR_SELF_INTERSECTIONS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_REPAIR_SELF_INTERSECTIONS_H

#include <CGAL/Gaussian_sphere_sampling/internal/Collapse_engine.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Input_surface.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Overlapping_boxes.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parallel_for.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Real_timer.h>
#include <CGAL/intersections.h>

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// Whether two faces of a manifold triangle mesh intersect other than along
// what they share: nothing, a vertex, or an edge (the rules of
// Polygon_mesh_processing::self_intersections(), on the working mesh).
template <typename Point>
bool faces_intersect(const Working_mesh<Point>& w, Index f, Index g)
{
  typedef typename Kernel_traits<Point>::Kernel K;
  typedef typename K::Triangle_3 Triangle;
  typedef typename K::Segment_3 Segment;
  const Index* a = &w.corner_vertex[3 * f];
  const Index* b = &w.corner_vertex[3 * g];
  int shared = 0, fa = -1, gb = -1;  // the positions of the (last) shared vertex in f and in g
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(a[i] == b[j]) {
        ++shared;
        fa = i;
        gb = j;
      }
  auto P = [&](Index v) -> const Point& { return w.point[v]; };
  // Whether the corners of one face that it does not share with the other
  // lie strictly on one side of the other's plane: then the faces meet in
  // what they share at most. Most pairs of boxes that meet are of faces
  // around one vertex, and this exact test (orientations only, where
  // do_intersect() builds triangles and segments first) ends most of them.
  auto apart = [&](const Index* x, const Index* y) {
    CGAL::Orientation side = CGAL::COPLANAR;
    for(int i = 0; i < 3; ++i) {
      if(y[i] == x[0] || y[i] == x[1] || y[i] == x[2])
        continue;
      const CGAL::Orientation o = CGAL::orientation(P(x[0]), P(x[1]), P(x[2]), P(y[i]));
      if(o == CGAL::COPLANAR || (side != CGAL::COPLANAR && o != side))
        return false;
      side = o;
    }
    return side != CGAL::COPLANAR;
  };
  if(shared < 2 && (apart(a, b) || apart(b, a)))
    return false;
  if(shared == 0)
    return CGAL::do_intersect(Triangle(P(a[0]), P(a[1]), P(a[2])), Triangle(P(b[0]), P(b[1]), P(b[2])));
  if(shared == 3)
    return true;  // the same face twice
  if(shared == 1) {
    // Sharing a vertex: they meet elsewhere only if the edge of one opposite
    // the shared vertex meets the other.
    const Triangle tf(P(a[0]), P(a[1]), P(a[2])), tg(P(b[0]), P(b[1]), P(b[2]));
    return CGAL::do_intersect(Segment(P(b[(gb + 1) % 3]), P(b[(gb + 2) % 3])), tf) ||
           CGAL::do_intersect(Segment(P(a[(fa + 1) % 3]), P(a[(fa + 2) % 3])), tg);
  }
  // Sharing an edge: they overlap only when coplanar, with the two other
  // vertices on the same side of the edge.
  Index r = nil, s = nil;
  for(int i = 0; i < 3; ++i) {
    if(a[i] != b[0] && a[i] != b[1] && a[i] != b[2])
      r = a[i];
    if(b[i] != a[0] && b[i] != a[1] && b[i] != a[2])
      s = b[i];
  }
  Index p = nil, q = nil;
  for(int i = 0; i < 3; ++i)
    if(a[i] != r)
      (p == nil ? p : q) = a[i];
  return CGAL::coplanar(P(p), P(q), P(r), P(s)) && CGAL::coplanar_orientation(P(p), P(q), P(r), P(s)) == CGAL::POSITIVE;
}

// The faces that intersect, two by two, where at least one of the two is
// changed (changed(f), for a face f of w) and at least one is to be tested
// (fresh(f)): the faces that a contraction changed, or in a redone one those
// not known from the round before (Tested_faces, below). The faces are
// scanned in ranges, whose pairs are tested in parallel with Parallel_tag;
// the result is in the same order with both tags.
template <typename ConcurrencyTag, typename Point, typename Changed, typename Fresh>
std::vector<Index> new_intersections(const Working_mesh<Point>& w, const Changed& changed_face, const Fresh& fresh)
{
  auto box_of = [&](std::size_t f, CGAL::Bbox_3& b) {
    if(w.face_removed[f])
      return false;
    b = w.point[w.corner_vertex[3 * f]].bbox() + w.point[w.corner_vertex[3 * f + 1]].bbox() +
        w.point[w.corner_vertex[3 * f + 2]].bbox();
    return true;
  };
  std::vector<Numbered_box> tested;
  CGAL::Bbox_3 b;
  for(Index f = 0; f < w.number_of_faces(); ++f)
    if(fresh(f) && box_of(f, b))
      tested.push_back({b, f});
  std::vector<Index> result;
  // Two faces of the input as it was are no defect of the contraction; a
  // pair of two tested faces comes twice: keep one.
  auto candidate = [&](Index f, Index g) {
    return f != g && (changed_face(f) || changed_face(g)) && !(fresh(g) && g < f);
  };
  // The pairs that intersect, appended to `out`.
  auto test_into = [&](std::vector<Index>& out) {
    return [&](const Numbered_box& x, Index g) {
      if(candidate(x.id, g) && faces_intersect(w, x.id, g)) {
        out.push_back(x.id);
        out.push_back(g);
      }
    };
  };
  // The many in ranges of faces, each scanned against the grid of the tested
  // faces and its pairs tested on one thread with Parallel_tag (the scan was
  // half of the test, on one thread while the pairs were tested on two), the
  // ranges' results then joined in their order: the order of one scan.
  if(tested.empty())
    return result;
  const Few_boxes_grid grid(tested);
  const std::size_t range = 2048, ranges = (w.number_of_faces() + range - 1) / range;
  std::vector<std::vector<Index>> found(ranges);
  std::vector<std::vector<Numbered_box>> large(ranges);
  for_each_index<ConcurrencyTag>(ranges, [&](std::size_t k) {
    grid.scan(k * range, (std::min)(std::size_t(w.number_of_faces()), (k + 1) * range), box_of, test_into(found[k]),
              large[k]);
  }, 1);
  std::vector<Numbered_box> all_large;
  for(std::size_t k = 0; k < ranges; ++k) {
    result.insert(result.end(), found[k].begin(), found[k].end());
    all_large.insert(all_large.end(), large[k].begin(), large[k].end());
  }
  grid.pair_large(all_large, test_into(result));
  return result;
}

// The corners of `faces`, three by three, face by face.
template <typename Point>
std::vector<Index> corners_of_faces(const Working_mesh<Point>& w, const std::vector<Index>& faces)
{
  std::vector<Index> corners;
  corners.reserve(3 * faces.size());
  for(Index f : faces)
    corners.insert(corners.end(), &w.corner_vertex[3 * f], &w.corner_vertex[3 * f] + 3);
  return corners;
}

// The vertices of the faces that intersect where at least one of the two is
// changed, three by three, face by face (as keep_nearest_of_cells() reads
// them).
template <typename ConcurrencyTag, typename Point, typename Changed>
std::vector<Index> vertices_of_new_intersections(const Working_mesh<Point>& w, const Changed& changed_face)
{
  return corners_of_faces(w, new_intersections<ConcurrencyTag>(w, changed_face, changed_face));
}

// The faces that the engine's collapses changed, that are to be tested
// (fresh(f)) and that point against the input surface under them, in the
// faces' order (tested in parallel with Parallel_tag). The faces that no
// collapse changed are as the iteration found them, which were tested when
// they were made (or are input faces).
template <typename ConcurrencyTag, typename Point, typename Fresh>
std::vector<Index> faces_against_input(const Collapse_engine<Point>& engine, const Input_surface<Point>& surface,
                                       const Fresh& fresh)
{
  const Working_mesh<Point>& w = engine.mesh();
  std::vector<Index> tested;
  for(Index f = 0; f < w.number_of_faces(); ++f)
    if(!w.face_removed[f] && engine.changed(f) && fresh(f))
      tested.push_back(f);
  std::vector<char> against(tested.size(), 0);
  for_each_index<ConcurrencyTag>(tested.size(), [&](std::size_t i) {
    const Index* c = &w.corner_vertex[3 * tested[i]];
    against[i] = surface.points_against(w, c[0], c[1], c[2]);
  });
  std::vector<Index> result;
  for(std::size_t i = 0; i < tested.size(); ++i)
    if(against[i])
      result.push_back(tested[i]);
  return result;
}

// What a round of the repair loop tested, for the next one: a redone
// contraction remakes most faces as they were, and a face that is the same
// (the same corners in the same order, changed or not by the collapses as
// before) and was in no defect is one whose tests would give the same answers.
// Against the input: the points do not move, nor does the input. Against the
// other faces: two faces known from the round before were tested together then
// (or in a round before it, where both were known then too), if either was
// changed, or are two faces of the iteration's mesh, never tested. So a redone
// round tests only the faces that it made anew or that a defect involved, and
// the pairs that one of them is in. On triceratops at level 1, the redone
// rounds were a third of the tests' time.
template <typename Point>
class Tested_faces
{
public:
  bool empty() const { return corners_.empty(); }

  // Records the faces of the engine's mesh after the tests of a round that
  // found `defective` (face numbers).
  void record(const Collapse_engine<Point>& engine, const std::vector<Index>& defective)
  {
    const Working_mesh<Point>& w = engine.mesh();
    const Index n = w.number_of_faces();
    corners_ = w.corner_vertex;
    state_.assign(n, unknown);
    for(Index f = 0; f < n; ++f)
      if(!w.face_removed[f])
        state_[f] = engine.changed(f) ? clean_changed : clean_unchanged;
    for(Index f : defective)
      state_[f] = unknown;
  }

  // Whether face f of the engine's mesh is to be tested: it is not the same
  // as in the round recorded, or was in a defect then. Before any round is
  // recorded: whether the collapses changed it.
  bool fresh(const Collapse_engine<Point>& engine, Index f) const
  {
    if(empty())
      return engine.changed(f);
    const Working_mesh<Point>& w = engine.mesh();
    const char state = engine.changed(f) ? clean_changed : clean_unchanged;
    return w.face_removed[f] || state_[f] != state || corners_[3 * f] != w.corner_vertex[3 * f] ||
           corners_[3 * f + 1] != w.corner_vertex[3 * f + 1] || corners_[3 * f + 2] != w.corner_vertex[3 * f + 2];
  }

private:
  // What a face was after the round recorded: removed or in a defect
  // (unknown), or else changed by the collapses or not.
  enum : char { unknown, clean_changed, clean_unchanged };
  Large_array<Index> corners_;  // the corner_vertex array of the round recorded
  Large_array<char> state_;
};

// Marks as anchors (with `mark`) every vertex of the cells of `corners` (the
// vertices that were collapsed into them, directly or not: `cell`, as
// Collapse_engine::cell_roots() gives it) whose mark is lower. Returns how
// many were marked.
inline std::size_t keep_cells(const Large_array<Index>& cell, const std::vector<Index>& corners,
                              std::vector<char>& is_anchor, char mark = 1)
{
  std::vector<char> corner(is_anchor.size(), 0);
  for(Index v : corners)
    corner[v] = 1;
  std::size_t added = 0;
  for(Index v = 0; v < is_anchor.size(); ++v) {
    if(corner[cell[v]] && is_anchor[v] < mark) {
      is_anchor[v] = mark;
      ++added;
    }
  }
  return added;
}

// For each face of w given by its three corners in `corners` (three by
// three), marks with `mark` the vertex of the cells of its corners nearest to
// its centroid among those whose mark is lower: the input vertex that,
// kept, splits the face where it strays most. Returns how many were marked.
template <typename Point>
std::size_t keep_nearest_of_cells(const Working_mesh<Point>& w, const Large_array<Index>& cell,
                                  const std::vector<Index>& corners, std::vector<char>& keep, char mark)
{
  const std::size_t faces = corners.size() / 3;
  // The faces at each corner, as linked lists.
  std::vector<Index> head(keep.size(), nil), next(corners.size(), nil);
  std::vector<Vec3> centroid(faces, Vec3{{0, 0, 0}});
  for(Index i = 0; i < corners.size(); ++i) {
    const Index v = corners[i];
    next[i] = head[v];
    head[v] = i;
    const Vec3 p = to_vec3(w.point[v]);
    for(int k = 0; k < 3; ++k)
      centroid[i / 3][k] += p[k] / 3;
  }
  std::vector<double> least(faces, (std::numeric_limits<double>::infinity)());
  std::vector<Index> nearest(faces, nil);
  for(Index v = 0; v < keep.size(); ++v) {
    // A corner itself is no candidate: it is in the result already, and
    // keeping it would redo the same collapses.
    const Index r = cell[v];
    if(keep[v] >= mark || r == v)
      continue;
    if(head[r] == nil)
      continue;
    const Vec3 p = to_vec3(w.point[v]);
    for(Index i = head[r]; i != nil; i = next[i]) {
      const Vec3 d = sub3(p, centroid[i / 3]);
      if(dot3(d, d) < least[i / 3]) {
        least[i / 3] = dot3(d, d);
        nearest[i / 3] = v;
      }
    }
  }
  std::size_t added = 0;
  for(Index v : nearest)
    if(v != nil && keep[v] < mark) {
      keep[v] = mark;
      ++added;
    }
  return added;
}

// What collapses change of the working mesh: its connectivity, never the
// points, the input numbers nor the reference normals. Keeping only this to
// redo a contraction copies half as much on a mesh most of which the
// contraction then removes. Where another mesh already has that
// connectivity (the input reference, Input_surface.h, in the first iteration
// and in the error-driven mode), only the feature flags are copied and the
// rest is read from it: on 4.8 million faces the copy was 145 MB of the
// peak, and on this machine its fresh pages cost more than the copying.
template <typename Point>
struct Working_mesh_connectivity
{
  const Working_mesh<Point>* same = nullptr;  // a mesh with w's connectivity, or null
  Large_array<Index> vertex_corner, corner_vertex, opposite;
  Large_array<char> feature, face_removed;

  // `same`, if not null, is used when it has w's connectivity.
  Working_mesh_connectivity(const Working_mesh<Point>& w, const Working_mesh<Point>* same_as)
    : feature(w.feature)
  {
    if(same_as != nullptr && same_as->vertex_corner == w.vertex_corner && same_as->corner_vertex == w.corner_vertex &&
       same_as->opposite == w.opposite && same_as->face_removed == w.face_removed) {
      same = same_as;
      return;
    }
    vertex_corner = w.vertex_corner;
    corner_vertex = w.corner_vertex;
    opposite = w.opposite;
    face_removed = w.face_removed;
  }

  void restore(Working_mesh<Point>& w) const
  {
    const Working_mesh_connectivity& c = *this;
    w.vertex_corner = same != nullptr ? same->vertex_corner : c.vertex_corner;
    w.corner_vertex = same != nullptr ? same->corner_vertex : c.corner_vertex;
    w.opposite = same != nullptr ? same->opposite : c.opposite;
    w.face_removed = same != nullptr ? same->face_removed : c.face_removed;
    w.feature = feature;
  }
};

// What the repair loop keeps of a face that intersects another or points
// against the input: the cells of its corners (the paper's contraction, whose
// unit the cell is), or the vertex of those cells nearest to the face (the
// quadric collapses, whose cells are large: keeping the cells of the faces
// against the input held triceratops to 28 vertices at 1604, and those of the
// intersecting faces knot1 to 32 vertices at 2480, more than at 96).
enum class Repair_unit { cells, nearest_vertex };

// The repair loop of both ordering policies: runs `contract(engine)` on w,
// then tests the faces it changed; where two intersect, or where one points
// against the input surface under it (`surface`, the input; no such test
// when null), what `repair` says is kept (marked in `keep` with `mark`, the
// policy's anchors or locked vertices) and the contraction is redone from w
// as it was, until no such face is left or no vertex is left to keep (the
// input itself intersects there); each round after the first tests only the
// faces that differ from the round before's, or that a defect involved
// (Tested_faces). `contract` changes w only through the engine's
// collapses. Returns the number of rounds that found such faces;
// `seconds_test` receives the time of the tests. `input`, if not null, is the
// input reference, which w's connectivity may still be (then w is restored
// from it, not from a copy).
template <typename ConcurrencyTag, typename Point, typename Contract>
std::size_t contract_without_new_intersections(Working_mesh<Point>& w, std::vector<char>& keep,
                                               const Collapse_bounds& bounds, const Input_surface<Point>* surface,
                                               const Contract& contract, double& seconds_test, char mark = 1,
                                               Repair_unit repair = Repair_unit::cells,
                                               const Working_mesh<Point>* input = nullptr)
{
  const Working_mesh_connectivity<Point> before(w, input);
  std::size_t rounds = 0;
  CGAL::Real_timer timer;
  // The engine tests the faces it makes against the input only in the
  // paper's contraction, whose faces stray from their reference normals.
  const Input_surface<Point>* engine_surface = repair == Repair_unit::cells ? surface : nullptr;
  Tested_faces<Point> tested;
  for(;;) {
    Collapse_engine<Point> engine(w, bounds, engine_surface);
    contract(engine);
    timer.start();
    auto is_fresh = [&](Index f) { return tested.fresh(engine, f); };
    // The two tests only read the mesh: with Parallel_tag, the sequential
    // parts of each (the grid of the changed faces, the list of those to
    // test) overlap the other's.
    std::vector<Index> defective, against;
    invoke_both<ConcurrencyTag>(
      [&]() { defective = new_intersections<ConcurrencyTag>(w, [&](Index f) { return engine.changed(f); }, is_fresh); },
      [&]() {
        if(surface != nullptr)
          against = faces_against_input<ConcurrencyTag>(engine, *surface, is_fresh);
      });
    defective.insert(defective.end(), against.begin(), against.end());
    const bool found = !defective.empty();
    std::size_t added = 0;
    if(found) {
      const std::vector<Index> corners = corners_of_faces(w, defective);
      added = repair == Repair_unit::nearest_vertex
                ? keep_nearest_of_cells(w, engine.cell_roots(), corners, keep, mark)
                : keep_cells(engine.cell_roots(), corners, keep, mark);
      if(added > 0)
        tested.record(engine, defective);
    }
    timer.stop();
    if(!found)
      break;
    ++rounds;
    if(added == 0)
      break;
    before.restore(w);
  }
  seconds_test = timer.time();
  return rounds;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_REPAIR_SELF_INTERSECTIONS_H
