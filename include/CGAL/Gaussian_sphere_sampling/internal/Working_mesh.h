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
// The mesh that the iterations of the approximation transform, in flat arrays
// (meshoptimizer's layout rather than a halfedge data structure): an index
// buffer of three corners per face, the opposite corner of each corner, and
// per-vertex arrays. It is built once from the user's mesh, which is not
// touched again until the result is written; every later stage indexes these
// arrays by plain integers.
//
// Corner c is corner c % 3 of face c / 3; it stands for the halfedge from its
// vertex to the vertex of the next corner of the face. opposite[c] is the
// corner of the twin halfedge, or `nil` on the mesh boundary.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_WORKING_MESH_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_WORKING_MESH_H

#include <CGAL/Gaussian_sphere_sampling/internal/Large_array.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/number_utils.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

typedef std::uint32_t Index;
constexpr Index nil = (std::numeric_limits<Index>::max)();

inline Index face_of(Index c) { return c / 3; }
inline Index next_corner(Index c) { return c % 3 == 2 ? c - 2 : c + 1; }
inline Index prev_corner(Index c) { return c % 3 == 0 ? c + 2 : c - 1; }

// A hint that *p will be read soon. The collapses and the flooding visit the
// mesh in the order of their costs, all over arrays larger than the cache,
// so that they mostly wait for memory unless what they will read is asked
// for ahead.
inline void prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

template <typename Point>
struct Working_mesh
{
  typedef Point Point_3;

  // By vertex.
  Large_array<Point> point;            // the input vertex's point, as the input has it
  Large_array<std::size_t> input;      // the input vertex number (its place in the first working mesh)
  Large_array<Index> vertex_corner;    // a corner of a live face at the vertex; nil once removed
  // By corner.
  Large_array<Index> corner_vertex;
  Large_array<Index> opposite;
  Large_array<char> feature;           // the corner's edge is a feature edge (same value as its opposite)
  // By face.
  Large_array<char> face_removed;
  // The unit normal of the input face that the face is (collapses change a
  // face's vertices, never which input face it stands for); zero where the
  // input face is degenerate. The engine keeps faces from turning against it.
  Large_array<std::array<float, 3>> reference_normal;
  // The cosine of the sharpest fold of the input: the smallest cosine between
  // the normals of two adjacent input faces (1 without any). The engine makes
  // no sharper fold above its bound.
  double input_fold_cosine = 1;

  std::size_t number_of_faces() const { return face_removed.size(); }
  std::size_t number_of_vertices() const { return point.size(); }
  // The vertices still in a face (all of them after compact()).
  std::size_t number_of_live_vertices() const
  {
    std::size_t live = 0;
    for(Index v : vertex_corner)
      live += v != nil;
    return live;
  }

  Index vertex(Index c) const { return corner_vertex[c]; }
  Index target(Index c) const { return corner_vertex[next_corner(c)]; }
  bool is_border(Index c) const { return opposite[c] == nil; }

  // Calls f(c) for each corner c at vertex v, in the faces around v. Two
  // directions of rotation, so that boundary vertices are covered too.
  template <typename F>
  void for_each_corner_around(Index v, const F& f) const
  {
    const Index start = vertex_corner[v];
    CGAL_assertion(start != nil && corner_vertex[start] == v);
    Index c = start;
    do {
      f(c);
      c = opposite[prev_corner(c)];
    } while(c != nil && c != start);
    if(c == start)
      return;
    for(c = opposite[start]; c != nil; c = opposite[c]) {
      c = next_corner(c);
      f(c);
    }
  }

  // Calls f(w, c) once for each neighbour w of v, c being a corner of the edge
  // between them.
  template <typename F>
  void for_each_neighbor(Index v, const F& f) const
  {
    for_each_corner_around(v, [&](Index c) {
      f(target(c), c);
      const Index p = prev_corner(c);
      if(opposite[p] == nil)
        f(corner_vertex[p], p);  // across a border edge ending at v
    });
  }

  bool is_border_vertex(Index v) const
  {
    bool border = false;
    for_each_corner_around(v, [&](Index c) { border = border || opposite[c] == nil || opposite[prev_corner(c)] == nil; });
    return border;
  }

  // Removes the faces and vertices marked removed and renumbers the rest in
  // their order, keeping every array dense (the next iteration reads them
  // with no gap). Linear in the size before.
  void compact()
  {
    Large_array<Index> new_vertex(point.size(), nil);
    Index nv = 0;
    for(std::size_t v = 0; v < point.size(); ++v)
      if(vertex_corner[v] != nil) {
        new_vertex[v] = nv;
        point[nv] = point[v];
        input[nv] = input[v];
        ++nv;
      }
    point.resize(nv);
    input.resize(nv);
    Large_array<Index> new_corner(corner_vertex.size(), nil);
    Index nc = 0;
    for(std::size_t f = 0; f < face_removed.size(); ++f)
      if(!face_removed[f])
        for(Index k = 0; k < 3; ++k, ++nc)
          new_corner[3 * f + k] = nc;
    for(std::size_t c = 0; c < corner_vertex.size(); ++c) {
      const Index to = new_corner[c];
      if(to == nil)
        continue;
      // (read before the entry is written: `to` may be c)
      CGAL_assertion(opposite[c] == nil || new_corner[opposite[c]] != nil);
      corner_vertex[to] = new_vertex[corner_vertex[c]];
      opposite[to] = opposite[c] == nil ? nil : new_corner[opposite[c]];
      feature[to] = feature[c];
    }
    for(std::size_t f = 0; f < face_removed.size(); ++f)
      if(!face_removed[f])
        reference_normal[new_corner[3 * f] / 3] = reference_normal[f];
    reference_normal.resize(nc / 3);
    corner_vertex.resize(nc);
    opposite.resize(nc);
    feature.resize(nc);
    face_removed.assign(nc / 3, 0);
    vertex_corner.assign(nv, nil);
    for(Index c = 0; c < nc; ++c)
      vertex_corner[corner_vertex[c]] = c;
  }
};

// The bounding box of the vertices of w on a live face (low above high, at
// infinity, where there is none). A vertex on no face, which an input may
// have, can be anywhere: one at 1e100 made the scaling to a unit shrink
// fandisk to 1e-100, the input's grid one cell, and the spatial sort one
// cell of the whole surface. The scaling, the sort, the input's grid and the
// contraction's split read this box.
template <typename Point>
void box_of_vertices_on_faces(const Working_mesh<Point>& w, std::array<double, 3>& low, std::array<double, 3>& high)
{
  low.fill((std::numeric_limits<double>::infinity)());
  high.fill(-(std::numeric_limits<double>::infinity)());
  for(Index v = 0; v < w.number_of_vertices(); ++v) {
    if(w.vertex_corner[v] == nil)
      continue;
    const Point& p = w.point[v];
    const std::array<double, 3> x{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    for(int k = 0; k < 3; ++k) {
      low[k] = (std::min)(low[k], x[k]);
      high[k] = (std::max)(high[k], x[k]);
    }
  }
}

// Renumbers the vertices of w, a working mesh before any collapse, along a
// Morton curve of their points, and its faces by their first vertex in that
// order, so that what is near on the surface is near in memory. The
// flooding, the collapses and the flips visit the neighbours of each vertex
// in arrays far larger than the cache; in the order of a subdivision or of a
// scan, most of those visits were cache misses. The input numbers (w.input)
// follow the new order, and `vertex_of_input` with them; vertices of equal
// codes keep the input's order, so that the order depends on the input alone.
template <typename Point, typename VertexDescriptor>
void sort_spatially(Working_mesh<Point>& w, std::vector<VertexDescriptor>& vertex_of_input)
{
  const std::size_t n = w.number_of_vertices(), faces = w.number_of_faces();
  if(n < 2 || faces == 0)
    return;
  auto coordinate = [&](Index v, int k) {
    const Point& p = w.point[v];
    return CGAL::to_double(k == 0 ? p.x() : k == 1 ? p.y() : p.z());
  };
  std::array<double, 3> lo, hi;
  box_of_vertices_on_faces(w, lo, hi);
  // 10 bits per coordinate, interleaved into 30: a cell of the grid holds
  // about one vertex of a mesh of a billion, and three passes of a radix
  // sort order them (std::sort of 64-bit codes took a third of the
  // working mesh's set-up on 1.2 million faces).
  auto spread = [](std::uint32_t x) {
    x &= 0x3ff;
    x = (x | x << 16) & 0x30000ff;
    x = (x | x << 8) & 0x300f00f;
    x = (x | x << 4) & 0x30c30c3;
    x = (x | x << 2) & 0x9249249;
    return x;
  };
  // Each code above its vertex in one 64-bit key, so that the passes read
  // the keys in turn (codes read through the order, at random, took most of
  // the 0.09 s of this sort on the 600,000 vertices of the subdivided bunny).
  Large_array<std::uint64_t> key(n), sorted_key(n);
  for(Index v = 0; v < n; ++v) {
    std::uint32_t c = 0;
    for(int k = 0; k < 3; ++k) {
      const double extent = hi[k] - lo[k];
      const double t = extent > 0 ? (coordinate(v, k) - lo[k]) / extent : 0;
      c |= spread(std::uint32_t((std::min)((std::max)(t, 0.0), 1.0) * 1023.0)) << k;
    }
    key[v] = std::uint64_t(c) << 32 | v;
  }
  // Least significant digit first, each pass stable: equal codes keep the
  // input's order.
  for(int shift = 32; shift < 62; shift += 10) {
    std::vector<Index> count(1025, 0);
    for(std::uint64_t k : key)
      ++count[((k >> shift) & 0x3ff) + 1];
    for(std::size_t i = 0; i < 1024; ++i)
      count[i + 1] += count[i];
    for(std::uint64_t k : key)
      sorted_key[count[(k >> shift) & 0x3ff]++] = k;
    key.swap(sorted_key);
  }
  // The vertices on no face after the others, so that theirs are the
  // numbers they would have without them (their codes, clamped to the box,
  // would fall among them).
  auto on_faces = [&](std::uint64_t k) { return w.vertex_corner[Index(k)] != nil; };
  if(!std::all_of(key.begin(), key.end(), on_faces))
    std::stable_partition(key.begin(), key.end(), on_faces);
  Large_array<std::uint64_t>().swap(sorted_key);
  Large_array<Index> new_vertex(n);
  for(Index i = 0; i < n; ++i)
    new_vertex[Index(key[i])] = i;
  Large_array<std::uint64_t>().swap(key);
  // The faces by the new number of their first corner's vertex (a stable
  // counting sort; a face with a corner at no vertex, which the caller
  // refuses, last).
  Large_array<Index> start(n + 2, 0);
  auto bucket = [&](Index f) {
    const Index v = w.corner_vertex[3 * f];
    return v == nil ? Index(n) : new_vertex[v];
  };
  for(Index f = 0; f < faces; ++f)
    ++start[bucket(f) + 1];
  for(std::size_t i = 0; i <= n; ++i)
    start[i + 1] += start[i];
  Large_array<Index> new_face(faces);
  for(Index f = 0; f < faces; ++f)
    new_face[f] = start[bucket(f)]++;
  auto new_corner = [&](Index c) { return c == nil ? nil : 3 * new_face[face_of(c)] + c % 3; };

  // Each array in turn, so that no more than one is held twice; `map` turns
  // an old value into the new one (a vertex or corner number). Each is
  // sorted into `sorted`, which then holds the old array: the arrays of one
  // type and size take the same buffer in turn, a block of fresh pages less
  // for each (the faces' counts for the vertices' corners, one array for
  // the two corner arrays: 17 MB on the subdivided bunny).
  const auto same = [](const auto& x) { return x; };
  const auto to_vertex = [&](Index v) { return v == nil ? nil : new_vertex[v]; };
  auto by_vertex = [&](auto& array, const auto& map, auto&& sorted) {
    sorted.resize(n);
    for(Index v = 0; v < n; ++v)
      sorted[new_vertex[v]] = map(array[v]);
    array.swap(sorted);
  };
  auto by_face = [&](auto& array, const auto& map, auto&& sorted) {
    const std::size_t per_face = array.size() / faces;  // 3 for corners, 1 for faces
    sorted.resize(array.size());
    for(Index f = 0; f < faces; ++f)
      for(std::size_t k = 0; k < per_face; ++k)
        sorted[per_face * new_face[f] + k] = map(array[per_face * f + k]);
    array.swap(sorted);
  };
  by_vertex(w.point, same, decltype(w.point)());
  by_vertex(w.vertex_corner, new_corner, start);
  by_vertex(vertex_of_input, same, std::vector<VertexDescriptor>());
  for(Index i = 0; i < n; ++i)
    w.input[i] = i;
  decltype(w.corner_vertex) corners;
  by_face(w.corner_vertex, to_vertex, corners);
  by_face(w.opposite, new_corner, corners);
  // The marks, all zero as read_working_mesh() leaves them, need no order.
  auto by_face_unless_zero = [&](auto& array) {
    if(std::any_of(array.begin(), array.end(), [](const auto& x) { return x != 0; }))
      by_face(array, same, typename std::decay<decltype(array)>::type());
  };
  by_face_unless_zero(w.feature);
  by_face_unless_zero(w.face_removed);
  if(!w.reference_normal.empty())
    by_face(w.reference_normal, same, decltype(w.reference_normal)());
}

// Reads `tm`, a triangle mesh, into w: its points and faces, the opposite
// corners and the input numbers; `vertex_of_input[i]` receives the input
// vertex of input number i. Leaves the reference normals to
// set_reference_normals(), which reads every face's points: after
// sort_spatially() they are near in memory (on the 1.2 million faces of the
// subdivided bunny, the normals and the checks of the input took 0.23 s in
// the input's order, 0.06 s after the sort). Works on meshes with removed
// elements (garbage), since it numbers what it iterates over.
template <typename TriangleMesh, typename VertexPointMap, typename Point>
void read_working_mesh(const TriangleMesh& tm, VertexPointMap vpm, Working_mesh<Point>& w,
                       std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of_input)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  if(3 * std::size_t(faces(tm).size()) >= std::size_t(nil) || std::size_t(vertices(tm).size()) >= std::size_t(nil))
    throw std::invalid_argument("approximate_triangle_mesh: the mesh is too large for 32-bit indices");

  auto vertex_number = get(CGAL::dynamic_vertex_property_t<Index>(), tm);
  auto halfedge_corner = get(CGAL::dynamic_halfedge_property_t<Index>(), tm);
  w = Working_mesh<Point>();
  vertex_of_input.clear();
  // Reserved, as the arrays grown by doubling held up to twice their size
  // (and three times while being moved): the largest allocations of the
  // set-up on a mesh of millions of faces.
  vertex_of_input.reserve(vertices(tm).size());
  w.point.reserve(vertices(tm).size());
  w.corner_vertex.reserve(3 * std::size_t(faces(tm).size()));
  // Numbers from 1, so that the map's default, 0, tells a vertex that
  // vertices(tm) does not list.
  for(auto v : vertices(tm)) {
    put(vertex_number, v, Index(vertex_of_input.size() + 1));
    vertex_of_input.push_back(v);
    w.point.push_back(get(vpm, v));
  }
  const std::size_t n = vertex_of_input.size();
  w.input.resize(n);
  for(std::size_t i = 0; i < n; ++i)
    w.input[i] = i;
  w.vertex_corner.assign(n, nil);

  Index c = 0;
  for(auto f : faces(tm)) {
    // Exactly three halfedges: is_triangle_mesh() tests next(next(next(h)))
    // == h only, which a halfedge that is its own next passes too.
    const halfedge_descriptor h0 = halfedge(f, tm), h1 = next(h0, tm), h2 = next(h1, tm);
    if(h1 == h0 || h2 == h0 || h2 == h1 || next(h2, tm) != h0)
      throw std::invalid_argument("approximate_triangle_mesh: the input is not a valid polygon mesh");
    for(halfedge_descriptor h : {h0, h1, h2}) {
      put(halfedge_corner, h, c);
      const vertex_descriptor s = source(h, tm);
      if(s == GT::null_vertex())
        throw std::invalid_argument("approximate_triangle_mesh: the input is not a valid polygon mesh");
      // 0: a halfedge from a vertex that vertices(tm) does not list; the
      // mesh is invalid, which the caller tells from the corner's vertex
      const Index number = get(vertex_number, s);
      const Index v = number == 0 || number > n ? nil : number - 1;
      if(v != nil)
        w.vertex_corner[v] = c;
      w.corner_vertex.push_back(v);
      ++c;
    }
  }
  w.opposite.assign(c, nil);
  w.feature.assign(c, 0);
  w.face_removed.assign(c / 3, 0);
  for(auto f : faces(tm))
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm)) {
      const halfedge_descriptor o = opposite(h, tm);
      if(!is_border(o, tm))
        w.opposite[get(halfedge_corner, h)] = get(halfedge_corner, o);
    }
}

// The unit normal of face f of w in `u`, in double precision; false for a
// degenerate face (or one with a missing corner), and then `u` is unchanged.
template <typename Point>
bool unit_face_normal(const Working_mesh<Point>& w, Index f, std::array<double, 3>& u)
{
  const Index* v = &w.corner_vertex[3 * f];
  if(v[0] == nil || v[1] == nil || v[2] == nil)
    return false;
  const Point& p = w.point[v[0]];
  const auto n = CGAL::cross_product(w.point[v[1]] - p, w.point[v[2]] - p);
  const double l = std::sqrt(CGAL::to_double(n * n));
  if(!(l > 0 && std::isfinite(l)))
    return false;
  u = {{CGAL::to_double(n.x()) / l, CGAL::to_double(n.y()) / l, CGAL::to_double(n.z()) / l}};
  return true;
}

// The reference normals of w's faces, and the sharpest fold of the input,
// from the points and faces that read_working_mesh() gave w (its opposite
// corners paired, as has_consistent_faces() checks).
template <typename Point>
void set_reference_normals(Working_mesh<Point>& w)
{
  const Index c = Index(w.corner_vertex.size());
  // The normals in double precision for the sharpest fold (as the engine
  // measures its folds), in float for the reference normals. Each edge is
  // measured at the second of its faces, the first face's normal taken from
  // a small table of the last ones by face number, where it is most often
  // (in the faces' order, along a Morton curve, neighbours are near), and
  // computed again otherwise: no array of 24 bytes a face, and on the
  // subdivided bunny (1.2 million faces) 1.5 normals fewer a face, 0.056 ->
  // 0.040 s (medians of 3 and 5 runs).
  auto unit_normal = [&](Index f, std::array<double, 3>& u) { return unit_face_normal(w, f, u); };
  constexpr Index recent_size = 4096;  // a power of two
  struct Recent
  {
    Index face = nil;
    bool has_normal = false;
    std::array<double, 3> normal{{0, 0, 0}};
  };
  std::vector<Recent> recent(recent_size);
  w.reference_normal.resize(c / 3);
  w.input_fold_cosine = 1;
  for(Index f = 0; f < c / 3; ++f) {
    std::array<double, 3> a{{0, 0, 0}};
    const bool has_normal = unit_normal(f, a);
    w.reference_normal[f] = {{float(a[0]), float(a[1]), float(a[2])}};
    recent[f & (recent_size - 1)] = {f, has_normal, a};
    if(!has_normal)
      continue;
    for(Index k = 3 * f; k < 3 * f + 3; ++k) {
      const Index o = w.opposite[k];
      if(o == nil || o >= c || o > k)
        continue;
      const Index g = face_of(o);
      const Recent& r = recent[g & (recent_size - 1)];
      std::array<double, 3> b = r.normal;  // computed again unless it is g's
      if(r.face == g ? !r.has_normal : !unit_normal(g, b))
        continue;
      w.input_fold_cosine = (std::min)(w.input_fold_cosine, b[0] * a[0] + b[1] * a[1] + b[2] * a[2]);
    }
  }
}

// The working mesh of `tm` in the input's order: read_working_mesh() and
// set_reference_normals().
template <typename TriangleMesh, typename VertexPointMap, typename Point>
void make_working_mesh(const TriangleMesh& tm, VertexPointMap vpm, Working_mesh<Point>& w,
                       std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of_input)
{
  read_working_mesh(tm, vpm, w, vertex_of_input);
  set_reference_normals(w);
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_WORKING_MESH_H
