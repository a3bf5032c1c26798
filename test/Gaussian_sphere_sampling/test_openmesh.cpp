// The package on OpenMesh, through CGAL's graph adaptors for
// OpenMesh::TriMesh_ArrayKernelT: the same feature edges, persistence and
// approximation as on a Surface_mesh of the same mesh, and an approximation
// written into an OpenMesh mesh with its coordinates exact.

#include "test_meshes.h"

#include <CGAL/Gaussian_sphere_sampling.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties_TriMesh_ArrayKernelT.h>

#include <array>
#include <iterator>
#include <map>
#include <set>
#include <utility>
#include <vector>

using namespace gss_test;

namespace {

// In double precision, as the package's kernel.
struct Double_traits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
typedef OpenMesh::TriMesh_ArrayKernelT<Double_traits> Open_mesh;

// The points of an OpenMesh mesh as they are. CGAL 5.5's own map for OpenMesh
// writes them rounded to float whatever the mesh's point type (and so does
// copy_face_graph() into OpenMesh, which uses it).
struct Exact_open_mesh_points
{
  typedef boost::graph_traits<Open_mesh>::vertex_descriptor key_type;
  typedef Point_3 value_type;
  typedef Point_3 reference;
  typedef boost::read_write_property_map_tag category;
  Open_mesh* mesh;
  friend Point_3 get(const Exact_open_mesh_points& m, key_type v)
  {
    const Open_mesh::Point& p = m.mesh->point(v);
    return Point_3(p[0], p[1], p[2]);
  }
  friend void put(const Exact_open_mesh_points& m, key_type v, const Point_3& p)
  {
    m.mesh->set_point(v, Open_mesh::Point(p.x(), p.y(), p.z()));
  }
};

// The same mesh, vertices and faces in the same order, each face from the
// same corner.
Open_mesh to_open_mesh(const Surface_mesh& sm)
{
  Open_mesh om;
  std::vector<Open_mesh::VertexHandle> handle(num_vertices(sm));
  for(SM_vertex v : vertices(sm)) {
    const Point_3& p = sm.point(v);
    handle[std::size_t(v)] = om.add_vertex(Open_mesh::Point(p.x(), p.y(), p.z()));
  }
  for(SM_face f : faces(sm)) {
    std::vector<Open_mesh::VertexHandle> corners;
    for(SM_vertex v : vertices_around_face(halfedge(f, sm), sm))
      corners.push_back(handle[std::size_t(v)]);
    om.add_face(corners);
  }
  REQUIRE(num_faces(om) == num_faces(sm));
  REQUIRE(num_vertices(om) == num_vertices(sm));
  return om;
}

// An edge by its end points, the lesser first: the same edge in both meshes.
template <typename Mesh>
std::pair<Point_3, Point_3> end_points(const Mesh& m, typename boost::graph_traits<Mesh>::edge_descriptor e)
{
  Point_3 p = get(CGAL::vertex_point, m, source(halfedge(e, m), m));
  Point_3 q = get(CGAL::vertex_point, m, target(halfedge(e, m), m));
  if(q < p)
    std::swap(p, q);
  return {p, q};
}

// A value by edge, keyed by the edge's end points.
typedef std::map<std::pair<Point_3, Point_3>, double> Edge_values;

template <typename Mesh>
Edge_values feature_flags(const Mesh& m)
{
  auto feature = get(CGAL::dynamic_edge_property_t<bool>(), m);
  const std::size_t count = GSS::detect_feature_edges(m, feature, params::gauss_sphere_level(2).random_seed(7));
  REQUIRE(count > 0);
  Edge_values values;
  for(auto e : edges(m))
    values[end_points(m, e)] = get(feature, e) ? 1 : 0;
  return values;
}

// The edges' persistence, and the vertices' summed.
template <typename Mesh>
std::pair<Edge_values, double> persistence(const Mesh& m)
{
  auto edge_map = get(CGAL::dynamic_edge_property_t<double>(), m);
  auto vertex_map = get(CGAL::dynamic_vertex_property_t<double>(), m);
  GSS::compute_feature_persistence(m, edge_map, vertex_map, params::number_of_iterations(20).random_seed(3));
  Edge_values values;
  for(auto e : edges(m))
    values[end_points(m, e)] = get(edge_map, e);
  double vertex_sum = 0;
  for(auto v : vertices(m))
    vertex_sum += get(vertex_map, v);
  return {values, vertex_sum};
}

} // namespace

TEST_CASE("OpenMesh: the same feature edges and persistence as a Surface_mesh", "[openmesh]")
{
  const Surface_mesh sm = read_data_mesh<Surface_mesh>("fandisk.off");
  const Open_mesh om = to_open_mesh(sm);
  {
    INFO("feature edges");
    const Edge_values a = feature_flags(sm), b = feature_flags(om);
    REQUIRE(a.size() == num_edges(sm));
    CHECK(a == b);
  }
  {
    INFO("persistence");
    const auto a = persistence(sm), b = persistence(om);
    REQUIRE(a.first.size() == num_edges(sm));
    CHECK(a == b);
  }
}

template <typename NamedParameters>
void check_same_approximation(const Surface_mesh& sm, const Open_mesh& om, const NamedParameters& np)
{
  std::vector<Point_3> ps, po;
  std::vector<std::array<std::size_t, 3>> ts, to;
  REQUIRE(GSS::approximate_triangle_mesh(sm, np.anchors(std::back_inserter(ps)).triangles(std::back_inserter(ts))));
  REQUIRE(GSS::approximate_triangle_mesh(om, np.anchors(std::back_inserter(po)).triangles(std::back_inserter(to))));
  REQUIRE(ps.size() >= 4);
  // copy_face_graph keeps the vertices' order: the same anchors in the same order
  CHECK(po == ps);
  CHECK(to == ts);

  Open_mesh out;
  REQUIRE(GSS::approximate_triangle_mesh_into(sm, out, np, params::vertex_point_map(Exact_open_mesh_points{&out})));
  CHECK(CGAL::is_valid_polygon_mesh(out));
  CHECK(num_vertices(out) == ps.size());
  CHECK(num_faces(out) == ts.size());
  std::set<Point_3> points;
  for(auto v : vertices(out))
    points.insert(get(CGAL::vertex_point, out, v));
  CHECK(points == std::set<Point_3>(ps.begin(), ps.end()));
}

TEST_CASE("OpenMesh: the same approximation as a Surface_mesh, and one written into an OpenMesh mesh",
          "[openmesh][approximation]")
{
  const Surface_mesh sm = read_data_mesh<Surface_mesh>("fandisk.off");
  const Open_mesh om = to_open_mesh(sm);
  SECTION("paper mode, level 2") { check_same_approximation(sm, om, params::gauss_sphere_level(2).random_seed(5)); }
  SECTION("error-driven, 300 vertices")
  {
    check_same_approximation(sm, om, params::target_number_of_vertices(300).random_seed(5));
  }
}
