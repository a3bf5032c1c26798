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

template <typename TriangleMesh, typename GeomTraits>
struct Mesh_arrays
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GeomTraits::Vector_3 Vector_3;

  struct Edge
  {
    std::array<std::size_t, 2> face;    // face[1] is npos on the mesh boundary
    std::array<std::size_t, 2> vertex;
  };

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

// With `with_edge_table` false, `edges` and `edge_table` stay empty: a single
// classification reads the edges once straight from the mesh instead.
template <typename ConcurrencyTag, typename TriangleMesh, typename VertexPointMap,
          typename VertexIndexMap, typename FaceIndexMap, typename GeomTraits>
Mesh_arrays<TriangleMesh, GeomTraits>
make_mesh_arrays(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
                 const GeomTraits& gt, bool with_edge_table = true)
{
  typedef Mesh_arrays<TriangleMesh, GeomTraits> Arrays;
  typedef typename Arrays::Vector_3 Vector_3;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  Arrays a;
  a.vertices.resize(num_vertices(tm));
  for(auto v : vertices(tm))
    a.vertices[get(vim, v)] = v;
  a.faces.resize(num_faces(tm));
  for(auto f : faces(tm))
    a.faces[get(fim, f)] = f;

  auto to_array = [](const Vector_3& v) {
    return std::array<double, 3>{{CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())}};
  };
  auto vector = gt.construct_vector_3_object();
  auto cross = gt.construct_cross_product_vector_3_object();

  a.face_normals.resize(a.faces.size());
  std::vector<char> degenerate(a.faces.size(), 0);
  for_each_index<ConcurrencyTag>(a.faces.size(), [&](std::size_t i) {
    const halfedge_descriptor h = halfedge(a.faces[i], tm);
    const auto& p = get(vpm, source(h, tm));
    const Vector_3 u = vector(p, get(vpm, target(h, tm)));
    const Vector_3 v = vector(p, get(vpm, target(next(h, tm), tm)));
    const Vector_3 n = cross(u, v);
    if(is_degenerate_normal(to_array(u), to_array(v), to_array(n))) {
      a.face_normals[i] = CGAL::NULL_VECTOR;
      degenerate[i] = 1;
    } else {
      a.face_normals[i] = n;
    }
  });

  if(with_edge_table) {
    a.edges.reserve(num_edges(tm));
    a.edge_table.reserve(num_edges(tm));
    for(auto e : edges(tm)) {
      halfedge_descriptor h = halfedge(e, tm);
      if(is_border(h, tm))
        h = opposite(h, tm);
      const auto g = face(opposite(h, tm), tm);
      a.edges.push_back(e);
      a.edge_table.push_back({{{get(fim, face(h, tm)),
                                g == boost::graph_traits<TriangleMesh>::null_face() ? npos : std::size_t(get(fim, g))}},
                              {{get(vim, source(h, tm)), get(vim, target(h, tm))}}});
    }
  }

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
      by_length[k++] = {std::isfinite(length) ? -length : 0.0,
                        g == boost::graph_traits<TriangleMesh>::null_face() ? npos : std::size_t(get(fim, g))};
    }
    // stable_sort: equal lengths keep the order around the face, deterministically.
    std::stable_sort(by_length.begin(), by_length.begin() + k,
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    typename Arrays::Degenerate_face d{i, {{npos, npos, npos}}};
    for(int j = 0; j < k; ++j)
      d.neighbor[j] = by_length[j].second;
    a.degenerate_faces.push_back(d);
  }
  return a;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_MESH_ARRAYS_H
