// Tests of gsa's fast reading path (gsa_clean_surface.h): which soups it
// takes, and that the mesh it builds is the one CGAL's conversion builds;
// that a soup with faces reversed is read as CGAL's path reads it.

#include "test_meshes.h"

#include "gsa_clean_surface.h"
#include "gsa_io.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>
#include <unistd.h>
#include <vector>

using namespace gss_test;

namespace {

typedef gsa::Clean_triangle_surface::Point_3 Point;
typedef gsa::Clean_triangle_surface::Mesh Mesh;

struct Triangle_soup
{
  std::vector<Point> points;
  std::vector<gsa::Triangle> triangles;

  std::vector<std::vector<std::size_t>> polygons() const
  {
    std::vector<std::vector<std::size_t>> p;
    for(const gsa::Triangle& t : triangles)
      p.emplace_back(t.begin(), t.end());
    return p;
  }
};

Triangle_soup read_soup(const std::string& name)
{
  Triangle_soup s;
  std::vector<std::vector<std::size_t>> polygons;
  REQUIRE(CGAL::IO::read_polygon_soup(data_file(name), s.points, polygons));
  for(const auto& p : polygons) {
    REQUIRE(p.size() == 3);
    s.triangles.push_back({{p[0], p[1], p[2]}});
  }
  return s;
}

// Whether CGAL's repair of the soup changes nothing (what check() promises).
bool repair_changes_nothing(const Triangle_soup& s)
{
  std::vector<Point> points = s.points;
  std::vector<std::vector<std::size_t>> polygons = s.polygons();
  CGAL::Polygon_mesh_processing::repair_polygon_soup(points, polygons);
  return points == s.points && polygons == s.polygons() &&
         CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons) && points == s.points &&
         polygons == s.polygons();
}

// A disk of n triangles around its centre, point 0, and a cone over it
// (closed) if `closed`: points of degree n, whose edges check() sorts.
Triangle_soup fan(std::size_t n, bool closed)
{
  Triangle_soup s;
  s.points.push_back(Point(0, 0, 0));
  for(std::size_t i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * double(i) / double(n);
    s.points.push_back(Point(std::cos(a), std::sin(a), 0));
  }
  for(std::size_t i = 0; i < n; ++i)
    s.triangles.push_back({{0, 1 + i, 1 + (i + 1) % n}});
  if(closed) {
    s.points.push_back(Point(0, 0, -1));
    for(std::size_t i = 0; i < n; ++i)
      s.triangles.push_back({{n + 1, 1 + (i + 1) % n, 1 + i}});
  }
  return s;
}

// The elements where `fast` differs from `cgal`, which have the same
// numbers of elements: targets, next, faces and opposites of halfedges,
// halfedges of faces and vertices, points; a vertex of the border must have
// a border halfedge in both.
std::size_t differences(const Mesh& fast, const Mesh& cgal)
{
  REQUIRE(num_vertices(fast) == num_vertices(cgal));
  REQUIRE(num_halfedges(fast) == num_halfedges(cgal));
  REQUIRE(num_faces(fast) == num_faces(cgal));
  std::size_t count = 0;
  for(auto h : halfedges(cgal))
    count += fast.target(h) != cgal.target(h) || fast.next(h) != cgal.next(h) || fast.face(h) != cgal.face(h) ||
             fast.opposite(h) != cgal.opposite(h);
  for(auto f : faces(cgal))
    count += fast.halfedge(f) != cgal.halfedge(f);
  for(auto v : vertices(cgal)) {
    count += fast.point(v) != cgal.point(v) || fast.target(fast.halfedge(v)) != v;
    count += cgal.is_border(v) != fast.is_border(v, false);
  }
  return count;
}

} // namespace

TEST_CASE("the fast reading builds the mesh that CGAL's conversion builds", "[gsa_reading]")
{
  // Closed, with boundaries, of several components, of genus one (knot1),
  // and fans of points of high degree.
  std::vector<std::pair<std::string, Triangle_soup>> soups;
  for(const std::string name : {"fandisk.off", "triceratops.off", "mech-holes-shark.off", "blobby_3cc.off",
                                 "knot1.off", "holes.off", "open_cube.off"})
    soups.emplace_back(name, read_soup(name));
  soups.emplace_back("disk of 2000 triangles", fan(2000, false));
  soups.emplace_back("double cone of 2000 triangles", fan(1000, true));
  for(const auto& named : soups) {
    INFO(named.first);
    const Triangle_soup& s = named.second;
    gsa::Clean_triangle_surface surface;
    REQUIRE(surface.check(s.points, s.triangles));
    REQUIRE(repair_changes_nothing(s));
    Mesh fast, cgal;
    surface.build(s.points, s.triangles, fast);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(s.points, s.polygons(), cgal);
    REQUIRE(CGAL::is_valid_polygon_mesh(fast));
    CHECK(differences(fast, cgal) == 0);
    std::vector<std::size_t> component(num_faces(cgal));
    const std::size_t components =
      CGAL::Polygon_mesh_processing::connected_components(cgal, CGAL::make_property_map(component));
    std::size_t closed = 0;
    for(std::size_t c = 0; c < components; ++c) {
      bool open = false;
      for(auto h : halfedges(cgal))
        open = open || (cgal.is_border(h) && component[std::size_t(cgal.face(cgal.opposite(h)))] == c);
      closed += !open;
    }
    CHECK(surface.components() == std::make_pair(components, closed));
  }
}

TEST_CASE("the fast reading refuses every soup that CGAL's repair would change", "[gsa_reading]")
{
  const Triangle_soup clean = read_soup("triceratops.off");
  std::vector<Triangle_soup> soups;
  Triangle_soup s = clean;
  s.points.push_back(s.points[17]);  // the same point twice, and isolated
  soups.push_back(s);
  s = clean;
  s.points.push_back(Point(1e6, 0, 0));  // an isolated point
  soups.push_back(s);
  s = clean;
  {
    // Two vertices of a closed surface on one point: CGAL's repair merges
    // them, pinching the surface; the fast reading keeps them apart, as the
    // file makes them, and keeps the surface's genus. On a boundary, a seam,
    // it refuses them (CGAL's repair closes the seam).
    Triangle_soup coincident = clean;
    coincident.points[5] = coincident.points[9];
    gsa::Clean_triangle_surface surface;
    CHECK(surface.check(coincident.points, coincident.triangles));
    CHECK(!repair_changes_nothing(coincident));
    gsa::Mesh m;
    surface.build(coincident.points, coincident.triangles, m);
    CHECK(CGAL::is_valid_polygon_mesh(m));
    CHECK(CGAL::is_closed(m));
    CHECK(num_vertices(m) - num_edges(m) + num_faces(m) == 2);
  }
  std::swap(s.triangles[100][0], s.triangles[100][1]);  // one face reversed
  soups.push_back(s);
  s = clean;
  s.triangles[7][1] = s.triangles[7][0];  // a repeated index
  soups.push_back(s);
  s = clean;
  s.triangles.push_back(s.triangles[3]);  // a face twice
  soups.push_back(s);
  s = clean;
  s.triangles.push_back({{s.triangles[3][0], s.triangles[3][2], s.triangles[3][1]}});  // glued back to back
  soups.push_back(s);
  s = clean;
  {
    // Two fans at a vertex: a second triangle touching vertex 0 only.
    const std::size_t n = s.points.size();
    s.points.push_back(Point(1e3, 1e3, 1e3));
    s.points.push_back(Point(1e3, 2e3, 1e3));
    s.triangles.push_back({{s.triangles[0][0], n, n + 1}});
  }
  soups.push_back(s);
  // and real files that CGAL's repair changes (duplicated points, and with
  // them a vertex of two fans)
  for(const std::string name : {"cube-ouvert.off", "elephant-with-holes.off"})
    soups.push_back(read_soup(name));
  for(std::size_t i = 0; i < soups.size(); ++i) {
    INFO("soup " << i);
    gsa::Clean_triangle_surface surface;
    CHECK(!surface.check(soups[i].points, soups[i].triangles));
    CHECK(!repair_changes_nothing(soups[i]));
  }
  // A fan with its centre twice, and one with a triangle twice, reversed.
  s = fan(100, false);
  s.triangles[50][0] = s.points.size();
  s.points.push_back(s.points[0]);
  soups.push_back(s);
  s = fan(100, false);
  s.triangles.push_back({{s.triangles[7][0], s.triangles[7][2], s.triangles[7][1]}});
  soups.push_back(s);
  // and -0 is 0, as CGAL's repair compares points
  Triangle_soup z;
  z.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(-0.0, 0, 0)};
  z.triangles = {{{0, 1, 2}}, {{3, 2, 1}}};
  gsa::Clean_triangle_surface surface;
  CHECK(!surface.check(z.points, z.triangles));
  z.points[3] = Point(1, 1, 0);
  CHECK(surface.check(z.points, z.triangles));
  CHECK(surface.components() == std::make_pair(std::size_t(1), std::size_t(0)));
}

TEST_CASE("the fast reading takes a point of a million triangles", "[gsa_reading]")
{
  // (CGAL's conversion of this soup searches the centre's edges for each
  // triangle: a million squared steps.)
  const Triangle_soup s = fan(1000000, true);
  gsa::Clean_triangle_surface surface;
  REQUIRE(surface.check(s.points, s.triangles));
  Mesh m;
  surface.build(s.points, s.triangles, m);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(degree(Mesh::Vertex_index(0), m) == 1000000);
  CHECK(surface.components() == std::make_pair(std::size_t(1), std::size_t(1)));
}

TEST_CASE("a soup with faces reversed is read as CGAL's repair and orientation read it", "[gsa_reading]")
{
  auto reverse = [](Triangle_soup s, std::initializer_list<std::size_t> faces) {
    for(std::size_t t : faces)
      std::swap(s.triangles[t][0], s.triangles[t][1]);
    return s;
  };
  std::vector<std::pair<std::string, Triangle_soup>> soups;
  // One closed component; three (whose first face, where the walk starts,
  // is reversed against its neighbours); with holes; with boundaries and all
  // faces but one reversed (the open component follows the majority of its
  // input faces); and fans, whose centres' edges are sorted.
  soups.emplace_back("triceratops", reverse(read_soup("triceratops.off"), {100, 2000}));
  soups.emplace_back("blobby_3cc", reverse(read_soup("blobby_3cc.off"), {0, 1, 777}));
  soups.emplace_back("mech-holes-shark", reverse(read_soup("mech-holes-shark.off"), {0, 10}));
  {
    Triangle_soup s = read_soup("holes.off");
    for(std::size_t t = 0; t + 1 < s.triangles.size(); ++t)
      std::swap(s.triangles[t][0], s.triangles[t][1]);
    soups.emplace_back("holes, all faces but one reversed", s);
  }
  soups.emplace_back("disk of 2000 triangles", reverse(fan(2000, false), {0}));
  soups.emplace_back("double cone of 2000 triangles", reverse(fan(1000, true), {5, 1500}));

  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("gss_reading_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  for(const auto& named : soups) {
    INFO(named.first);
    const Triangle_soup& s = named.second;
    gsa::Clean_triangle_surface surface;
    REQUIRE(!surface.check(s.points, s.triangles));
    // The triangles reversed, and the soup after: CGAL's.
    struct Reversals : CGAL::Polygon_mesh_processing::Default_orientation_visitor
    {
      std::vector<char>* reversed;
      void polygon_orientation_reversed(std::size_t p) { (*reversed)[p] = !(*reversed)[p]; }
    };
    std::vector<Point> points = s.points;
    std::vector<std::vector<std::size_t>> polygons = s.polygons();
    std::vector<char> cgal_reversed(polygons.size(), 0), reversed;
    Reversals visitor;
    visitor.reversed = &cgal_reversed;
    REQUIRE(CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor)));
    Triangle_soup oriented = s;
    REQUIRE(gsa::Clean_triangle_surface::orient(oriented.points.size(), oriented.triangles, reversed));
    CHECK(oriented.polygons() == polygons);
    CHECK(reversed == cgal_reversed);
    CHECK(surface.check(oriented.points, oriented.triangles));

    // The whole reading, against CGAL's path on the same file: the same
    // mesh, and the same notes.
    const std::string path = (folder / "soup.off").string();
    {
      std::ofstream out(path);
      out << std::setprecision(17) << "OFF\n" << s.points.size() << " " << s.triangles.size() << " 0\n";
      for(const Point& p : s.points)
        out << p.x() << " " << p.y() << " " << p.z() << "\n";
      for(const gsa::Triangle& t : s.triangles)
        out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    }
    std::vector<std::string> fast_notes, cgal_notes;
    const Mesh fast = gsa::read_mesh(path, [&](const std::string& n) { fast_notes.push_back(n); });
    points.clear();
    polygons.clear();
    REQUIRE(CGAL::IO::read_polygon_soup(path, points, polygons));
    REQUIRE(points == s.points);
    const Mesh cgal = gsa::repaired_mesh(path, points, polygons, [&](const std::string& n) { cgal_notes.push_back(n); });
    CHECK(differences(fast, cgal) == 0);
    CHECK(fast_notes == cgal_notes);
    REQUIRE(fast_notes.size() == 1);
    CHECK(fast_notes[0].rfind("reoriented ", 0) == 0);
  }
  std::filesystem::remove_all(folder);

  // Where CGAL's orientation needs to repair, orient() leaves the soup as it
  // is: a Moebius band (not orientable), an edge of three triangles, an index
  // repeated; and a soup with nothing to reverse.
  Triangle_soup band;
  for(std::size_t i = 0; i < 12; ++i) {
    const double a = 6.283185307179586 * double(i) / 12.0, w = std::cos(a / 2), h = std::sin(a / 2);
    band.points.push_back(Point(std::cos(a) * (2 + w), std::sin(a) * (2 + w), h));
    band.points.push_back(Point(std::cos(a) * (2 - w), std::sin(a) * (2 - w), -h));
  }
  for(std::size_t i = 0; i < 12; ++i) {
    const std::size_t a = 2 * i, b = 2 * i + 1;
    // the last quad joins the band's ends with a half twist
    const std::size_t c = i + 1 < 12 ? 2 * i + 2 : 1, d = i + 1 < 12 ? 2 * i + 3 : 0;
    band.triangles.push_back({{a, b, d}});
    band.triangles.push_back({{a, d, c}});
  }
  Triangle_soup three = read_soup("triceratops.off");
  three.points.push_back(Point(1e3, 1e3, 1e3));
  three.triangles.push_back({{three.triangles[0][0], three.triangles[0][1], three.points.size() - 1}});
  Triangle_soup repeated = reverse(read_soup("triceratops.off"), {3});
  repeated.triangles[7][1] = repeated.triangles[7][0];
  for(const Triangle_soup& s : {band, three, repeated, read_soup("fandisk.off")}) {
    Triangle_soup copy = s;
    std::vector<char> reversed;
    CHECK(!gsa::Clean_triangle_surface::orient(copy.points.size(), copy.triangles, reversed));
    CHECK(copy.triangles == s.triangles);
  }
  // the band is a soup CGAL's orientation cannot orient without a repair
  std::vector<Point> points = band.points;
  std::vector<std::vector<std::size_t>> polygons = band.polygons();
  CHECK(!(CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons) && polygons == band.polygons()));
}
