// Meshes made in the tests and CGAL's real meshes, shared by the test files.

#ifndef GSS_TEST_MESHES_H
#define GSS_TEST_MESHES_H

#include <CGAL/Gaussian_sphere_sampling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace GSS = CGAL::Gaussian_sphere_sampling;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace params = CGAL::parameters;

namespace gss_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Surface_mesh>::edge_descriptor SM_edge;
typedef boost::graph_traits<Surface_mesh>::vertex_descriptor SM_vertex;
typedef boost::graph_traits<Surface_mesh>::face_descriptor SM_face;

struct Soup
{
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

template <typename Mesh>
Mesh to_mesh(const Soup& soup)
{
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, m);
  return m;
}

// The surface of [0,n]^3, each side an n x n grid of squares cut into two
// triangles, outward oriented. Its flat sides have exactly axis-aligned normals.
inline Soup subdivided_cube(int n)
{
  Soup soup;
  std::map<std::array<int, 3>, std::size_t> index;
  auto vertex = [&](std::array<int, 3> p) {
    auto it = index.find(p);
    if(it != index.end())
      return it->second;
    soup.points.emplace_back(p[0], p[1], p[2]);
    return index[p] = soup.points.size() - 1;
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side <= n; side += n) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j) {
          auto p = [&](int a, int b) {
            std::array<int, 3> q;
            q[axis] = side;
            q[u] = a;
            q[v] = b;
            return vertex(q);
          };
          // (u, v, axis) is right-handed, so (u, v) counterclockwise faces +axis.
          std::array<std::size_t, 3> t1{{p(i, j), p(i + 1, j), p(i + 1, j + 1)}};
          std::array<std::size_t, 3> t2{{p(i, j), p(i + 1, j + 1), p(i, j + 1)}};
          if(side == 0) {
            std::swap(t1[1], t1[2]);
            std::swap(t2[1], t2[2]);
          }
          soup.triangles.push_back(t1);
          soup.triangles.push_back(t2);
        }
    }
  return soup;
}

// An open n x n grid on the paraboloid z = (x^2 + y^2) / (4n), so that it is
// curved but gently.
inline Soup open_grid(int n, bool curved = true)
{
  Soup soup;
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
      soup.points.emplace_back(i, j, curved ? (i * i + j * j) / (4.0 * n) : 0.0);
  auto id = [&](int i, int j) { return std::size_t(i * (n + 1) + j); };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      soup.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      soup.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return soup;
}

// A closed band around the unit circle, one face across and `height` tall:
// 2 m vertices (the bottom loop, then the top one), 2 m faces, outward
// oriented, two boundary loops.
inline Soup ring_band(std::size_t m, double height)
{
  Soup soup;
  for(int row = 0; row < 2; ++row)
    for(std::size_t i = 0; i < m; ++i) {
      const double a = 6.283185307179586 * double(i) / double(m);
      soup.points.emplace_back(std::cos(a), std::sin(a), row == 0 ? 0.0 : height);
    }
  for(std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    soup.triangles.push_back({{i, j, m + j}});
    soup.triangles.push_back({{i, m + j, m + i}});
  }
  return soup;
}

inline std::string data_file(const std::string& name)
{
  return std::string(GSS_DATA_DIR) + "/" + name;
}

// A missing or unreadable data file fails the test that needs it.
template <typename Mesh>
Mesh read_data_mesh(const std::string& name)
{
  Mesh m;
  const std::string path = data_file(name);
  INFO("reading " << path);
  REQUIRE(CGAL::IO::read_polygon_mesh(path, m));
  REQUIRE(num_faces(m) > 0);
  return m;
}

// The number of elements of a range; on a Surface_mesh with removed elements,
// num_faces() and the like count the removed ones too.
template <typename Range>
std::size_t size_of(const Range& range)
{
  return std::size_t(std::distance(range.begin(), range.end()));
}

// `name` after a smaller component, added before it, was removed by
// keep_largest_connected_components(): a Surface_mesh keeps removed elements as
// garbage, so that the native indices of the n live faces run from k to k + n - 1.
inline Surface_mesh with_removed_component(const std::string& name)
{
  Surface_mesh m = to_mesh<Surface_mesh>(subdivided_cube(2));
  const Surface_mesh big = read_data_mesh<Surface_mesh>(name);
  m += big;
  REQUIRE(PMP::keep_largest_connected_components(m, 1) == 1);
  REQUIRE(m.has_garbage());
  REQUIRE(size_of(faces(m)) == size_of(faces(big)));
  REQUIRE(size_of(vertices(m)) == size_of(vertices(big)));
  std::size_t past_the_count = 0;
  for(SM_face f : faces(m))
    past_the_count += (std::size_t(f) >= size_of(faces(m)));
  REQUIRE(past_the_count > 0);
  return m;
}

// A Surface_mesh and its garbage-collected copy number their elements
// differently: values are compared through the points of the elements' vertices.
typedef std::pair<Point_3, Point_3> Edge_points;

inline Edge_points edge_points(const Surface_mesh& m, SM_edge e)
{
  Point_3 p = m.point(source(halfedge(e, m), m)), q = m.point(target(halfedge(e, m), m));
  if(q < p)
    std::swap(p, q);
  return {p, q};
}

template <typename EdgeMap>
std::map<Edge_points, typename boost::property_traits<EdgeMap>::value_type>
by_edge_points(const Surface_mesh& m, EdgeMap map)
{
  std::map<Edge_points, typename boost::property_traits<EdgeMap>::value_type> values;
  for(SM_edge e : edges(m))
    values.emplace(edge_points(m, e), get(map, e));
  REQUIRE(values.size() == size_of(edges(m)));
  return values;
}

template <typename VertexMap>
std::map<Point_3, typename boost::property_traits<VertexMap>::value_type>
by_vertex_point(const Surface_mesh& m, VertexMap map)
{
  std::map<Point_3, typename boost::property_traits<VertexMap>::value_type> values;
  for(SM_vertex v : vertices(m))
    values.emplace(m.point(v), get(map, v));
  REQUIRE(values.size() == size_of(vertices(m)));
  return values;
}

template <typename FaceMap>
std::map<std::array<Point_3, 3>, typename boost::property_traits<FaceMap>::value_type>
by_face_points(const Surface_mesh& m, FaceMap map)
{
  std::map<std::array<Point_3, 3>, typename boost::property_traits<FaceMap>::value_type> values;
  for(SM_face f : faces(m)) {
    std::array<Point_3, 3> points;
    std::size_t i = 0;
    for(SM_vertex v : vertices_around_face(halfedge(f, m), m))
      points[i++] = m.point(v);
    std::sort(points.begin(), points.end());
    values.emplace(points, get(map, f));
  }
  REQUIRE(values.size() == size_of(faces(m)));
  return values;
}

// A closed cube with one coordinate of one corner replaced by NaN or infinity.
inline Surface_mesh cube_with_coordinate(double x)
{
  Surface_mesh m = to_mesh<Surface_mesh>(subdivided_cube(2));
  const SM_vertex v = *vertices(m).begin();
  m.point(v) = Point_3(x, m.point(v).y(), m.point(v).z());
  return m;
}

inline std::vector<double> non_finite_values()
{
  return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
}

} // namespace gss_test

#endif // GSS_TEST_MESHES_H
