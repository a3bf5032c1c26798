// Tests of the persistence of features over random orientations (paper, Section 5).

#include "test_meshes.h"

#include <CGAL/Gaussian_sphere_sampling.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/properties.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

using namespace gss_test;


namespace {

double dihedral_deviation_degrees(const Surface_mesh& m, SM_edge e)
{
  const Vector_3 a = PMP::compute_face_normal(face(halfedge(e, m), m), m);
  const Vector_3 b = PMP::compute_face_normal(face(opposite(halfedge(e, m), m), m), m);
  const Vector_3 c = CGAL::cross_product(a, b);
  return std::atan2(std::sqrt(c.squared_length()), a * b) * 180 / 3.141592653589793;
}

} // namespace

TEST_CASE("Cube: persistence is 1 on sharp edges and corners and 0 elsewhere", "[persistence]")
{
  const int n = 3;
  Surface_mesh cube = to_mesh<Surface_mesh>(subdivided_cube(n));
  auto ep = cube.add_property_map<SM_edge, double>("e:p", -1).first;
  auto vp = cube.add_property_map<SM_vertex, double>("v:p", -1).first;
  for(std::size_t level : {0, 1, 3}) {
    GSS::compute_feature_persistence(cube, ep, vp, params::gauss_sphere_level(level).number_of_iterations(50));
    for(SM_edge e : edges(cube))
      REQUIRE(get(ep, e) == (dihedral_deviation_degrees(cube, e) > 45 ? 1.0 : 0.0));
    std::size_t corners = 0;
    for(SM_vertex v : vertices(cube)) {
      REQUIRE((get(vp, v) == 0.0 || get(vp, v) == 1.0));
      corners += (get(vp, v) == 1.0);
    }
    CHECK(corners == 8);
  }
}

TEST_CASE("Persistence is a frequency in [0 1] and deterministic for a seed", "[persistence]")
{
  Surface_mesh m = read_data_mesh<Surface_mesh>("triceratops.off");
  auto ep1 = m.add_property_map<SM_edge, double>("e:p1", -1).first;
  auto vp1 = m.add_property_map<SM_vertex, double>("v:p1", -1).first;
  auto ep2 = m.add_property_map<SM_edge, double>("e:p2", -1).first;
  auto vp2 = m.add_property_map<SM_vertex, double>("v:p2", -1).first;
  const std::size_t n = 40;
  GSS::compute_feature_persistence(m, ep1, vp1, params::number_of_iterations(n).random_seed(3).gauss_sphere_level(3));
  // The visitor is told each orientation done, before the maps are written;
  // it changes nothing of the result (checked below, against ep1).
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  std::size_t written_early = 0;
  GSS::compute_feature_persistence<CGAL::Parallel_tag>(
    m, ep2, vp2, params::random_seed(3).gauss_sphere_level(3).number_of_iterations(n).visitor(
                   [&](std::size_t done, std::size_t total) {
                     calls.emplace_back(done, total);
                     for(SM_edge e : edges(m))
                       written_early += get(ep2, e) != -1;
                   }));
  REQUIRE(calls.size() == n);
  for(std::size_t i = 0; i < n; ++i)
    CHECK(calls[i] == std::make_pair(i + 1, n));
  CHECK(written_early == 0);
  std::size_t strictly_between = 0;
  for(SM_edge e : edges(m)) {
    const double p = get(ep1, e);
    REQUIRE(p >= 0.0);
    REQUIRE(p <= 1.0);
    REQUIRE(std::abs(p * n - std::round(p * n)) < 1e-9);  // a count over n orientations
    REQUIRE(get(ep2, e) == p);
    strictly_between += (p > 0 && p < 1);
  }
  for(SM_vertex v : vertices(m)) {
    REQUIRE(get(vp1, v) >= 0.0);
    REQUIRE(get(vp1, v) <= 1.0);
    REQUIRE(get(vp2, v) == get(vp1, v));
  }
  CHECK(strictly_between > 0);  // on a curved shape the orientation matters

  // Another seed gives other orientations, hence other frequencies somewhere.
  GSS::compute_feature_persistence(m, ep2, vp2, params::number_of_iterations(n).random_seed(4).gauss_sphere_level(3));
  std::size_t differ = 0;
  for(SM_edge e : edges(m))
    differ += (get(ep2, e) != get(ep1, e));
  CHECK(differ > 0);
}

TEST_CASE("fandisk: sharp creases persist and smooth regions do not", "[persistence]")
{
  Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
  auto ep = m.add_property_map<SM_edge, double>("e:p", -1).first;
  auto vp = m.add_property_map<SM_vertex, double>("v:p", -1).first;
  GSS::compute_feature_persistence(m, ep, vp, params::gauss_sphere_level(3).random_seed(1));

  double crease_sum = 0, smooth_sum = 0;
  std::size_t creases = 0, smooth = 0;
  for(SM_edge e : edges(m)) {
    const double angle = dihedral_deviation_degrees(m, e);
    if(angle > 30) {
      crease_sum += get(ep, e);
      ++creases;
    } else if(angle < 10) {
      smooth_sum += get(ep, e);
      ++smooth;
    }
  }
  REQUIRE(creases > 100);
  REQUIRE(smooth > 1000);
  const double crease_mean = crease_sum / creases, smooth_mean = smooth_sum / smooth;
  INFO("crease mean " << crease_mean << " over " << creases << ", smooth mean " << smooth_mean << " over " << smooth);
  // Creases wider than epsilon (17.3 degrees at level 3) are features in every
  // orientation; smooth edges only where a Gauss edge happens to cross them.
  CHECK(crease_mean == 1.0);
  CHECK(smooth_mean < 0.25);
  CHECK(crease_mean - smooth_mean > 0.75);
}

TEST_CASE("A Surface_mesh with removed elements has the persistence of its garbage-collected copy",
          "[persistence][garbage]")
{
  Surface_mesh m = with_removed_component("fandisk.off");
  Surface_mesh collected = m;
  collected.collect_garbage();
  REQUIRE(!collected.has_garbage());
  auto ep = m.add_property_map<SM_edge, double>("e:p", -1).first;
  auto vp = m.add_property_map<SM_vertex, double>("v:p", -1).first;
  auto cep = collected.add_property_map<SM_edge, double>("e:p", -1).first;
  auto cvp = collected.add_property_map<SM_vertex, double>("v:p", -1).first;
  const auto np = params::gauss_sphere_level(3).random_seed(5).number_of_iterations(10);
  GSS::compute_feature_persistence(m, ep, vp, np);
  GSS::compute_feature_persistence(collected, cep, cvp, np);
  const auto edge_persistence = by_edge_points(m, ep);
  CHECK(edge_persistence == by_edge_points(collected, cep));
  CHECK(by_vertex_point(m, vp) == by_vertex_point(collected, cvp));
  std::size_t persistent = 0;
  for(const auto& entry : edge_persistence)
    persistent += (entry.second == 1.0);
  CHECK(persistent > 100);  // fandisk's creases
}

TEST_CASE("compute_feature_persistence() rejects non-finite coordinates and zero iterations", "[persistence][input]")
{
  for(double x : non_finite_values()) {
    INFO("coordinate " << x);
    Surface_mesh m = cube_with_coordinate(x);
    auto ep = m.add_property_map<SM_edge, double>("e:p", -1).first;
    auto vp = m.add_property_map<SM_vertex, double>("v:p", -1).first;
    CHECK_THROWS_MATCHES(GSS::compute_feature_persistence(m, ep, vp), std::invalid_argument,
                         Catch::Matchers::Message("compute_feature_persistence: the input has a non-finite coordinate"));
  }
  Surface_mesh m = to_mesh<Surface_mesh>(subdivided_cube(2));
  auto ep = m.add_property_map<SM_edge, double>("e:p", -1).first;
  auto vp = m.add_property_map<SM_vertex, double>("v:p", -1).first;
  CHECK_THROWS_MATCHES(
    GSS::compute_feature_persistence(m, ep, vp, params::number_of_iterations(0)), std::invalid_argument,
    Catch::Matchers::Message("compute_feature_persistence: number_of_iterations must be positive"));
  // Rejected before anything is written.
  std::size_t written = 0;
  for(SM_edge e : edges(m))
    written += (get(ep, e) != -1);
  CHECK(written == 0);
}
