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

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_GAUSS_SPHERE_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_GAUSS_SPHERE_H

#include <CGAL/Gaussian_sphere_sampling/internal/Octahedron_hierarchy.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Random.h>
#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {

/*!
\ingroup PkgGaussianSphereSamplingRef

\brief The Gaussian sphere, regularly sampled and triangulated by recursive
subdivision of a regular octahedron, in an arbitrary orientation.

At level `L` each of the 8 faces of the octahedron is split `L` times into four,
the new vertices being pushed onto the unit sphere: the sphere then has
`8 * 4^L` *Gauss triangles* and `4^(L+1) + 2` *Gauss vertices* (levels 1, 2, 3
are the 32, 128 and 512 samples of the paper). The only query is
`pierced_triangle()`: the Gauss triangle that a direction pierces.

The angular size of a Gauss triangle is the paper's \f$ \epsilon \f$, returned
by `epsilon()`, in degrees: the largest angle between two directions inside one
Gauss triangle.

| level | Gauss triangles | \f$ \epsilon \f$ (degrees) |
|------:|----------------:|-------------------:|
| 0 | 8 | 90.000 |
| 1 | 32 | 60.000 |
| 2 | 128 | 33.557 |
| 3 | 512 | 17.341 |
| 4 | 2048 | 8.746 |
| 5 | 8192 | 4.383 |
| 6 | 32768 | 2.192 |
| 7 | 131072 | 1.096 |
| 8 | 524288 | 0.548 |

The table is printed by the test suite (test case "epsilon table") from the
triangulation itself.

A `Gauss_sphere` has value semantics and is cheap to copy: copies share their
immutable triangulation, and changing the orientation of one copy builds new
rotated data for that copy only.

\tparam GeomTraits a model of `Kernel`. With
`CGAL::Exact_predicates_inexact_constructions_kernel` the point location is exact
with respect to the stored triangulation.

\cgalHeading{Memory}
About 150 bytes per Gauss triangle (every level of the subdivision is kept for
the descent, with cached edge-plane normals): 78 MB at level 8 (105 MB at the
peak of construction, measured), 76 KB at level 3.
*/
template <typename GeomTraits>
class Gauss_sphere
{
public:
  /// \name Types
  /// @{

  /// The geometric traits class, the template parameter `GeomTraits`.
  typedef GeomTraits Geom_traits;
  /// The number type of the kernel.
  typedef typename GeomTraits::FT FT;
  /// A direction: only the direction of a vector matters to the queries, not its length.
  typedef typename GeomTraits::Vector_3 Vector_3;
  /// A rotation about the origin.
  typedef typename GeomTraits::Aff_transformation_3 Aff_transformation_3;
  /// Identifies a Gauss triangle: an integer in `[0, number_of_triangles())`.
  typedef std::size_t Triangle_id;
  /// @}

  /// The finest level: 524,288 Gauss triangles, \f$ \epsilon \f$ = 0.548 degrees.
  static constexpr std::size_t max_level = 8;

  /// What `pierced_triangle()` returns for the zero vector and for a vector
  /// with a non-finite coordinate: a value that is no Gauss triangle.
  static constexpr Triangle_id null_triangle = (std::numeric_limits<std::size_t>::max)();

  /// \name Creation
  /// @{

  /// builds the sphere of level `level` in its canonical orientation, the
  /// octahedron's vertices on the coordinate axes.
  /// \param level the subdivision level
  /// \pre `level <= max_level`
  /// \throws std::invalid_argument if `level > max_level` (in every build, not only in debug)
  ///
  /// The triangulation of each level is built once per program, on first use,
  /// and shared by all spheres of that level (under a lock, so that spheres
  /// can be built from several threads).
  explicit Gauss_sphere(std::size_t level = 2)
    : hierarchy_(shared_hierarchy(level))
  {
    set_rotation(Aff_transformation_3(CGAL::IDENTITY));
  }

  /// builds the sphere of level `level` rotated by `rotation`.
  /// \param level the subdivision level
  /// \param rotation the orientation, applied to the canonical one
  /// \pre `level <= max_level`, and `rotation` is a rotation about the origin
  /// (see `set_rotation()`).
  /// \throws std::invalid_argument if `level > max_level`
  Gauss_sphere(std::size_t level, const Aff_transformation_3& rotation)
    : hierarchy_(shared_hierarchy(level))
  {
    set_rotation(rotation);
  }

  /// builds the sphere of level `level` in an orientation drawn uniformly from
  /// all rotations with `rng`.
  /// \param level the subdivision level
  /// \param rng the random generator; three numbers are drawn from it
  /// \pre `level <= max_level`
  /// \throws std::invalid_argument if `level > max_level`
  Gauss_sphere(std::size_t level, CGAL::Random& rng)
    : hierarchy_(shared_hierarchy(level))
  {
    set_random_rotation(rng);
  }
  /// @}

  /// \name Orientation
  /// @{

  /// orients the sphere by `rotation`, applied to the canonical orientation.
  /// \param rotation the new orientation
  /// \pre `rotation` is a rotation about the origin: no translation, a linear
  /// part whose columns are orthonormal within 1e-9, and a positive determinant.
  /// Checked by `CGAL_precondition` in debug builds only.
  ///
  /// \cgalHeading{Complexity}
  /// Linear in `number_of_triangles()`: the rotated Gauss vertices and the
  /// planes of all Gauss edges are recomputed for this sphere (copies made
  /// before keep their orientation).
  void set_rotation(const Aff_transformation_3& rotation)
  {
    Matrix m;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        m[i][j] = CGAL::to_double(rotation.m(i, j));
    check_rotation(m, rotation);
    rotation_ = rotation;
    rotate(m);
  }

  /// orients the sphere by a rotation drawn uniformly from all rotations with
  /// `rng`, whatever its current orientation.
  /// \param rng the random generator; three numbers are drawn from it
  ///
  /// \cgalHeading{Complexity}
  /// Linear in `number_of_triangles()`, as `set_rotation()`.
  void set_random_rotation(CGAL::Random& rng)
  {
    // Uniform unit quaternion (Shoemake, Graphics Gems III): three uniform
    // numbers give a point uniformly distributed on S^3, hence a rotation
    // uniformly distributed in SO(3).
    const double two_pi = 6.28318530717958647692;
    const double u1 = rng.get_double(), u2 = rng.get_double(), u3 = rng.get_double();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    const double w = a * std::sin(two_pi * u2), x = a * std::cos(two_pi * u2);
    const double y = b * std::sin(two_pi * u3), z = b * std::cos(two_pi * u3);
    Matrix m = {{{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)}},
                 {{2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)}},
                 {{2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}}};
    rotation_ = Aff_transformation_3(m[0][0], m[0][1], m[0][2],
                                     m[1][0], m[1][1], m[1][2],
                                     m[2][0], m[2][1], m[2][2]);
    rotate(m);
  }

  /// \returns the rotation from the canonical orientation to the current one.
  const Aff_transformation_3& rotation() const { return rotation_; }
  /// @}

  /// \name Access
  /// @{

  /// \returns the subdivision level.
  std::size_t level() const { return hierarchy_->level; }

  /// \returns the number of Gauss triangles, `8 * 4^level()`.
  std::size_t number_of_triangles() const { return hierarchy_->number_of_leaves(); }

  /// \returns the number of Gauss vertices, `4^(level()+1) + 2`.
  std::size_t number_of_vertices() const { return hierarchy_->vertices.size(); }

  /// \param i a Gauss vertex index
  /// \returns the `i`-th Gauss vertex, a unit vector (up to rounding) in the current orientation.
  /// \pre `i < number_of_vertices()`
  Vector_3 vertex(std::size_t i) const
  {
    const auto& v = data_->vertices[i];
    return Vector_3(v[0], v[1], v[2]);
  }

  /// \param t a Gauss triangle
  /// \returns the indices of the three Gauss vertices of Gauss triangle `t`,
  /// counterclockwise seen from outside the sphere.
  /// \pre `t < number_of_triangles()`
  std::array<std::size_t, 3> triangle(Triangle_id t) const
  {
    const auto& tr = hierarchy_->leaf(t);
    return {{tr[0], tr[1], tr[2]}};
  }

  /// \param t a Gauss triangle
  /// \returns the Gauss triangles across the edges `(v0,v1)`, `(v1,v2)` and
  /// `(v2,v0)` of `t`, where `(v0,v1,v2)` is `triangle(t)`.
  /// \pre `t < number_of_triangles()`
  std::array<Triangle_id, 3> neighbors(Triangle_id t) const
  {
    const auto& n = hierarchy_->leaf_neighbors[t];
    return {{n[0], n[1], n[2]}};
  }

  /// \returns the paper's \f$ \epsilon \f$ for this level, in degrees: the largest angle
  /// between two directions inside one Gauss triangle (see the table above).
  double epsilon() const { return hierarchy_->epsilon_degrees; }

  /// \param level a subdivision level
  /// \returns the \f$ \epsilon \f$ of level `level`, in degrees, without building a sphere
  /// the caller keeps (the level's triangulation is built and cached if it was not yet).
  /// \pre `level <= max_level`
  /// \throws std::invalid_argument if `level > max_level`
  static double epsilon(std::size_t level) { return shared_hierarchy(level)->epsilon_degrees; }
  /// @}

  /// \name Queries
  /// @{

  /*!
  returns the Gauss triangle that the direction `d` pierces, or `null_triangle`
  when `d` is the zero vector or has a non-finite coordinate.

  \param d a direction; its length does not matter
  \returns a Gauss triangle in `[0, number_of_triangles())`, or `null_triangle`

  The result is exact with respect to the stored triangulation: the returned
  spherical triangle contains `d` (`contains(pierced_triangle(d), d)` is true);
  a direction on an edge or a vertex shared by several Gauss triangles gets one of
  them. Only the direction of `d` matters, not its length.

  \cgalHeading{Complexity}
  `O(level())`: three sign tests per level on the way down the subdivision, a
  few more to certify the answer; the exact predicate of the kernel is called
  only when a direction is within about 1e-14 radians of a Gauss edge.
  */
  Triangle_id pierced_triangle(const Vector_3& d) const
  {
    Query q;
    if(!make_query(d, q))
      return null_triangle;

    // First step: the octant, by the signs of the coordinates of d in the frame
    // of the rotated octahedron. An octant chosen wrongly for a direction on its
    // border is corrected by the walk below.
    const Data& data = *data_;
    std::size_t t = (dot_approx(data.vertices[0], q) < 0 ? 1 : 0)
                  | (dot_approx(data.vertices[2], q) < 0 ? 2 : 0)
                  | (dot_approx(data.vertices[4], q) < 0 ? 4 : 0);

    // Down the subdivision: one child is a corner triangle when d is on its side
    // of the corner's inner edge, otherwise it is the centre triangle.
    const std::size_t L = level();
    for(std::size_t l = 0; l < L; ++l) {
      const std::size_t node = internal::Octahedron_hierarchy::offset(l) + t;
      const Inner_edges& inner = data.inner_edges[node];
      std::size_t child = 3;
      for(std::size_t k = 0; k < 3; ++k) {
        if(side(inner.normal[k], q, [&] { return inner_edge_vertices(node, k); }) > 0) {
          child = k;
          break;
        }
      }
      t = 4 * t + child;
    }

    // The leaf reached is certified against its own three edges: the edges of a
    // coarser level are not exactly those of the leaves (midpoints are rounded
    // onto the sphere), so a direction within rounding of a coarse edge may need
    // a step or two to the neighbour.
    for(std::size_t step = 0; step < max_walk_steps; ++step) {
      const int edge = first_violated_edge(t, q);
      if(edge < 0)
        return t;
      t = hierarchy_->leaf_neighbors[t][edge];
    }
    for(std::size_t s = 0; s < number_of_triangles(); ++s)  // never reached on a valid triangulation
      if(first_violated_edge(s, q) < 0)
        return s;
    return t;
  }

  /// \param t a Gauss triangle
  /// \param d a direction; its length does not matter
  /// \returns whether the closed spherical triangle `t` contains the direction
  /// `d`, exactly with respect to the stored triangulation; `false` for the
  /// zero vector and for a vector with a non-finite coordinate.
  /// \pre `t < number_of_triangles()`
  bool contains(Triangle_id t, const Vector_3& d) const
  {
    Query q;
    return make_query(d, q) && first_violated_edge(t, q) < 0;
  }
  /// @}

private:
  typedef std::array<std::array<double, 3>, 3> Matrix;
  typedef internal::Direction_array Direction_array;

  struct Inner_edges
  {
    std::array<Direction_array, 3> normal;  // of the inner edge of corner child k, positive towards the corner
  };

  // Everything that depends on the orientation, shared by copies.
  struct Data
  {
    std::vector<Direction_array> vertices;      // rotated Gauss vertices
    std::vector<Inner_edges> inner_edges;       // one per non-leaf triangle
    std::vector<std::array<Direction_array, 3>> leaf_edges;  // one per leaf: edge plane normals
  };

  struct Query
  {
    const Vector_3* exact;   // the direction, for the kernel's predicate
    Direction_array approx;  // the same, as doubles
    double bound;            // a sign of a filtered test larger than this is certain
  };

  static constexpr std::size_t max_walk_steps = 64;

  static std::shared_ptr<const internal::Octahedron_hierarchy> shared_hierarchy(std::size_t level)
  {
    if(level > max_level)
      throw std::invalid_argument("Gauss_sphere: level " + std::to_string(level) +
                                  " exceeds the maximum level " + std::to_string(max_level));
    // One triangulation per level for the whole program: spheres of the same
    // level differ only in orientation.
    static std::array<std::shared_ptr<const internal::Octahedron_hierarchy>, max_level + 1> cache;
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    if(!cache[level])
      cache[level] = std::make_shared<const internal::Octahedron_hierarchy>(
                       internal::build_octahedron_hierarchy(level));
    return cache[level];
  }

  static void check_rotation(const Matrix& m, const Aff_transformation_3& r)
  {
    CGAL_USE(r);
    CGAL_precondition(CGAL::to_double(r.m(0, 3)) == 0 && CGAL::to_double(r.m(1, 3)) == 0 &&
                      CGAL::to_double(r.m(2, 3)) == 0);
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) {
        const double d = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
        CGAL_precondition(std::abs(d - (i == j ? 1.0 : 0.0)) < 1e-9);
        CGAL_USE(d);
      }
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                     - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                     + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    CGAL_precondition(det > 0);
    CGAL_USE(det);
  }

  void rotate(const Matrix& m)
  {
    const internal::Octahedron_hierarchy& h = *hierarchy_;
    auto data = std::make_shared<Data>();
    data->vertices.resize(h.vertices.size());
    for(std::size_t i = 0; i < h.vertices.size(); ++i) {
      const Direction_array& v = h.vertices[i];
      for(int r = 0; r < 3; ++r)
        data->vertices[i][r] = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2];
    }
    const auto& V = data->vertices;
    const std::size_t internal_nodes = internal::Octahedron_hierarchy::offset(h.level);
    data->inner_edges.resize(internal_nodes);
    for(std::size_t node = 0; node < internal_nodes; ++node)
      for(std::size_t k = 0; k < 3; ++k) {
        const auto e = inner_edge_vertices(h, node, k);
        data->inner_edges[node].normal[k] = internal::cross(V[e[0]], V[e[1]]);
      }
    data->leaf_edges.resize(h.number_of_leaves());
    for(std::size_t t = 0; t < h.number_of_leaves(); ++t) {
      const auto& tr = h.leaf(t);
      for(int i = 0; i < 3; ++i)
        data->leaf_edges[t][i] = internal::cross(V[tr[i]], V[tr[(i + 1) % 3]]);
    }
    data_ = std::move(data);
  }

  // The inner edge of corner child k of `node`, oriented so that the corner lies
  // to its left: with the centre child (m_ab, m_bc, m_ca) it is (m_ab, m_ca) for
  // corner a, (m_bc, m_ab) for b and (m_ca, m_bc) for c.
  static std::array<std::size_t, 2>
  inner_edge_vertices(const internal::Octahedron_hierarchy& h, std::size_t node, std::size_t k)
  {
    std::size_t l = 0;
    while(internal::Octahedron_hierarchy::offset(l + 1) <= node)
      ++l;
    const std::size_t local = node - internal::Octahedron_hierarchy::offset(l);
    const auto& centre = h.triangles[internal::Octahedron_hierarchy::offset(l + 1) + 4 * local + 3];
    static const int from[3] = {0, 1, 2}, to[3] = {2, 0, 1};
    return {{centre[from[k]], centre[to[k]]}};
  }

  std::array<std::size_t, 2> inner_edge_vertices(std::size_t node, std::size_t k) const
  {
    return inner_edge_vertices(*hierarchy_, node, k);
  }

  static double dot_approx(const Direction_array& n, const Query& q) { return internal::dot(n, q.approx); }

  bool make_query(const Vector_3& d, Query& q) const
  {
    q.exact = &d;
    q.approx = {{CGAL::to_double(d.x()), CGAL::to_double(d.y()), CGAL::to_double(d.z())}};
    const double m = (std::max)({std::abs(q.approx[0]), std::abs(q.approx[1]), std::abs(q.approx[2])});
    if(!std::isfinite(m))
      return false;
    if(m == 0 && CGAL::is_zero(d.x()) && CGAL::is_zero(d.y()) && CGAL::is_zero(d.z()))
      return false;
    // |dot(fl(u x v), d) - det(u, v, d)| < 4e-15 * max|d_i| for unit u, v; the
    // margin covers it. Outside [1e-150, 1e150] products may underflow or
    // overflow: every test then goes to the exact predicate.
    q.bound = (m > 1e-150 && m < 1e150) ? 1e-14 * m : std::numeric_limits<double>::infinity();
    return true;
  }

  // Sign of det(u, v, d): filtered by the cached normal u x v, exact otherwise.
  // The edge's vertices are looked up only when the filter fails.
  template <typename EdgeVertices>
  int side(const Direction_array& normal, const Query& q, const EdgeVertices& edge_vertices) const
  {
    const double s = dot_approx(normal, q);
    if(s > q.bound)
      return 1;
    if(s < -q.bound)
      return -1;
    const std::array<std::size_t, 2> uv = edge_vertices();
    const CGAL::Orientation o =
      GeomTraits().orientation_3_object()(vertex(uv[0]), vertex(uv[1]), *q.exact);
    return o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0);
  }

  int first_violated_edge(std::size_t t, const Query& q) const
  {
    const auto& tr = hierarchy_->leaf(t);
    const auto& normals = data_->leaf_edges[t];
    for(int i = 0; i < 3; ++i)
      if(side(normals[i], q, [&] { return std::array<std::size_t, 2>{{tr[i], tr[(i + 1) % 3]}}; }) < 0)
        return i;
    return -1;
  }

  std::shared_ptr<const internal::Octahedron_hierarchy> hierarchy_;
  std::shared_ptr<const Data> data_;
  Aff_transformation_3 rotation_;
};

} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_GAUSS_SPHERE_H
