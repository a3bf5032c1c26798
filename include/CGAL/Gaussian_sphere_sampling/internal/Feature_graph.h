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
// The feature edges of a working mesh and the boundary cycles of its
// partitions, read from them (paper, Section 6: "the orientation of the
// partition boundaries is given by the half-edges of the feature edges").

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FEATURE_GRAPH_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FEATURE_GRAPH_H

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

template <typename Mesh>
struct Feature_graph
{
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Edge_index Edge;

  const Mesh* mesh;
  std::vector<char> is_feature;  // by edge index

  Feature_graph(const Mesh& m, std::vector<char> feature) : mesh(&m), is_feature(std::move(feature)) {}

  bool feature(Edge e) const { return is_feature[e.idx()] != 0; }
  bool feature(Halfedge h) const { return feature(mesh->edge(h)); }
  void set_feature(Edge e, bool f) { is_feature[e.idx()] = f; }

  // The number of feature edges incident to v.
  std::size_t degree(Vertex v) const
  {
    std::size_t d = 0;
    for(Halfedge h : halfedges_around_target(v, *mesh))
      d += feature(h);
    return d;
  }

  // The halfedge that follows h on the boundary of h's partition: turning
  // around target(h) through the partition's faces to the next feature edge.
  // h must be a non-border halfedge of a feature edge.
  Halfedge next_on_boundary(Halfedge h) const
  {
    Halfedge g = mesh->next(h);
    while(!feature(g))
      g = mesh->next(mesh->opposite(g));
    return g;
  }
};

// The boundary cycles of all partitions, each as its halfedges in order
// (counterclockwise around the partition). Border halfedges belong to no
// partition and appear in no cycle; border edges appear through their
// non-border halfedge.
template <typename Mesh>
std::vector<std::vector<typename Mesh::Halfedge_index>>
partition_boundary_cycles(const Feature_graph<Mesh>& g)
{
  typedef typename Mesh::Halfedge_index Halfedge;
  const Mesh& m = *g.mesh;
  std::vector<std::vector<Halfedge>> cycles;
  std::vector<char> visited(m.number_of_halfedges(), 0);
  for(Halfedge h : halfedges(m)) {
    if(visited[h.idx()] || m.is_border(h) || !g.feature(h))
      continue;
    std::vector<Halfedge> cycle;
    Halfedge c = h;
    do {
      visited[c.idx()] = 1;
      cycle.push_back(c);
      c = g.next_on_boundary(c);
    } while(c != h);
    cycles.push_back(std::move(cycle));
  }
  return cycles;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_FEATURE_GRAPH_H
