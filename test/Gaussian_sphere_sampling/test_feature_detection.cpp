// Tests of feature detection against one orientation of the Gauss sphere.

#include "test_meshes.h"

#include <CGAL/Gaussian_sphere_sampling.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

using namespace gss_test;


namespace {

struct Detection
{
  std::size_t count;
  Surface_mesh::Property_map<SM_edge, bool> feature;
  Surface_mesh::Property_map<SM_face, std::size_t> gauss_triangle;
  Surface_mesh::Property_map<SM_vertex, std::size_t> degree;
};

template <typename Tag = CGAL::Sequential_tag>
Detection detect(Surface_mesh& m, std::size_t level, unsigned seed)
{
  Detection d;
  d.feature = m.add_property_map<SM_edge, bool>("e:feature", false).first;
  d.gauss_triangle = m.add_property_map<SM_face, std::size_t>("f:gauss", 0).first;
  d.degree = m.add_property_map<SM_vertex, std::size_t>("v:degree", 0).first;
  d.count = GSS::detect_feature_edges<Tag>(
    m, d.feature,
    params::gauss_sphere_level(level).random_seed(seed).face_gauss_triangle_map(d.gauss_triangle)
      .vertex_feature_degree_map(d.degree));
  return d;
}

Vector_3 unit_normal(const Surface_mesh& m, SM_face f) { return PMP::compute_face_normal(f, m); }

double normal_angle_degrees(const Surface_mesh& m, SM_edge e)
{
  const Vector_3 a = unit_normal(m, face(halfedge(e, m), m));
  const Vector_3 b = unit_normal(m, face(opposite(halfedge(e, m), m), m));
  const Vector_3 c = CGAL::cross_product(a, b);
  return std::atan2(std::sqrt(c.squared_length()), a * b) * 180 / 3.141592653589793;
}

template <typename Mesh>
std::set<std::pair<Point_3, Point_3>> feature_point_pairs(const Mesh& m, std::size_t level, unsigned seed)
{
  typedef typename boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
  auto feature = get(CGAL::dynamic_edge_property_t<bool>(), m);
  const std::size_t count =
    GSS::detect_feature_edges(m, feature, params::gauss_sphere_level(level).random_seed(seed));
  std::set<std::pair<Point_3, Point_3>> pairs;
  for(edge_descriptor e : edges(m))
    if(get(feature, e)) {
      Point_3 p = get(CGAL::vertex_point, m, source(halfedge(e, m), m));
      Point_3 q = get(CGAL::vertex_point, m, target(halfedge(e, m), m));
      if(q < p)
        std::swap(p, q);
      pairs.emplace(p, q);
    }
  REQUIRE(pairs.size() == count);
  return pairs;
}

} // namespace

TEST_CASE("Cube: exactly the 12 sharp edges are features and the 8 corners the only feature vertices", "[features]")
{
  const int n = 4;
  Surface_mesh cube = to_mesh<Surface_mesh>(subdivided_cube(n));
  REQUIRE(num_faces(cube) == 6 * 2 * n * n);
  for(std::size_t level = 0; level <= GSS::Gauss_sphere<K>::max_level; ++level)
    for(unsigned seed = 0; seed < 5; ++seed) {
      INFO("level " << level << " seed " << seed);
      Detection d = detect(cube, level, seed);
      CHECK(d.count == 12 * std::size_t(n));
      std::size_t wrong = 0, corners = 0;
      for(SM_edge e : edges(cube)) {
        const bool sharp = normal_angle_degrees(cube, e) > 45;
        wrong += (get(d.feature, e) != sharp);
      }
      for(SM_vertex v : vertices(cube)) {
        const Point_3& p = cube.point(v);
        const int on_extreme = (p.x() == 0 || p.x() == n) + (p.y() == 0 || p.y() == n) + (p.z() == 0 || p.z() == n);
        const std::size_t expected = on_extreme == 3 ? 3 : (on_extreme == 2 ? 2 : 0);
        wrong += (get(d.degree, v) != expected);
        corners += GSS::internal::is_feature_vertex(get(d.degree, v));
      }
      CHECK(wrong == 0);
      CHECK(corners == 8);
    }
}

TEST_CASE("Open mesh: every boundary edge is a feature edge", "[features]")
{
  for(bool curved : {false, true}) {
    Surface_mesh grid = to_mesh<Surface_mesh>(open_grid(10, curved));
    for(unsigned seed = 0; seed < 5; ++seed) {
      Detection d = detect(grid, 2, seed);
      std::size_t boundary = 0, interior_features = 0;
      for(SM_edge e : edges(grid)) {
        if(is_border(e, grid)) {
          ++boundary;
          REQUIRE(get(d.feature, e));
        } else {
          interior_features += get(d.feature, e);
        }
      }
      CHECK(boundary == 40);
      CHECK(d.count == boundary + interior_features);
      if(!curved) {
        CHECK(interior_features == 0);  // a flat patch is featureless inside
        for(SM_vertex v : vertices(grid))
          CHECK(get(d.degree, v) == (is_border(v, grid) ? 2u : 0u));
      }
    }
  }
}

TEST_CASE("Degenerate faces inherit a neighbour's Gauss triangle and make no spurious feature", "[features]")
{
  // A flat grid with a zero-area triangle glued on one boundary edge (u, v):
  // its third vertex is the exact midpoint of u and v.
  Soup soup = open_grid(4, false);
  const std::size_t u = 0, v = 5;  // points (0,0,0) and (1,0,0): the boundary edge of the first triangle
  REQUIRE(soup.points[v] == Point_3(1, 0, 0));
  soup.points.emplace_back(0.5, 0, 0);
  soup.triangles.push_back({{v, u, soup.points.size() - 1}});
  Surface_mesh m = to_mesh<Surface_mesh>(soup);
  REQUIRE(num_faces(m) == soup.triangles.size());
  for(unsigned seed = 0; seed < 5; ++seed) {
    Detection d = detect(m, 3, seed);
    std::size_t boundary = 0;
    for(SM_edge e : edges(m)) {
      boundary += is_border(e, m);
      CHECK(get(d.feature, e) == is_border(e, m));  // the glued edge (u, v) is no feature
    }
    CHECK(d.count == boundary);
    std::set<std::size_t> ids;
    for(SM_face f : faces(m))
      ids.insert(get(d.gauss_triangle, f));
    CHECK(ids.size() == 1);
  }
}

TEST_CASE("Feature edges are where the Gauss triangles of the two faces differ", "[features]")
{
  Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
  for(std::size_t level : {1, 3, 5}) {
    Detection d = detect(m, level, 11);
    std::size_t mismatches = 0, count = 0;
    for(SM_edge e : edges(m)) {
      const bool differ = is_border(e, m) ||
        get(d.gauss_triangle, face(halfedge(e, m), m)) != get(d.gauss_triangle, face(opposite(halfedge(e, m), m), m));
      mismatches += (differ != get(d.feature, e));
      count += get(d.feature, e);
    }
    CHECK(mismatches == 0);
    CHECK(count == d.count);
    for(SM_vertex v : vertices(m)) {
      std::size_t incident = 0;
      for(auto h : halfedges_around_target(v, m))
        incident += get(d.feature, edge(h, m));
      REQUIRE(get(d.degree, v) == incident);
    }
  }
}

TEST_CASE("Normals further apart than epsilon always make a feature edge", "[features]")
{
  // Two directions in one Gauss triangle are at most epsilon apart (paper,
  // Section 3.2), so a wider fold is a feature edge in every orientation.
  Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
  for(std::size_t level = 1; level <= 4; ++level) {
    const double eps = GSS::Gauss_sphere<K>::epsilon(level);
    for(unsigned seed = 0; seed < 5; ++seed) {
      Detection d = detect(m, level, seed);
      std::size_t wide = 0, missed = 0;
      for(SM_edge e : edges(m))
        if(!is_border(e, m) && normal_angle_degrees(m, e) > eps + 1e-6) {
          ++wide;
          missed += !get(d.feature, e);
        }
      INFO("level " << level << " seed " << seed);
      CHECK(wide > 0);
      CHECK(missed == 0);
    }
  }
}

TEST_CASE("fandisk: Surface_mesh and Polyhedron_3 give identical feature edges", "[features][generic]")
{
  const Surface_mesh sm = read_data_mesh<Surface_mesh>("fandisk.off");
  const Polyhedron poly = read_data_mesh<Polyhedron>("fandisk.off");
  REQUIRE(num_vertices(sm) == 6475);
  REQUIRE(num_faces(poly) == num_faces(sm));
  for(std::size_t level = 1; level <= 3; ++level)
    for(unsigned seed = 0; seed < 3; ++seed) {
      const auto a = feature_point_pairs(sm, level, seed);
      const auto b = feature_point_pairs(poly, level, seed);
      CHECK(a.size() > 0);
      CHECK(a == b);
    }
}

TEST_CASE("fandisk in any unit: the same feature edges, and persistence", "[features][scale]")
{
  // Scaled by a power of two, exactly: at 2^-1000 the edge vectors' cross
  // products underflowed and every face was degenerate (no feature edge); at
  // 2^1000 they overflowed.
  const Surface_mesh unit = read_data_mesh<Surface_mesh>("fandisk.off");
  auto unit_edges = get(CGAL::dynamic_edge_property_t<bool>(), unit);
  const std::size_t expected = GSS::detect_feature_edges(unit, unit_edges, params::gauss_sphere_level(2).random_seed(3));
  REQUIRE(expected > 1000);
  for(const int exponent : {-1000, -600, 600, 1000}) {
    INFO("scaled by 2^" << exponent);
    Surface_mesh m = unit;
    for(SM_vertex v : vertices(m)) {
      const Point_3 p = m.point(v);
      m.point(v) = Point_3(std::ldexp(p.x(), exponent), std::ldexp(p.y(), exponent), std::ldexp(p.z(), exponent));
    }
    auto feature = get(CGAL::dynamic_edge_property_t<bool>(), m);
    CHECK(GSS::detect_feature_edges(m, feature, params::gauss_sphere_level(2).random_seed(3)) == expected);
    std::size_t differ = 0;
    for(SM_edge e : edges(m))  // the copy keeps the edge indices
      differ += get(feature, e) != get(unit_edges, e);
    CHECK(differ == 0);
    auto ep = m.add_property_map<SM_edge, double>("e:p", -1).first;
    auto vp = m.add_property_map<SM_vertex, double>("v:p", -1).first;
    GSS::compute_feature_persistence(m, ep, vp, params::gauss_sphere_level(2).number_of_iterations(5));
    std::size_t persistent = 0;
    for(SM_edge e : edges(m))
      persistent += get(ep, e) > 0;
    CHECK(persistent > expected / 2);
  }
}

TEST_CASE("fandisk: sequential and parallel classification agree", "[features][parallel]")
{
  Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
  for(std::size_t level : {1, 3, 6}) {
    Detection s = detect<CGAL::Sequential_tag>(m, level, 5);
    std::vector<bool> seq_feature;
    std::vector<std::size_t> seq_id;
    for(SM_edge e : edges(m))
      seq_feature.push_back(get(s.feature, e));
    for(SM_face f : faces(m))
      seq_id.push_back(get(s.gauss_triangle, f));
    Detection p = detect<CGAL::Parallel_tag>(m, level, 5);
    CHECK(p.count == s.count);
    std::size_t i = 0, differ = 0;
    for(SM_edge e : edges(m))
      differ += (get(p.feature, e) != seq_feature[i++]);
    i = 0;
    for(SM_face f : faces(m))
      differ += (get(p.gauss_triangle, f) != seq_id[i++]);
    CHECK(differ == 0);
  }
}

TEST_CASE("Named parameters chain with CGAL's in any order", "[features][parameters]")
{
  Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
  auto f1 = m.add_property_map<SM_edge, bool>("e:f1", false).first;
  auto f2 = m.add_property_map<SM_edge, bool>("e:f2", false).first;
  auto f3 = m.add_property_map<SM_edge, bool>("e:f3", false).first;
  auto f4 = m.add_property_map<SM_edge, bool>("e:f4", false).first;
  const std::size_t a = GSS::detect_feature_edges(m, f1, params::gauss_sphere_level(2).random_seed(7));
  const std::size_t b = GSS::detect_feature_edges(m, f2, params::random_seed(7).gauss_sphere_level(2));

  // A vertex point map that is not the mesh's own: the mesh scaled by 3 has the
  // same normals' directions, hence the same features.
  auto scaled = m.add_property_map<SM_vertex, Point_3>("v:scaled").first;
  for(SM_vertex v : vertices(m))
    put(scaled, v, CGAL::ORIGIN + 3 * (m.point(v) - CGAL::ORIGIN));
  const std::size_t c = GSS::detect_feature_edges(
    m, f3, params::vertex_point_map(scaled).random_seed(7).geom_traits(K()).gauss_sphere_level(2));

  // An already oriented sphere, as the seed would orient it.
  CGAL::Random rng(7);
  const GSS::Gauss_sphere<K> sphere(2, rng);
  const std::size_t d = GSS::detect_feature_edges(m, f4, params::gauss_sphere(sphere));

  CHECK(a > 0);
  CHECK(a == b);
  CHECK(a == c);
  CHECK(a == d);
  std::size_t differ = 0;
  for(SM_edge e : edges(m))
    differ += (get(f1, e) != get(f2, e)) + (get(f1, e) != get(f3, e)) + (get(f1, e) != get(f4, e));
  CHECK(differ == 0);
  // A different seed orients the sphere differently.
  CHECK(GSS::detect_feature_edges(m, f4, params::random_seed(8).gauss_sphere_level(2)) != a);
}

TEST_CASE("A Surface_mesh with removed elements has the features of its garbage-collected copy", "[features][garbage]")
{
  auto compare = [](Surface_mesh& m) {
    Surface_mesh collected = m;
    collected.collect_garbage();
    REQUIRE(!collected.has_garbage());
    for(std::size_t level : {1, 3})
      for(unsigned seed = 0; seed < 2; ++seed) {
        INFO("level " << level << " seed " << seed);
        const Detection a = detect(m, level, seed);
        const Detection b = detect(collected, level, seed);
        CHECK(a.count > 0);
        CHECK(a.count == b.count);
        CHECK(by_edge_points(m, a.feature) == by_edge_points(collected, b.feature));
        CHECK(by_face_points(m, a.gauss_triangle) == by_face_points(collected, b.gauss_triangle));
        CHECK(by_vertex_point(m, a.degree) == by_vertex_point(collected, b.degree));
      }
  };
  SECTION("after keep_largest_connected_components()")
  {
    Surface_mesh m = with_removed_component("fandisk.off");
    compare(m);
  }
  SECTION("after remove_face()")
  {
    Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
    CGAL::Euler::remove_face(halfedge(*faces(m).begin(), m), m);
    REQUIRE(m.has_garbage());
    compare(m);
  }
}

TEST_CASE("User index maps in any numbering give the same features", "[features][generic]")
{
  Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
  const Detection d = detect(m, 3, 2);
  // Reversed numbering, so that it differs from the native one everywhere.
  auto vim = m.add_property_map<SM_vertex, std::size_t>("v:reversed", 0).first;
  auto fim = m.add_property_map<SM_face, std::size_t>("f:reversed", 0).first;
  std::size_t i = num_vertices(m);
  for(SM_vertex v : vertices(m))
    put(vim, v, --i);
  i = num_faces(m);
  for(SM_face f : faces(m))
    put(fim, f, --i);
  auto feature = m.add_property_map<SM_edge, bool>("e:user", false).first;
  auto degree = m.add_property_map<SM_vertex, std::size_t>("v:user", 0).first;
  const std::size_t count = GSS::detect_feature_edges(
    m, feature,
    params::vertex_index_map(vim).face_index_map(fim).gauss_sphere_level(3).random_seed(2)
      .vertex_feature_degree_map(degree));
  CHECK(count == d.count);
  std::size_t differ = 0;
  for(SM_edge e : edges(m))
    differ += (get(feature, e) != get(d.feature, e));
  for(SM_vertex v : vertices(m))
    differ += (get(degree, v) != get(d.degree, v));
  CHECK(differ == 0);
}

TEST_CASE("detect_feature_edges() and compute_feature_persistence() reject a mesh of quads", "[features][input]")
{
  // With assertions off, every edge of a cube of quads came out a feature.
  Surface_mesh quads;
  CGAL::make_hexahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0), Point_3(0, 1, 1),
                        Point_3(0, 0, 1), Point_3(1, 0, 1), Point_3(1, 1, 1), quads);
  REQUIRE(!CGAL::is_triangle_mesh(quads));
  auto feature = quads.add_property_map<SM_edge, bool>("e:feature", false).first;
  CHECK_THROWS_MATCHES(GSS::detect_feature_edges(quads, feature), std::invalid_argument,
                       Catch::Matchers::Message("detect_feature_edges: the input is not a triangle mesh"));
  auto ep = quads.add_property_map<SM_edge, double>("e:p", -1).first;
  auto vp = quads.add_property_map<SM_vertex, double>("v:p", -1).first;
  CHECK_THROWS_MATCHES(GSS::compute_feature_persistence(quads, ep, vp), std::invalid_argument,
                       Catch::Matchers::Message("compute_feature_persistence: the input is not a triangle mesh"));
}

TEST_CASE("detect_feature_edges() rejects non-finite coordinates with std::invalid_argument", "[features][input]")
{
  const std::string message = "detect_feature_edges: the input has a non-finite coordinate";
  for(double x : non_finite_values()) {
    INFO("coordinate " << x);
    Surface_mesh m = cube_with_coordinate(x);
    auto feature = m.add_property_map<SM_edge, bool>("e:feature", false).first;
    CHECK_THROWS_MATCHES(GSS::detect_feature_edges(m, feature), std::invalid_argument,
                         Catch::Matchers::Message(message));
    CHECK_THROWS_MATCHES(GSS::detect_feature_edges<CGAL::Parallel_tag>(m, feature), std::invalid_argument,
                         Catch::Matchers::Message(message));

    // The points checked are those of the vertex point map, not the mesh's own.
    Surface_mesh finite = to_mesh<Surface_mesh>(subdivided_cube(2));
    auto points = finite.add_property_map<SM_vertex, Point_3>("v:points").first;
    for(SM_vertex v : vertices(finite))
      put(points, v, finite.point(v));
    auto finite_feature = finite.add_property_map<SM_edge, bool>("e:feature", false).first;
    CHECK(GSS::detect_feature_edges(finite, finite_feature, params::vertex_point_map(points)) == 12 * 2);
    put(points, *vertices(finite).begin(), Point_3(0, x, 0));
    CHECK_THROWS_MATCHES(GSS::detect_feature_edges(finite, finite_feature, params::vertex_point_map(points)),
                         std::invalid_argument, Catch::Matchers::Message(message));
  }
}
