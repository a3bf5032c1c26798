// Meshes made in the tests and CGAL's real meshes, shared by the test files.

#ifndef GSS_TEST_MESHES_H
#define GSS_TEST_MESHES_H

#include <CGAL/Gaussian_sphere_sampling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <catch2/catch.hpp>

#include <array>
#include <map>
#include <string>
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

} // namespace gss_test

#endif // GSS_TEST_MESHES_H
