// Tests of the Gauss sphere: counts, point location, epsilon, orientations.

#include <CGAL/Gaussian_sphere_sampling/Gauss_sphere.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

namespace GSS = CGAL::Gaussian_sphere_sampling;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Vector_3 Vector_3;
typedef GSS::Gauss_sphere<K> Sphere;

namespace {

Vector_3 random_direction(CGAL::Random& rng)
{
  // Uniform on the sphere: normalised Gaussian vector (Box-Muller).
  auto normal = [&] {
    const double u1 = 1.0 - rng.get_double(), u2 = rng.get_double();
    return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  };
  return Vector_3(normal(), normal(), normal());
}

double angle_degrees(const Vector_3& u, const Vector_3& v)
{
  const Vector_3 c = CGAL::cross_product(u, v);
  return std::atan2(std::sqrt(c.squared_length()), u * v) * 180 / 3.141592653589793;
}

Vector_3 centroid_direction(const Sphere& s, std::size_t t)
{
  const auto tr = s.triangle(t);
  return s.vertex(tr[0]) + s.vertex(tr[1]) + s.vertex(tr[2]);
}

} // namespace

TEST_CASE("Gauss sphere: triangle and vertex counts for levels 0 to 8", "[sphere]")
{
  for(std::size_t L = 0; L <= Sphere::max_level; ++L) {
    const Sphere s(L);
    CHECK(s.level() == L);
    CHECK(s.number_of_triangles() == (std::size_t(8) << (2 * L)));
    CHECK(s.number_of_vertices() == (std::size_t(1) << (2 * (L + 1))) + 2);
  }
  CHECK(Sphere(1).number_of_triangles() == 32);   // the paper's 32, 128 and 512 samples
  CHECK(Sphere(2).number_of_triangles() == 128);
  CHECK(Sphere(3).number_of_triangles() == 512);
  CHECK_THROWS_AS(Sphere(Sphere::max_level + 1), std::invalid_argument);
}

TEST_CASE("Gauss sphere: a closed and consistently oriented triangulation of unit vectors", "[sphere]")
{
  for(std::size_t L = 0; L <= 5; ++L) {
    CGAL::Random rng{unsigned(L)};
    const Sphere s(L, rng);
    for(std::size_t i = 0; i < s.number_of_vertices(); ++i)
      REQUIRE(std::abs(s.vertex(i).squared_length() - 1) < 1e-14);
    for(std::size_t t = 0; t < s.number_of_triangles(); ++t) {
      const auto tr = s.triangle(t);
      // counterclockwise seen from outside
      REQUIRE(CGAL::determinant(s.vertex(tr[0]), s.vertex(tr[1]), s.vertex(tr[2])) > 0);
      const auto nb = s.neighbors(t);
      for(int i = 0; i < 3; ++i) {
        const auto other = s.triangle(nb[i]);
        const auto back = s.neighbors(nb[i]);
        REQUIRE((back[0] == t || back[1] == t || back[2] == t));
        int shared = 0;
        for(int a = 0; a < 3; ++a)
          for(int b = 0; b < 3; ++b)
            shared += (tr[a] == other[b]);
        REQUIRE(shared == 2);
      }
    }
  }
}

TEST_CASE("Gauss sphere: the centroid direction of every triangle maps back to it", "[sphere]")
{
  for(std::size_t L = 0; L <= 6; ++L) {
    for(unsigned seed = 0; seed < 4; ++seed) {
      CGAL::Random rng(seed);
      const Sphere s(L, rng);
      std::size_t wrong = 0;
      for(std::size_t t = 0; t < s.number_of_triangles(); ++t)
        wrong += (s.pierced_triangle(centroid_direction(s, t)) != t);
      INFO("level " << L << " seed " << seed);
      CHECK(wrong == 0);
    }
  }
}

TEST_CASE("Gauss sphere: a million random directions lie in the triangle returned", "[sphere]")
{
  CGAL::Random rng(12345);
  std::size_t outside = 0, total = 0;
  for(std::size_t L = 0; L <= Sphere::max_level; ++L) {
    const Sphere s(L, rng);
    const std::size_t n = (L == 4 ? 300000 : 100000);
    for(std::size_t i = 0; i < n; ++i, ++total) {
      const Vector_3 d = random_direction(rng);
      const std::size_t t = s.pierced_triangle(d);
      outside += (t >= s.number_of_triangles() || !s.contains(t, d));
    }
  }
  CHECK(total >= 1000000);
  CHECK(outside == 0);
}

TEST_CASE("Gauss sphere: directions on Gauss vertices and edges get a triangle that contains them", "[sphere]")
{
  for(std::size_t L = 0; L <= 5; ++L) {
    CGAL::Random rng{unsigned(100 + L)};
    const Sphere s(L, rng);
    for(std::size_t i = 0; i < s.number_of_vertices(); ++i) {
      const Vector_3 d = s.vertex(i);
      REQUIRE(s.contains(s.pierced_triangle(d), d));
    }
    // The canonical sphere has its edges in the coordinate planes: exact ties.
    const Sphere c(L);
    for(const Vector_3& d : {Vector_3(1, 1, 0), Vector_3(0, -3, 5), Vector_3(1, 0, 0), Vector_3(-2, 0, -2)})
      REQUIRE(c.contains(c.pierced_triangle(d), d));
  }
}

TEST_CASE("Gauss sphere: only the direction matters at any scale", "[sphere]")
{
  CGAL::Random rng(7);
  const Sphere s(5, rng);
  for(int i = 0; i < 10000; ++i) {
    const Vector_3 d = random_direction(rng);
    const std::size_t t = s.pierced_triangle(d);
    for(double scale : {1e-300, 1e-200, 1e-5, 1e5, 1e200, 1e300})
      REQUIRE(s.pierced_triangle(scale * d) == t);
  }
}

TEST_CASE("Gauss sphere: zero and non-finite vectors get the null triangle", "[sphere]")
{
  const Sphere s(3);
  CHECK(s.pierced_triangle(Vector_3(0, 0, 0)) == Sphere::null_triangle);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(s.pierced_triangle(Vector_3(nan, 0, 1)) == Sphere::null_triangle);
  CHECK(s.pierced_triangle(Vector_3(inf, 0, 1)) == Sphere::null_triangle);
  CHECK_FALSE(s.contains(0, Vector_3(0, 0, 0)));
}

TEST_CASE("Gauss sphere: an explicit rotation turns the triangulation", "[sphere]")
{
  // 90 degrees about z, then a general rotation from a seed.
  const K::Aff_transformation_3 quarter(0, -1, 0, 1, 0, 0, 0, 0, 1);
  const Sphere canonical(3), turned(3, quarter);
  for(std::size_t i = 0; i < canonical.number_of_vertices(); ++i)
    REQUIRE((quarter.transform(canonical.vertex(i)) - turned.vertex(i)).squared_length() < 1e-28);
  CGAL::Random rng(3);
  Sphere random_sphere(3, rng);
  const Sphere same(3, random_sphere.rotation());
  std::size_t agree = 0;
  for(int i = 0; i < 10000; ++i) {
    const Vector_3 d = random_direction(rng);
    REQUIRE(turned.contains(turned.pierced_triangle(quarter.transform(d)), quarter.transform(d)));
    agree += (turned.pierced_triangle(quarter.transform(d)) == canonical.pierced_triangle(d));
    REQUIRE(same.pierced_triangle(d) == random_sphere.pierced_triangle(d));
  }
  CHECK(agree == 10000);  // a quarter turn about z maps the triangulation onto itself exactly
}

TEST_CASE("Gauss sphere: random rotations are uniform and reproducible", "[sphere]")
{
  const int n = 4000;
  int upper_quarter = 0;
  Vector_3 mean(0, 0, 0);
  for(int seed = 0; seed < n; ++seed) {
    CGAL::Random rng(seed);
    const Sphere s(0, rng);
    const Vector_3 z = s.vertex(4);  // image of +z
    mean = mean + z / n;
    upper_quarter += (z.z() > 0.5);  // a uniform direction has P(z > 1/2) = 1/4
    CGAL::Random again(seed);
    REQUIRE((Sphere(0, again).vertex(4) - z).squared_length() == 0);
  }
  CHECK(std::sqrt(mean.squared_length()) < 0.05);
  CHECK(std::abs(upper_quarter / double(n) - 0.25) < 0.03);
}

TEST_CASE("Gauss sphere: epsilon table", "[sphere][epsilon]")
{
  double previous = 0;
  std::printf("level  triangles  epsilon (degrees)\n");
  for(std::size_t L = 0; L <= Sphere::max_level; ++L) {
    const double eps = Sphere::epsilon(L);
    std::printf("%5zu %10zu  %.3f\n", L, std::size_t(8) << (2 * L), eps);
    CHECK(Sphere(L).epsilon() == eps);
    if(L == 0)
      CHECK(eps == Approx(90.0));
    else {
      CHECK(eps < previous);                    // strictly decreasing
      CHECK(eps / previous > 0.45);             // roughly halving per level
      CHECK(eps / previous < 0.70);
    }
    previous = eps;
  }
}

TEST_CASE("Gauss sphere: epsilon bounds the angle between directions in one triangle", "[sphere][epsilon]")
{
  CGAL::Random rng(99);
  for(std::size_t L = 0; L <= 6; ++L) {
    const Sphere s(L, rng);
    double largest = 0;
    for(int i = 0; i < 20000; ++i) {
      const std::size_t t = rng.get_int(0, int(s.number_of_triangles()));
      const auto tr = s.triangle(t);
      auto sample = [&] {
        const double a = rng.get_double(), b = rng.get_double(), c = rng.get_double();
        return a * s.vertex(tr[0]) + b * s.vertex(tr[1]) + c * s.vertex(tr[2]);
      };
      largest = (std::max)(largest, angle_degrees(sample(), sample()));
      largest = (std::max)(largest, angle_degrees(s.vertex(tr[0]), s.vertex(tr[1])));
    }
    INFO("level " << L);
    CHECK(largest <= s.epsilon() + 1e-9);
    CHECK(largest >= 0.9 * s.epsilon());  // and epsilon is not a loose bound
  }
}
