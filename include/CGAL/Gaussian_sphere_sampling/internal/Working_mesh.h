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
// The mesh that the iterations of the approximation transform: a
// Surface_mesh whose every vertex remembers which input vertex it is, so that
// the output's vertices are input vertices with their coordinates untouched.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_WORKING_MESH_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_WORKING_MESH_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

template <typename GeomTraits>
struct Working_mesh
{
  typedef CGAL::Surface_mesh<typename GeomTraits::Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Edge_index Edge;
  typedef typename Mesh::Face_index Face;

  Mesh mesh;
  typename Mesh::template Property_map<Vertex, std::size_t> input;  // input vertex number

  Working_mesh() { input = mesh.template add_property_map<Vertex, std::size_t>("v:gss_input", 0).first; }
  Working_mesh(const Working_mesh& other) : mesh(other.mesh)
  {
    input = mesh.template property_map<Vertex, std::size_t>("v:gss_input").first;
  }
  Working_mesh& operator=(const Working_mesh& other)
  {
    mesh = other.mesh;
    input = mesh.template property_map<Vertex, std::size_t>("v:gss_input").first;
    return *this;
  }
};

// Copies `tm` into a working mesh; `input_vertices[i]` is the input vertex
// behind the vertex of input number i.
template <typename GeomTraits, typename TriangleMesh, typename VertexPointMap>
Working_mesh<GeomTraits>
make_working_mesh(const TriangleMesh& tm, VertexPointMap vpm,
                  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& input_vertices)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor input_vertex;
  typedef typename Working_mesh<GeomTraits>::Vertex Vertex;
  Working_mesh<GeomTraits> w;
  std::vector<std::pair<input_vertex, Vertex>> v2v;
  CGAL::copy_face_graph(tm, w.mesh,
                        CGAL::parameters::vertex_point_map(vpm).vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  input_vertices.clear();
  input_vertices.reserve(v2v.size());
  for(const auto& p : v2v) {
    put(w.input, p.second, input_vertices.size());
    input_vertices.push_back(p.first);
  }
  return w;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_WORKING_MESH_H
