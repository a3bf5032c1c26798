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
// A triangle mesh flattened into the arrays that classification reads: face
// normals and an edge table, so that classifying against many orientations of
// the Gauss sphere touches the mesh data structure only once.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_MESH_ARRAYS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_MESH_ARRAYS_H

#include <CGAL/Gaussian_sphere_sampling/internal/parallel_for.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();

struct Edge_record
{
  std::array<std::size_t, 2> face;    // face[1] is npos on the mesh boundary
  std::array<std::size_t, 2> vertex;
};

template <typename TriangleMesh, typename GeomTraits>
struct Mesh_arrays
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GeomTraits::Vector_3 Vector_3;

  typedef Edge_record Edge;

  // A face whose normal cannot be trusted, with its neighbours (npos across the
  // boundary) ordered by decreasing length of the shared edge.
  struct Degenerate_face
  {
    std::size_t face;
    std::array<std::size_t, 3> neighbor;
  };

  std::vector<vertex_descriptor> vertices;  // by vertex number
  std::vector<face_descriptor> faces;       // by face number
  std::vector<edge_descriptor> edges;       // by edge number, as edge_table
  std::vector<Vector_3> face_normals;       // the null vector for degenerate faces
  std::vector<Edge> edge_table;
  std::vector<Degenerate_face> degenerate_faces;
};

// A face is degenerate when the sine of its angle at the first vertex is below
// 1e-10, measured in double precision: zero-area faces, and faces so thin that
// the rounding of their cross product could point their normal anywhere. Their
// Gauss triangle is inherited from a neighbour (see classify_faces.h) instead.
inline bool is_degenerate_normal(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                 const std::array<double, 3>& n)
{
  auto max_abs = [](const std::array<double, 3>& v) {
    return (std::max)({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  };
  const double na = max_abs(n);
  if(!std::isfinite(na) || !std::isfinite(max_abs(a)) || !std::isfinite(max_abs(b)))
    return true;
  return !(na > 1e-10 * max_abs(a) * max_abs(b));
}

// The power of two by which two edge vectors are scaled before their cross
// product, 0 where they need none: where their largest component is below
// 2^-200 or above 2^200, so that their products would underflow or overflow
// (a mesh of coordinates near 1e-300 had every face degenerate, and no
// feature edge), the scaling brings it to about 1. A power of two is exact:
// the normal's direction is the same; meshes of usual coordinates are not
// scaled, and are classified bit for bit as before.
inline int normal_scale_exponent(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  const double largest = (std::max)({std::abs(a[0]), std::abs(a[1]), std::abs(a[2]), std::abs(b[0]),
                                     std::abs(b[1]), std::abs(b[2])});
  if(!(largest > 0) || !std::isfinite(largest))
    return 0;
  const int e = std::ilogb(largest);
  return e < -200 || e > 200 ? -e : 0;
}

// The numbers 0 to n - 1 of the n elements of a range, and the elements by
// number. They are the index map's numbers when it numbers the elements from 0
// to n - 1, as CGAL's index maps do on a mesh without removed elements, so that
// the common case costs one pass and no table. A Surface_mesh keeps removed
// elements as garbage: the native indices of its live elements have gaps, and
// num_vertices() and num_faces() count the removed elements too (CGAL's
// documented choice). Its elements are then numbered anew in the order of the
// range, which is the order of its garbage-collected copy.
template <typename Descriptor, typename IndexMap>
class Element_numbering
{
public:
  // `expected_size` sizes the table of elements by index; the index map's
  // values may exceed it.
  template <typename Range>
  Element_numbering(const Range& range, std::size_t expected_size, IndexMap index_map,
                    std::vector<Descriptor>& by_number)
    : index_map_(index_map)
  {
    by_number.resize(expected_size);
    std::size_t n = 0;
    for(Descriptor d : range) {
      const std::size_t i = get(index_map_, d);
      if(i >= by_number.size())
        by_number.resize(i + 1);
      by_number[i] = d;
      ++n;
    }
    if(n == by_number.size())
      return;  // an index map is injective: n indices below n are all of 0 to n - 1

    number_of_index_.assign(by_number.size(), npos);
    by_number.clear();
    for(Descriptor d : range) {
      number_of_index_[get(index_map_, d)] = by_number.size();
      by_number.push_back(d);
    }
  }

  std::size_t operator()(Descriptor d) const
  {
    const std::size_t i = get(index_map_, d);
    if(number_of_index_.empty())
      return i;
    CGAL_assertion(number_of_index_[i] != npos);  // `d` is a live element of the range
    return number_of_index_[i];
  }

private:
  IndexMap index_map_;
  std::vector<std::size_t> number_of_index_;  // empty when the index map gives the numbers
};

// The numbers of the vertices and faces of a mesh (see Element_numbering),
// built once and shared by the arrays and by a caller that reads the edges
// itself.
template <typename TriangleMesh, typename VertexIndexMap, typename FaceIndexMap>
class Mesh_numbering
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;

public:
  // Fills `a.vertices` and `a.faces`.
  template <typename Arrays>
  Mesh_numbering(const TriangleMesh& tm, VertexIndexMap vim, FaceIndexMap fim, Arrays& a)
    : vertex_(vertices(tm), num_vertices(tm), vim, a.vertices), face_(faces(tm), num_faces(tm), fim, a.faces)
  {}

  std::size_t face_or_npos(face_descriptor f) const { return f == Graph_traits::null_face() ? npos : face_(f); }

  // The faces of `e`, the one across the mesh boundary last, and its vertices
  // along the halfedge of the first face. Written in place: a record returned
  // and copied into the edge table costs a stalled load per edge.
  void edge(const TriangleMesh& tm, typename Graph_traits::edge_descriptor e, Edge_record& record) const
  {
    typename Graph_traits::halfedge_descriptor h = halfedge(e, tm);
    if(is_border(h, tm))
      h = opposite(h, tm);
    record.face = {{face_(face(h, tm)), face_or_npos(face(opposite(h, tm), tm))}};
    record.vertex = {{vertex_(source(h, tm)), vertex_(target(h, tm))}};
  }

private:
  Element_numbering<vertex_descriptor, VertexIndexMap> vertex_;
  Element_numbering<face_descriptor, FaceIndexMap> face_;
};

// The face normals and degenerate faces of `a`, whose vertices and faces
// `number` has filled: what classification reads.
template <typename ConcurrencyTag, typename TriangleMesh, typename VertexPointMap, typename Numbering,
          typename GeomTraits>
void fill_face_arrays(const TriangleMesh& tm, VertexPointMap vpm, const Numbering& number, const GeomTraits& gt,
                      Mesh_arrays<TriangleMesh, GeomTraits>& a)
{
  typedef typename Mesh_arrays<TriangleMesh, GeomTraits>::Vector_3 Vector_3;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  auto to_array = [](const Vector_3& v) {
    return std::array<double, 3>{{CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())}};
  };
  auto vector = gt.construct_vector_3_object();
  auto cross = gt.construct_cross_product_vector_3_object();
  auto scaled = gt.construct_scaled_vector_3_object();

  a.face_normals.resize(a.faces.size());
  std::vector<char> degenerate(a.faces.size(), 0);
  for_each_index<ConcurrencyTag>(a.faces.size(), [&](std::size_t i) {
    const halfedge_descriptor h = halfedge(a.faces[i], tm);
    const auto& p = get(vpm, source(h, tm));
    Vector_3 u = vector(p, get(vpm, target(h, tm)));
    Vector_3 v = vector(p, get(vpm, target(next(h, tm), tm)));
    if(const int e = normal_scale_exponent(to_array(u), to_array(v))) {
      const typename GeomTraits::FT scale(std::ldexp(1.0, e));
      u = scaled(u, scale);
      v = scaled(v, scale);
    }
    const Vector_3 n = cross(u, v);
    if(is_degenerate_normal(to_array(u), to_array(v), to_array(n))) {
      a.face_normals[i] = CGAL::NULL_VECTOR;
      degenerate[i] = 1;
    } else {
      a.face_normals[i] = n;
    }
  });

  for(std::size_t i = 0; i < a.faces.size(); ++i) {
    if(!degenerate[i])
      continue;
    std::array<std::pair<double, std::size_t>, 3> by_length;
    int k = 0;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(a.faces[i], tm), tm)) {
      if(k == 3)
        break;
      const auto g = face(opposite(h, tm), tm);
      const double length = CGAL::to_double(gt.compute_squared_distance_3_object()(
                              get(vpm, source(h, tm)), get(vpm, target(h, tm))));
      by_length[k++] = {std::isfinite(length) ? -length : 0.0, number.face_or_npos(g)};
    }
    // stable_sort: equal lengths keep the order around the face, deterministically.
    std::stable_sort(by_length.begin(), by_length.begin() + k,
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    typename Mesh_arrays<TriangleMesh, GeomTraits>::Degenerate_face d{i, {{npos, npos, npos}}};
    for(int j = 0; j < k; ++j)
      d.neighbor[j] = by_length[j].second;
    a.degenerate_faces.push_back(d);
  }
}

// Works on any mesh the index maps index, including a Surface_mesh with
// removed elements (see Element_numbering).
template <typename ConcurrencyTag, typename TriangleMesh, typename VertexPointMap,
          typename VertexIndexMap, typename FaceIndexMap, typename GeomTraits>
Mesh_arrays<TriangleMesh, GeomTraits>
make_mesh_arrays(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
                 const GeomTraits& gt)
{
  Mesh_arrays<TriangleMesh, GeomTraits> a;
  const Mesh_numbering<TriangleMesh, VertexIndexMap, FaceIndexMap> number(tm, vim, fim, a);
  fill_face_arrays<ConcurrencyTag>(tm, vpm, number, gt, a);
  a.edges.reserve(num_edges(tm));
  a.edge_table.reserve(num_edges(tm));
  for(auto e : edges(tm)) {
    a.edges.push_back(e);
    number.edge(tm, e, a.edge_table.emplace_back());
  }
  return a;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_MESH_ARRAYS_H
