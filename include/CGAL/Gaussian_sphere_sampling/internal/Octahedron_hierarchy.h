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
// The recursively subdivided octahedron behind `Gauss_sphere`, in its canonical
// (unrotated) orientation. Not part of the documented interface.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_OCTAHEDRON_HIERARCHY_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_OCTAHEDRON_HIERARCHY_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

using Direction_array = std::array<double, 3>;

inline Direction_array cross(const Direction_array& u, const Direction_array& v)
{
  return {{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
}

inline double dot(const Direction_array& u, const Direction_array& v)
{
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

// Angle between two unit vectors in degrees; atan2 stays accurate for the small
// angles of fine levels, where acos would lose half the digits.
inline double angle_in_degrees(const Direction_array& u, const Direction_array& v)
{
  const Direction_array c = cross(u, v);
  return std::atan2(std::sqrt(dot(c, c)), dot(u, v)) * 180.0 / 3.14159265358979323846;
}

// All levels 0..L of the subdivision, stored level after level so that the
// children of triangle `t` of level `l` are triangles `4t+0..4t+3` of level
// `l+1`: the point location of `Gauss_sphere` descends this tree.
// For a parent (a,b,c) with edge midpoints m_ab, m_bc, m_ca the children are
// (a,m_ab,m_ca), (m_ab,b,m_bc), (m_ca,m_bc,c) and the centre (m_ab,m_bc,m_ca);
// every triangle is counterclockwise seen from outside the sphere.
struct Octahedron_hierarchy
{
  using Index = std::uint32_t;
  using Triangle = std::array<Index, 3>;

  std::size_t level = 0;
  std::vector<Direction_array> vertices;  // unit vectors, canonical orientation
  std::vector<Triangle> triangles;        // all levels, level l from offset(l)
  std::vector<Triangle> leaf_neighbors;   // across edge i = (v_i, v_{i+1}) of each leaf
  double epsilon_degrees = 0;             // largest angle inside one leaf triangle

  static std::size_t count(std::size_t l) { return std::size_t(8) << (2 * l); }
  static std::size_t offset(std::size_t l) { return (count(l) - 8) / 3; }

  std::size_t number_of_leaves() const { return count(level); }
  const Triangle& leaf(std::size_t t) const { return triangles[offset(level) + t]; }
};

inline Octahedron_hierarchy build_octahedron_hierarchy(std::size_t level)
{
  using Index = Octahedron_hierarchy::Index;
  using Triangle = Octahedron_hierarchy::Triangle;

  Octahedron_hierarchy h;
  h.level = level;
  h.vertices = {{{1, 0, 0}}, {{-1, 0, 0}}, {{0, 1, 0}}, {{0, -1, 0}}, {{0, 0, 1}}, {{0, 0, -1}}};
  h.triangles.reserve(Octahedron_hierarchy::offset(level + 1));

  // Octant o holds the directions whose x, y, z signs are given by bits 0, 1, 2
  // of o (bit set: negative), so that the first step of point location is three
  // sign tests.
  for(Index o = 0; o < 8; ++o) {
    const Index x = (o & 1) ? 1 : 0, y = (o & 2) ? 3 : 2, z = (o & 4) ? 5 : 4;
    const int negatives = int(o & 1) + int((o >> 1) & 1) + int((o >> 2) & 1);
    h.triangles.push_back(negatives % 2 == 0 ? Triangle{{x, y, z}} : Triangle{{x, z, y}});
  }

  for(std::size_t l = 0; l < level; ++l) {
    // Midpoints are shared by the two triangles of an edge, so that the sphere
    // is a closed triangulation with 4^(L+1)+2 vertices.
    std::unordered_map<std::uint64_t, Index> midpoint_of_edge;
    auto midpoint = [&](Index i, Index j) {
      const std::uint64_t key = (std::uint64_t(std::min(i, j)) << 32) | std::max(i, j);
      auto it = midpoint_of_edge.find(key);
      if(it != midpoint_of_edge.end())
        return it->second;
      const Direction_array& a = h.vertices[i];
      const Direction_array& b = h.vertices[j];
      Direction_array m{{a[0] + b[0], a[1] + b[1], a[2] + b[2]}};
      const double n = std::sqrt(dot(m, m));
      m = {{m[0] / n, m[1] / n, m[2] / n}};  // pushed onto the sphere (paper, Section 3.2)
      const Index id = Index(h.vertices.size());
      h.vertices.push_back(m);
      midpoint_of_edge.emplace(key, id);
      return id;
    };
    const std::size_t begin = Octahedron_hierarchy::offset(l);
    const std::size_t end = Octahedron_hierarchy::offset(l + 1);
    for(std::size_t t = begin; t < end; ++t) {
      const Triangle parent = h.triangles[t];
      const Index a = parent[0], b = parent[1], c = parent[2];
      const Index ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      h.triangles.push_back({{a, ab, ca}});
      h.triangles.push_back({{ab, b, bc}});
      h.triangles.push_back({{ca, bc, c}});
      h.triangles.push_back({{ab, bc, ca}});
    }
  }

  // Adjacency of the leaves, for the walk that makes point location exact.
  const std::size_t first_leaf = Octahedron_hierarchy::offset(level);
  const std::size_t leaves = Octahedron_hierarchy::count(level);
  std::unordered_map<std::uint64_t, Index> leaf_of_directed_edge;
  leaf_of_directed_edge.reserve(3 * leaves);
  for(std::size_t t = 0; t < leaves; ++t) {
    const Triangle& tr = h.triangles[first_leaf + t];
    for(int i = 0; i < 3; ++i)
      leaf_of_directed_edge.emplace((std::uint64_t(tr[i]) << 32) | tr[(i + 1) % 3], Index(t));
  }
  h.leaf_neighbors.resize(leaves);
  for(std::size_t t = 0; t < leaves; ++t) {
    const Triangle& tr = h.triangles[first_leaf + t];
    for(int i = 0; i < 3; ++i) {
      h.leaf_neighbors[t][i] = leaf_of_directed_edge.at((std::uint64_t(tr[(i + 1) % 3]) << 32) | tr[i]);
      // A spherical triangle smaller than a hemisphere is as wide as its longest edge.
      h.epsilon_degrees = (std::max)(h.epsilon_degrees,
                                     angle_in_degrees(h.vertices[tr[i]], h.vertices[tr[(i + 1) % 3]]));
    }
  }
  return h;
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_OCTAHEDRON_HIERARCHY_H
