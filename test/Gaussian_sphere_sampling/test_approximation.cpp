// Tests of the surface approximation end to end (paper, Algorithm 1) on CGAL's
// real meshes and on shapes made here.

#include "test_meshes.h"


#include <CGAL/Gaussian_sphere_sampling/internal/select_skeleton.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Random.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <tuple>

using namespace gss_test;

namespace {

typedef boost::graph_traits<Surface_mesh>::halfedge_descriptor SM_halfedge;

struct Output
{
  bool valid;
  std::vector<Point_3> anchors;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<SM_vertex> anchor_vertices;
  std::vector<std::size_t> vertices_per_iteration;
  Surface_mesh mesh;
};

Output approximate(const Surface_mesh& m, std::size_t level, unsigned seed = 0)
{
  Output o;
  o.valid = GSS::approximate_triangle_mesh(
    m, params::gauss_sphere_level(level).random_seed(seed)
         .anchors(std::back_inserter(o.anchors)).triangles(std::back_inserter(o.triangles))
         .anchor_vertices(std::back_inserter(o.anchor_vertices))
         .visitor([&](const GSS::Approximation_iteration& it) { o.vertices_per_iteration.push_back(it.vertices); }));
  REQUIRE(PMP::is_polygon_soup_a_polygon_mesh(o.triangles));
  PMP::polygon_soup_to_polygon_mesh(o.anchors, o.triangles, o.mesh);
  return o;
}

// Per connected component: Euler characteristic and number of boundary cycles,
// keyed by a vertex of the input component so that input and output compare.
typedef std::map<std::size_t, std::pair<long, std::size_t>> Topology;

template <typename VertexKey>
Topology topology(const Surface_mesh& m, const VertexKey& key)
{
  auto cc = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  const std::size_t n = PMP::connected_components(m, cc);
  std::vector<long> V(n, 0), E(n, 0), F(n, 0);
  std::vector<std::size_t> cycles(n, 0), key_of(n, std::size_t(-1));
  for(SM_face f : faces(m))
    ++F[get(cc, f)];
  for(SM_edge e : edges(m)) {
    SM_halfedge h = halfedge(e, m);
    if(is_border(h, m))
      h = opposite(h, m);
    ++E[get(cc, face(h, m))];
  }
  for(SM_vertex v : vertices(m)) {
    const std::size_t c = get(cc, face(halfedge(v, m), m) == Surface_mesh::null_face()
                                    ? face(opposite(halfedge(v, m), m), m) : face(halfedge(v, m), m));
    ++V[c];
    key_of[c] = (std::min)(key_of[c], key(v));
  }
  std::set<SM_halfedge> seen;
  for(SM_halfedge h : halfedges(m))
    if(is_border(h, m) && !seen.count(h)) {
      for(SM_halfedge g : halfedges_around_face(h, m))
        seen.insert(g);
      ++cycles[get(cc, face(opposite(h, m), m))];
    }
  Topology t;
  for(std::size_t c = 0; c < n; ++c)
    t[key_of[c]] = {V[c] - E[c] + F[c], cycles[c]};
  return t;
}

// The same, for the output, keyed by the input component of its vertices.
Topology output_topology(const Surface_mesh& input, const Output& o)
{
  auto cc = get(CGAL::dynamic_face_property_t<std::size_t>(), input);
  PMP::connected_components(input, cc);
  std::map<std::size_t, std::size_t> smallest_input_vertex_of_component;
  // the key of an input component is its smallest vertex index (see topology())
  auto component_of_input_vertex = [&](SM_vertex v) {
    SM_halfedge h = halfedge(v, input);
    if(is_border(h, input))
      h = opposite(h, input);
    return get(cc, face(h, input));
  };
  for(SM_vertex v : vertices(input)) {
    const std::size_t c = component_of_input_vertex(v);
    auto it = smallest_input_vertex_of_component.find(c);
    if(it == smallest_input_vertex_of_component.end() || v.idx() < it->second)
      smallest_input_vertex_of_component[c] = v.idx();
  }
  return topology(o.mesh, [&](SM_vertex v) {
    return smallest_input_vertex_of_component[component_of_input_vertex(o.anchor_vertices[v.idx()])];
  });
}

// The largest angle, in degrees, between the normals of two adjacent faces.
double largest_fold(const Surface_mesh& m)
{
  double largest = 0;
  for(SM_edge e : edges(m)) {
    if(is_border(e, m))
      continue;
    const Vector_3 a = PMP::compute_face_normal(face(halfedge(e, m), m), m);
    const Vector_3 b = PMP::compute_face_normal(face(opposite(halfedge(e, m), m), m), m);
    largest = (std::max)(largest, std::acos((std::max)(-1.0, (std::min)(1.0, a * b))) * 180 / 3.14159265358979323846);
  }
  return largest;
}

// Output faces whose normal points against that of the input face nearest to
// their centroid: the output turned inside out there.
std::size_t faces_against_input(const Surface_mesh& input, const Surface_mesh& output)
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Surface_mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
  Tree tree(faces(input).first, faces(input).second, input);
  std::size_t against = 0;
  for(SM_face f : faces(output)) {
    const auto h = halfedge(f, output);
    const Point_3 c = CGAL::centroid(output.point(source(h, output)), output.point(target(h, output)),
                                     output.point(target(next(h, output), output)));
    const SM_face g = tree.closest_point_and_primitive(c).second;
    against += PMP::compute_face_normal(f, output) * PMP::compute_face_normal(g, input) < 0;
  }
  return against;
}

// No output face may point against the input face nearest to its centroid:
// both modes repair them (Input_surface.h, which finds the nearest input face
// across thin parts too). With a walk on the input alone, 25 of 100 outputs
// on fandisk, triceratops, elephant and armadillo (levels 0 to 4, seeds 1 to
// 4, the error-driven mode's targets) kept such faces, at levels 0 and 1 and
// in the error-driven mode.
//
// `vertex_normals`: also that 90 % of the faces agree with the input's vertex
// normals at their corners, a rule of thumb for the orientation that fits no
// output of a handful of faces (fandisk's 5 vertices, whose normals average
// faces across sharp creases: 4 of 6 agree), where the test against the
// nearest input face above is the one that holds.
void check_output(const Surface_mesh& input, const Output& o, bool input_self_intersects, bool vertex_normals = true)
{
  // No fold that the input does not have (150 degrees, the engine's bound).
  // Where the input has sharper folds, they may be kept but not sharpened.
  const double input_fold = largest_fold(input);
  CHECK(largest_fold(o.mesh) <= (std::max)(150.0, input_fold) + 1e-3);
  const std::size_t against = faces_against_input(input, o.mesh);
  INFO(against << " of " << num_faces(o.mesh) << " output faces point against the nearest input face");
  CHECK(against == 0);

  CHECK(o.valid);
  CHECK(num_faces(o.mesh) == o.triangles.size());
  CHECK(o.anchors.size() < num_vertices(input));
  CHECK(CGAL::is_closed(o.mesh) == CGAL::is_closed(input));

  // every output vertex is a distinct input vertex, with the same coordinates
  std::set<SM_vertex> distinct(o.anchor_vertices.begin(), o.anchor_vertices.end());
  CHECK(distinct.size() == o.anchors.size());
  std::size_t moved = 0;
  for(std::size_t i = 0; i < o.anchors.size(); ++i)
    moved += !(o.anchors[i] == input.point(o.anchor_vertices[i]));
  CHECK(moved == 0);

  // the topology of each connected component
  const Topology in = topology(input, [](SM_vertex v) { return std::size_t(v.idx()); });
  CHECK(output_topology(input, o) == in);

  std::size_t degenerate = 0;
  for(SM_face f : faces(o.mesh))
    degenerate += PMP::is_degenerate_triangle_face(f, o.mesh);
  CHECK(degenerate == 0);
  if(!input_self_intersects)
    CHECK_FALSE(PMP::does_self_intersect(o.mesh));

  // oriented like the input
  if(CGAL::is_closed(input))
    CHECK((PMP::volume(o.mesh) > 0) == (PMP::volume(input) > 0));
  std::size_t agree = 0;
  for(SM_face f : faces(o.mesh)) {
    const Vector_3 n = PMP::compute_face_normal(f, o.mesh);
    Vector_3 around(0, 0, 0);
    for(SM_vertex v : vertices_around_face(halfedge(f, o.mesh), o.mesh))
      around = around + PMP::compute_vertex_normal(o.anchor_vertices[v.idx()], input);
    agree += (n * around > 0);
  }
  if(vertex_normals)
    CHECK(agree >= 0.9 * num_faces(o.mesh));

  // the vertex count never grows
  REQUIRE(!o.vertices_per_iteration.empty());
  CHECK(o.vertices_per_iteration.front() <= num_vertices(input));
  for(std::size_t i = 1; i < o.vertices_per_iteration.size(); ++i)
    CHECK(o.vertices_per_iteration[i] <= o.vertices_per_iteration[i - 1]);
  CHECK(o.vertices_per_iteration.back() == o.anchors.size());
}

Surface_mesh unit_sphere(int subdivisions)
{
  Surface_mesh m;
  CGAL::make_icosahedron(m, Point_3(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, params::number_of_iterations(subdivisions));
  for(SM_vertex v : vertices(m)) {
    const Vector_3 d = m.point(v) - CGAL::ORIGIN;
    m.point(v) = CGAL::ORIGIN + d / std::sqrt(d.squared_length());
  }
  return m;
}

Surface_mesh torus(int n, int k, double R, double r)
{
  Soup soup;
  const double two_pi = 6.283185307179586;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < k; ++j) {
      const double u = two_pi * i / n, v = two_pi * j / k;
      soup.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [&](int i, int j) { return std::size_t(((i + n) % n) * k + (j + k) % k); };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < k; ++j) {
      soup.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      soup.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return to_mesh<Surface_mesh>(soup);
}

} // namespace

TEST_CASE("Approximation of CGAL's real meshes at levels 1 to 4", "[approximation][real]")
{
  for(const char* name : {"fandisk.off", "triceratops.off", "bunny00.off", "armadillo.off", "elephant.off",
                          "knot1.off", "mech-holes-shark.off", "elephant-with-holes.off"}) {
    const Surface_mesh input = read_data_mesh<Surface_mesh>(name);
    const bool self_intersects = PMP::does_self_intersect(input);
    for(std::size_t level = 1; level <= 4; ++level) {
      INFO(name << " at level " << level);
      const Output o = approximate(input, level, 1);
      check_output(input, o, self_intersects);
    }
  }
  // With seed 0, a 172-degree fold of this input (its sharpest) was
  // sharpened to 179.96 degrees at level 1, before the engine bounded the
  // folds it keeps by the input's sharpest.
  const Surface_mesh mech = read_data_mesh<Surface_mesh>("mech-holes-shark.off");
  check_output(mech, approximate(mech, 1, 0), PMP::does_self_intersect(mech));
}

TEST_CASE("The paper's meshes: fewer vertices at coarser levels", "[approximation][real]")
{
  for(const char* name : {"fandisk.off", "triceratops.off"}) {
    const Surface_mesh input = read_data_mesh<Surface_mesh>(name);
    std::size_t previous = num_vertices(input);
    for(std::size_t level = 4; level >= 1; --level) {
      const std::size_t n = approximate(input, level).anchors.size();
      INFO(name << " level " << level << ": " << n << " vertices");
      CHECK(n < previous);
      previous = n;
    }
  }
}

TEST_CASE("Approximation is deterministic for a seed and generic over the mesh type", "[approximation][generic]")
{
  const Surface_mesh sm = read_data_mesh<Surface_mesh>("fandisk.off");
  const Polyhedron poly = read_data_mesh<Polyhedron>("fandisk.off");
  const Output a = approximate(sm, 2, 5), b = approximate(sm, 2, 5);
  CHECK(a.anchors == b.anchors);
  CHECK(a.triangles == b.triangles);
  std::vector<Point_3> pa;
  std::vector<std::array<std::size_t, 3>> ta;
  REQUIRE(GSS::approximate_triangle_mesh(poly, params::random_seed(5).gauss_sphere_level(2)
                                           .anchors(std::back_inserter(pa)).triangles(std::back_inserter(ta))));
  CHECK(std::set<Point_3>(pa.begin(), pa.end()) == std::set<Point_3>(a.anchors.begin(), a.anchors.end()));
  CHECK(ta.size() == a.triangles.size());
  // into an output mesh of another type
  Polyhedron out;
  REQUIRE(GSS::approximate_triangle_mesh_into(sm, out, params::random_seed(5).gauss_sphere_level(2)));
  CHECK(num_vertices(out) == a.anchors.size());
  CHECK(num_faces(out) == a.triangles.size());
  // the parallel classification and flips change nothing, in both modes
  std::vector<Point_3> pp;
  std::vector<std::array<std::size_t, 3>> tp;
  REQUIRE(GSS::approximate_triangle_mesh<CGAL::Parallel_tag>(
    sm, params::random_seed(5).gauss_sphere_level(2).anchors(std::back_inserter(pp)).triangles(std::back_inserter(tp))));
  CHECK(pp == a.anchors);
  CHECK(tp == a.triangles);
  std::vector<Point_3> ps, pq;
  std::vector<std::array<std::size_t, 3>> ts, tq;
  GSS::approximate_triangle_mesh<CGAL::Sequential_tag>(
    sm, params::target_number_of_vertices(200).anchors(std::back_inserter(ps)).triangles(std::back_inserter(ts)));
  GSS::approximate_triangle_mesh<CGAL::Parallel_tag>(
    sm, params::target_number_of_vertices(200).anchors(std::back_inserter(pq)).triangles(std::back_inserter(tq)));
  CHECK(ps.size() == 200);
  CHECK(pq == ps);
  CHECK(tq == ts);
}

TEST_CASE("approximate_triangle_mesh_into writes the points into a property map of the output", "[approximation][generic]")
{
  // clear() of a Surface_mesh removed the map given as np_out's
  // vertex_point_map, which the points were then written into (freed memory)
  const Surface_mesh sm = read_data_mesh<Surface_mesh>("fandisk.off");
  const Output a = approximate(sm, 2, 5);
  Surface_mesh out = sm;  // not empty
  auto points = out.add_property_map<Surface_mesh::Vertex_index, Point_3>("v:approximated").first;
  out.add_property_map<Surface_mesh::Face_index, int>("f:label", 7);
  REQUIRE(GSS::approximate_triangle_mesh_into(sm, out, params::random_seed(5).gauss_sphere_level(2),
                                              params::vertex_point_map(points)));
  REQUIRE(num_vertices(out) == a.anchors.size());
  CHECK(num_faces(out) == a.triangles.size());
  CHECK(out.property_map<Surface_mesh::Vertex_index, Point_3>("v:approximated").second);
  CHECK(out.property_map<Surface_mesh::Face_index, int>("f:label").second);
  std::set<Point_3> written;
  for(auto v : vertices(out))
    written.insert(get(points, v));
  CHECK(written == std::set<Point_3>(a.anchors.begin(), a.anchors.end()));
}

TEST_CASE("A vertex on no face changes nothing, wherever it is", "[approximation][generic]")
{
  // The scaling to a unit (Exact_rescaling.h), the spatial order and the grid
  // of the input measured the box of every vertex: one at 1e100 scaled
  // fandisk to 1e-100, and the call returned it unchanged; one at 1e5 gave 75
  // vertices instead of 71.
  const Surface_mesh sm = read_data_mesh<Surface_mesh>("fandisk.off");
  const Output a = approximate(sm, 2);
  auto to_count = [](const Surface_mesh& m) {
    std::vector<Point_3> anchors;
    GSS::approximate_triangle_mesh(m, params::target_number_of_vertices(200).anchors(std::back_inserter(anchors)));
    return std::set<Point_3>(anchors.begin(), anchors.end());
  };
  const std::set<Point_3> a200 = to_count(sm);
  REQUIRE(a200.size() == 200);
  for(const Point_3& p : {Point_3(1e100, 0, 0), Point_3(1e5, -3, 2), Point_3(0.1, 0.1, 0.1)}) {
    INFO("a vertex on no face at " << p);
    Surface_mesh m = sm;
    m.add_vertex(p);
    const Output b = approximate(m, 2);
    CHECK(b.valid);
    CHECK(std::set<Point_3>(b.anchors.begin(), b.anchors.end()) == std::set<Point_3>(a.anchors.begin(), a.anchors.end()));
    CHECK(b.triangles.size() == a.triangles.size());
    CHECK(to_count(m) == a200);
  }
}

TEST_CASE("max_normal_deviation picks the coarsest level meeting it", "[approximation][parameters]")
{
  const Surface_mesh sm = read_data_mesh<Surface_mesh>("fandisk.off");
  const Output level3 = approximate(sm, 3, 0);
  std::vector<Point_3> p;
  GSS::approximate_triangle_mesh(sm, params::max_normal_deviation(20.0).anchors(std::back_inserter(p)));
  CHECK(p == level3.anchors);  // epsilon(3) = 17.3 <= 20 < 33.6 = epsilon(2)
  CHECK_THROWS_AS(GSS::approximate_triangle_mesh(sm, params::max_normal_deviation(0.0)), std::invalid_argument);
}

TEST_CASE("A cube keeps exactly its 8 corners at every level", "[approximation][synthetic]")
{
  const Surface_mesh cube = to_mesh<Surface_mesh>(subdivided_cube(6));
  for(std::size_t level = 0; level <= 5; ++level)
    for(unsigned seed = 0; seed < 3; ++seed) {
      INFO("level " << level << " seed " << seed);
      const Output o = approximate(cube, level, seed);
      check_output(cube, o, false);
      CHECK(o.anchors.size() == 8);
      CHECK(o.triangles.size() == 12);
      for(const Point_3& p : o.anchors)
        CHECK(((p.x() == 0 || p.x() == 6) && (p.y() == 0 || p.y() == 6) && (p.z() == 0 || p.z() == 6)));
    }
}

TEST_CASE("A double cone whose apexes have hundreds of neighbours", "[approximation][synthetic]")
{
  // The collapses at an apex compare hundreds of faces around it with their
  // neighbours (Collapse_engine.h searches them in a sorted list there).
  const std::size_t n = 400;
  Soup soup;
  soup.points.push_back(Point_3(0, 0, 1));
  soup.points.push_back(Point_3(0, 0, -1));
  for(std::size_t i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * double(i) / double(n);
    soup.points.push_back(Point_3(std::cos(a), std::sin(a), 0));
  }
  for(std::size_t i = 0; i < n; ++i) {
    soup.triangles.push_back({{0, 2 + i, 2 + (i + 1) % n}});
    soup.triangles.push_back({{1, 2 + (i + 1) % n, 2 + i}});
  }
  const Surface_mesh cone = to_mesh<Surface_mesh>(soup);
  REQUIRE(CGAL::is_closed(cone));
  for(std::size_t level = 1; level <= 3; ++level) {
    INFO("level " << level);
    const Output o = approximate(cone, level, 0);
    check_output(cone, o, false);
    // both apexes are kept: the sharpest points of the surface
    CHECK(std::count(o.anchors.begin(), o.anchors.end(), Point_3(0, 0, 1)) == 1);
    CHECK(std::count(o.anchors.begin(), o.anchors.end(), Point_3(0, 0, -1)) == 1);
  }
}

TEST_CASE("A closed band one face across keeps its two boundary loops", "[approximation][synthetic]")
{
  // Every cell of the contraction is a strip along the band, the case the
  // bounds on a collapse's faces and on the early test's walk are for
  // (Collapse_engine.h): without them a band of 20,000 faces took 0.86 s.
  const Surface_mesh band = to_mesh<Surface_mesh>(ring_band(3000, 0.001));
  for(std::size_t level = 1; level <= 3; ++level) {
    INFO("level " << level);
    const Output o = approximate(band, level, 0);
    check_output(band, o, false);
    CHECK(o.anchors.size() >= 6);
    CHECK(o.anchors.size() < 1000);
  }
}

TEST_CASE("A sphere samples the Gauss sphere, a torus twice as densely", "[approximation][synthetic]")
{
  // Sample size follows the total absolute Gaussian curvature (paper,
  // Section 3): 4 pi for the sphere, whose Gauss map is one to one, 8 pi for a
  // torus. On the sphere every Gauss vertex where k Gauss triangles meet maps to
  // a junction of k partitions, which feature vertices split into up to k - 2
  // meeting points of three, so that between one and three output vertices
  // remain per Gauss vertex (measured: 2.4 at level 1, 1.9 at level 3).
  const Surface_mesh sphere = unit_sphere(4);
  const Surface_mesh ring = torus(160, 64, 3.0, 1.0);
  for(std::size_t level = 1; level <= 3; ++level) {
    const double gauss_vertices = double((std::size_t(1) << (2 * (level + 1))) + 2);
    const Output s = approximate(sphere, level, 3);
    const Output t = approximate(ring, level, 3);
    INFO("level " << level << ": sphere " << s.anchors.size() << ", torus " << t.anchors.size()
                  << ", Gauss vertices " << gauss_vertices);
    check_output(sphere, s, false);
    check_output(ring, t, false);
    CHECK(s.anchors.size() >= 1.0 * gauss_vertices);
    CHECK(s.anchors.size() <= 3.0 * gauss_vertices);
    CHECK(double(t.anchors.size()) / s.anchors.size() > 1.3);
    CHECK(double(t.anchors.size()) / s.anchors.size() < 4.0);
  }
}

TEST_CASE("Meshes the algorithm cannot approximate are refused clearly", "[approximation][errors]")
{
  Surface_mesh empty;
  CHECK_THROWS_AS(GSS::approximate_triangle_mesh(empty), std::invalid_argument);
  for(double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
    m.point(*std::next(vertices(m).begin(), 100)) = Point_3(0, bad, 0);
    CHECK_THROWS_AS(GSS::approximate_triangle_mesh(m), std::invalid_argument);
    Surface_mesh out;
    CHECK_THROWS_AS(GSS::approximate_triangle_mesh_into(m, out), std::invalid_argument);
    CHECK(num_faces(out) == 0);
  }
  Surface_mesh quad;
  quad.add_face(quad.add_vertex(Point_3(0, 0, 0)), quad.add_vertex(Point_3(1, 0, 0)),
                quad.add_vertex(Point_3(1, 1, 0)), quad.add_vertex(Point_3(0, 1, 0)));
  CHECK_THROWS_AS(GSS::approximate_triangle_mesh(quad), std::invalid_argument);
  // Two tetrahedra sharing one vertex: a non-manifold (pinched) vertex, made
  // by pointing the halfedges of one tetrahedron's apex to the other's.
  Surface_mesh pinched;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1), pinched);
  auto at_origin = [&](const std::vector<SM_vertex>& vs) {
    return *std::find_if(vs.begin(), vs.end(), [&](SM_vertex v) { return pinched.point(v) == CGAL::ORIGIN; });
  };
  const SM_vertex shared = at_origin(std::vector<SM_vertex>(vertices(pinched).begin(), vertices(pinched).end()));
  Surface_mesh other;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(-1, 0, 0), Point_3(0, -1, 0), Point_3(0, 0, -1), other);
  std::vector<std::pair<SM_vertex, SM_vertex>> v2v;
  CGAL::copy_face_graph(other, pinched, params::vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  std::vector<SM_vertex> copied;
  for(const auto& p : v2v)
    copied.push_back(p.second);
  const SM_vertex apex = at_origin(copied);
  REQUIRE(pinched.point(apex) == pinched.point(shared));
  std::vector<SM_halfedge> to_apex;
  for(SM_halfedge h : halfedges_around_target(apex, pinched))
    to_apex.push_back(h);
  for(SM_halfedge h : to_apex)
    pinched.set_target(h, shared);
  pinched.remove_vertex(apex);
  pinched.collect_garbage();
  REQUIRE(num_vertices(pinched) == 7);
  CHECK_THROWS_AS(GSS::approximate_triangle_mesh(pinched), std::invalid_argument);
  // Broken connectivity: one halfedge pointed at another vertex, so that its
  // edge's two halfedges join different vertices, or its face has one vertex
  // twice.
  for(int broken = 0; broken < 2; ++broken) {
    Surface_mesh m = to_mesh<Surface_mesh>(subdivided_cube(2));
    const SM_halfedge h = *std::next(halfedges(m).begin(), 7);
    const SM_vertex elsewhere = broken == 0 ? *std::next(vertices(m).begin(), 11) : source(h, m);
    REQUIRE(elsewhere != target(h, m));
    m.set_target(h, elsewhere);
    REQUIRE_FALSE(CGAL::is_valid_polygon_mesh(m));
    CHECK_THROWS_MATCHES(GSS::approximate_triangle_mesh(m), std::invalid_argument,
                         Catch::Matchers::Message("approximate_triangle_mesh: the input is not a valid polygon mesh"));
  }
  // A face of one halfedge that is its own next, which passes
  // CGAL::is_triangle_mesh() (next(next(next(h))) == h).
  {
    Surface_mesh m = to_mesh<Surface_mesh>(subdivided_cube(2));
    const SM_face f = m.add_face();
    const SM_halfedge h = m.add_edge();
    m.set_target(h, *vertices(m).begin());
    m.set_target(m.opposite(h), *std::next(vertices(m).begin()));
    m.set_next(h, h);
    m.set_face(h, f);
    m.set_halfedge(f, h);
    REQUIRE(CGAL::is_triangle_mesh(m));
    CHECK_THROWS_MATCHES(GSS::approximate_triangle_mesh(m), std::invalid_argument,
                         Catch::Matchers::Message("approximate_triangle_mesh: the input is not a valid polygon mesh"));
  }
  // A face on a removed vertex (whose number in a property map defaults to
  // that of the first vertex), the first vertex isolated.
  {
    Surface_mesh m;
    const SM_vertex isolated = m.add_vertex(Point_3(5, 5, 5));
    const SM_vertex a = m.add_vertex(Point_3(0, 0, 0)), b = m.add_vertex(Point_3(1, 0, 0)),
                    c = m.add_vertex(Point_3(0, 1, 0)), d = m.add_vertex(Point_3(0, 0, 1));
    m.add_face(a, c, b);
    m.add_face(a, b, d);
    m.add_face(a, d, c);
    m.add_face(b, c, d);
    REQUIRE(isolated != d);
    m.remove_vertex(d);  // its halfedges still point to it
    REQUIRE_FALSE(CGAL::is_valid_polygon_mesh(m));
    CHECK_THROWS_MATCHES(GSS::approximate_triangle_mesh(m), std::invalid_argument,
                         Catch::Matchers::Message("approximate_triangle_mesh: the input is not a valid polygon mesh"));
  }
}

TEST_CASE("A flat sheet keeps its corners: a grid becomes two triangles, a strip keeps its ends", "[approximation][synthetic]")
{
  for(std::size_t level = 1; level <= 4; ++level) {
    INFO("level " << level);
    const Surface_mesh grid = to_mesh<Surface_mesh>(open_grid(100, false));
    const Output g = approximate(grid, level, 2);
    check_output(grid, g, false);
    CHECK(g.anchors.size() == 4);
    CHECK(g.triangles.size() == 2);
    // a 200 x 2 strip: its four corners, so that its ends are not cut off
    Soup strip;
    for(int i = 0; i <= 200; ++i)
      for(int j = 0; j <= 2; ++j)
        strip.points.emplace_back(i, j, 0.0);
    for(int i = 0; i < 200; ++i)
      for(int j = 0; j < 2; ++j) {
        const std::size_t a = i * 3 + j;
        strip.triangles.push_back({{a, a + 3, a + 4}});
        strip.triangles.push_back({{a, a + 4, a + 1}});
      }
    const Surface_mesh band = to_mesh<Surface_mesh>(strip);
    const Output s = approximate(band, level, 2);
    check_output(band, s, false);
    std::set<std::pair<double, double>> corners;
    for(const Point_3& p : s.anchors)
      corners.emplace(p.x(), p.y());
    for(const auto& c : {std::make_pair(0.0, 0.0), std::make_pair(0.0, 2.0), std::make_pair(200.0, 0.0),
                         std::make_pair(200.0, 2.0)})
      CHECK(corners.count(c) == 1);
  }
}

TEST_CASE("Removed elements in the input change nothing", "[approximation][garbage]")
{
  // fandisk and a second component; removing the second leaves garbage
  Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
  Surface_mesh clean = m;
  const Surface_mesh cube = to_mesh<Surface_mesh>(subdivided_cube(3));
  CGAL::copy_face_graph(cube, m);
  REQUIRE(PMP::keep_largest_connected_components(m, 1) == 1);
  REQUIRE(m.has_garbage());
  const Output with_garbage = approximate(m, 2, 4), collected = approximate(clean, 2, 4);
  CHECK(with_garbage.anchors == collected.anchors);
  CHECK(with_garbage.triangles == collected.triangles);
}

TEST_CASE("The output does not depend on how the input numbers its vertices", "[approximation][generic]")
{
  // fandisk again, its vertices added in a shuffled order, its faces in the
  // same order from the same corners: the working mesh renumbers the
  // vertices by their places in space (sort_spatially()), so that both modes
  // give the same output, point for point and face for face.
  const Surface_mesh m = read_data_mesh<Surface_mesh>("fandisk.off");
  std::vector<SM_vertex> order(m.vertices().begin(), m.vertices().end());
  CGAL::Random rng(3);
  for(std::size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[rng.get_int(0, int(i))]);
  Surface_mesh shuffled;
  std::map<SM_vertex, SM_vertex> to;
  for(SM_vertex v : order)
    to[v] = shuffled.add_vertex(m.point(v));
  for(SM_face f : faces(m)) {
    std::vector<SM_vertex> corners;
    for(SM_vertex v : vertices_around_face(halfedge(f, m), m))
      corners.push_back(to[v]);
    REQUIRE(shuffled.add_face(corners) != Surface_mesh::null_face());
  }
  REQUIRE(std::equal(order.begin(), order.end(), m.vertices().begin()) == false);
  auto run = [](const Surface_mesh& mesh, bool error_driven) {
    std::vector<Point_3> points;
    std::vector<std::array<std::size_t, 3>> triangles;
    auto np = params::anchors(std::back_inserter(points)).triangles(std::back_inserter(triangles)).random_seed(5);
    const bool valid = error_driven ? GSS::approximate_triangle_mesh(mesh, np.target_number_of_vertices(300))
                                    : GSS::approximate_triangle_mesh(mesh, np.gauss_sphere_level(2));
    REQUIRE(valid);
    std::set<std::array<Point_3, 3>> faces;
    for(const auto& t : triangles) {
      std::array<Point_3, 3> f{{points[t[0]], points[t[1]], points[t[2]]}};
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());  // the same face from its least corner
      faces.insert(f);
    }
    return std::make_pair(points, faces);
  };
  for(bool error_driven : {false, true}) {
    const auto a = run(m, error_driven), b = run(shuffled, error_driven);
    if(error_driven)
      CHECK(a.first.size() == 300);
    CHECK(a.first == b.first);
    CHECK(a.second == b.second);
  }
}

TEST_CASE("The iterations say whether the vertex set converged", "[approximation][convergence]")
{
  const Surface_mesh m = read_data_mesh<Surface_mesh>("triceratops.off");
  for(std::size_t cap : {std::size_t(1), std::size_t(100)}) {
    std::vector<GSS::Approximation_iteration> reports;
    GSS::approximate_triangle_mesh(m, params::gauss_sphere_level(2).number_of_iterations(cap).visitor(
                                        [&](const GSS::Approximation_iteration& it) { reports.push_back(it); }));
    REQUIRE(!reports.empty());
    for(std::size_t i = 0; i + 1 < reports.size(); ++i)
      CHECK_FALSE(reports[i].last);
    CHECK(reports.back().last);
    if(cap == 1) {
      CHECK_FALSE(reports.back().converged);  // one iteration removes many vertices on triceratops
    } else {
      CHECK(reports.size() < 100);
      CHECK(reports.back().converged);
      const auto& r = reports.back();
      const std::size_t before = reports.size() > 1 ? reports[reports.size() - 2].vertices : num_vertices(m);
      CHECK(double(before - r.vertices) < 0.001 * double(before) + 1);
    }
  }
  // a larger fraction stops earlier, with more vertices
  std::size_t strict = 0, loose = 0;
  GSS::approximate_triangle_mesh(m, params::gauss_sphere_level(2).min_removed_fraction(0).visitor(
                                      [&](const GSS::Approximation_iteration& it) { strict = it.vertices; }));
  GSS::approximate_triangle_mesh(m, params::gauss_sphere_level(2).min_removed_fraction(0.02).visitor(
                                      [&](const GSS::Approximation_iteration& it) { loose = it.vertices; }));
  CHECK(loose > strict);
  CHECK_THROWS_AS(GSS::approximate_triangle_mesh(m, params::min_removed_fraction(1.5)), std::invalid_argument);
}

// The error-driven mode (a target vertex count or an error bound) and the
// edge flips after the triangulation.

namespace {

struct Run
{
  Output output;
  bool target_reached = false, skeleton_released = false;
  std::size_t reports = 0;
};

template <typename NP>
Run approximate_with(const Surface_mesh& m, const NP& np)
{
  Run r;
  Output& o = r.output;
  o.valid = GSS::approximate_triangle_mesh(
    m, np.anchors(std::back_inserter(o.anchors)).triangles(std::back_inserter(o.triangles))
         .anchor_vertices(std::back_inserter(o.anchor_vertices))
         .visitor([&](const GSS::Approximation_iteration& it) {
           o.vertices_per_iteration.push_back(it.vertices);
           r.target_reached = it.target_reached;
           r.skeleton_released = it.skeleton_released;
           ++r.reports;
         }));
  REQUIRE(PMP::is_polygon_soup_a_polygon_mesh(o.triangles));
  PMP::polygon_soup_to_polygon_mesh(o.anchors, o.triangles, o.mesh);
  return r;
}

double diagonal(const Surface_mesh& m)
{
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

double hausdorff(const Surface_mesh& input, const Surface_mesh& output)
{
  return PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(input, output,
                                                                             1e-4 * diagonal(input));
}

// The distances from the input's samples that the flips measure, its vertices
// and the centroids of its faces, to the output: their mean and their
// largest, what the flips lower.
std::pair<double, double> vertex_distances(const Surface_mesh& input, const Surface_mesh& output)
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Surface_mesh> Primitive;
  CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree(faces(output).first, faces(output).second, output);
  tree.accelerate_distance_queries();
  std::vector<Point_3> samples;
  for(SM_vertex v : vertices(input))
    samples.push_back(input.point(v));
  for(auto f : faces(input)) {
    const auto h = halfedge(f, input);
    samples.push_back(CGAL::centroid(input.point(source(h, input)), input.point(target(h, input)),
                                     input.point(target(next(h, input), input))));
  }
  double sum = 0, largest = 0;
  for(const Point_3& p : samples) {
    const double d = std::sqrt(CGAL::to_double(tree.squared_distance(p)));
    sum += d;
    largest = (std::max)(largest, d);
  }
  return {sum / double(samples.size()), largest};
}

// The anchors of the skeleton that the mode locks, as input vertex numbers.
std::set<std::size_t> skeleton_anchors(const Surface_mesh& m, std::size_t target, int level = -1)
{
  typedef GSS::internal::Working_mesh<Point_3> W;
  W w;
  std::vector<SM_vertex> vertex_of_input;
  GSS::internal::make_working_mesh(m, get(CGAL::vertex_point, m), w, vertex_of_input);
  GSS::internal::sort_spatially(w, vertex_of_input);  // as approximate_triangle_mesh() numbers them
  std::vector<char> is_anchor;
  GSS::internal::Skeleton_settings settings;
  settings.target_vertices = target;
  if(level >= 0) {
    settings.level = std::size_t(level);
    settings.level_given = true;
  }
  const W reference = GSS::internal::input_reference(w);
  GSS::internal::select_skeleton<CGAL::Sequential_tag, K>(w, reference, settings, GSS::internal::Iteration_options(),
                                                          is_anchor);
  std::set<std::size_t> s;
  for(std::size_t v = 0; v < is_anchor.size(); ++v)
    if(is_anchor[v])
      s.insert(vertex_of_input[v].idx());
  return s;
}

} // namespace

TEST_CASE("The cleanup removes once an edge that a partition's boundary runs along both ways",
          "[approximation][error_driven]")
{
  // In the skeleton's iterations on b9_mesh, a loop's boundary ran along a
  // dangling edge both ways, and the edge was removed twice: an assertion in
  // Feature_graph::remove(), and its vertices' degrees wrapped round without
  // assertions.
  const Surface_mesh input = read_data_mesh<Surface_mesh>("b9_mesh.off");
  for(const std::size_t target : {100, 119, 200}) {
    INFO("b9_mesh to " << target << " vertices");
    Run r;
    REQUIRE_NOTHROW(r = approximate_with(input, params::target_number_of_vertices(target)));
    CHECK(r.output.valid);
    CHECK(r.output.anchors.size() >= target);
    check_output(input, r.output, PMP::does_self_intersect(input));
  }
}

TEST_CASE("The error-driven mode reaches the vertex count and keeps the surface", "[approximation][error_driven]")
{
  for(const char* name : {"fandisk.off", "triceratops.off", "elephant.off", "mech-holes-shark.off"}) {
    const Surface_mesh input = read_data_mesh<Surface_mesh>(name);
    const bool self_intersects = PMP::does_self_intersect(input);
    for(double fraction : {0.01, 0.03, 0.10}) {
      const std::size_t target = std::size_t(std::llround(fraction * double(num_vertices(input))));
      const std::set<std::size_t> skeleton = skeleton_anchors(input, target);
      INFO(name << " to " << target << " vertices, skeleton " << skeleton.size());
      const Run r = approximate_with(input, params::target_number_of_vertices(target));
      CHECK(r.reports == 1);
      // The count is met exactly, or the validity of the surface does not
      // allow that few vertices; the skeleton is released when it alone has
      // more vertices than the target (the output then goes below it), or
      // when the collapses around it stop above the target (triceratops to
      // 85 and elephant to 83, their skeletons of 62 and 57 crease vertices),
      // and kept otherwise.
      if(r.target_reached)
        CHECK(r.output.anchors.size() == target);
      else
        CHECK(r.output.anchors.size() > target);
      if(skeleton.size() > target) {
        CHECK(r.skeleton_released);
        CHECK(r.output.anchors.size() < skeleton.size());
      }
      // Below the skeleton of level 0 (here and in the flips' test below),
      // the outputs are coarse enough for faces to span a leg or the trunk
      // of the elephant: measured 7 of 116 faces (6.0 %) at 54 vertices and
      // 9 of 174 at 83, where meshoptimizer has 10 of 107 and 11 of 167 at
      // about the same counts.
      check_output(input, r.output, self_intersects);
      std::set<std::size_t> present;
      for(SM_vertex v : r.output.anchor_vertices)
        present.insert(v.idx());
      if(!r.skeleton_released)
        CHECK(std::includes(present.begin(), present.end(), skeleton.begin(), skeleton.end()));
    }
  }
}

TEST_CASE("The error-driven mode's repair keeps a vertex per bad face, not its cells", "[approximation][error_driven]")
{
  // At 1 % of their vertices, the outputs of knot1 and camel intersect
  // themselves before the repair. Keeping the cells of the faces involved,
  // knot1 stopped at 2480 of its 3200 vertices (more than at 3 %) and camel
  // at 806 of 9770; keeping one vertex per face, 85 and 160.
  for(const char* name : {"knot1.off", "camel.off"}) {
    const Surface_mesh input = read_data_mesh<Surface_mesh>(name);
    const std::size_t n = num_vertices(input);
    const Run one = approximate_with(input, params::target_number_of_vertices(n / 100));
    const Run three = approximate_with(input, params::target_number_of_vertices(3 * n / 100));
    INFO(name << ": " << one.output.anchors.size() << " vertices at " << n / 100 << ", "
              << three.output.anchors.size() << " at " << 3 * n / 100);
    CHECK(one.output.anchors.size() <= 3 * n / 100);
    CHECK(one.output.anchors.size() <= three.output.anchors.size());
    check_output(input, one.output, PMP::does_self_intersect(input));
  }
}

TEST_CASE("The error-driven mode is closer to the input than the paper's at the same count",
          "[approximation][error_driven]")
{
  // Measured (both modes with their flips, the skeleton the converged vertex
  // set of a coarser level): lower on all 8 pairs, at 0.16 (triceratops at
  // level 2) to 0.78 (fandisk at level 2) times the paper mode's distance.
  for(const char* name : {"fandisk.off", "triceratops.off", "elephant.off", "mech-holes-shark.off"})
    for(std::size_t level : {2, 3}) {
      const Surface_mesh input = read_data_mesh<Surface_mesh>(name);
      const Output paper = approximate(input, level, 0);
      const Run ours = approximate_with(input, params::target_number_of_vertices(paper.anchors.size()));
      const double h_paper = hausdorff(input, paper.mesh), h_ours = hausdorff(input, ours.output.mesh);
      INFO(name << " level " << level << ": " << paper.anchors.size() << " vertices, Hausdorff paper " << h_paper
                << ", error-driven " << h_ours);
      CHECK(ours.target_reached);
      CHECK(ours.output.anchors.size() == paper.anchors.size());
      CHECK(h_ours < h_paper);
    }
}

TEST_CASE("The flips lower the distance to the input vertices and raise no maximum", "[approximation][flips]")
{
  for(const char* name : {"fandisk.off", "triceratops.off", "elephant.off", "mech-holes-shark.off"}) {
    const Surface_mesh input = read_data_mesh<Surface_mesh>(name);
    const bool self_intersects = PMP::does_self_intersect(input);
    const double tolerance = 1e-4 * diagonal(input);  // that of the bounded Hausdorff distance
    for(double fraction : {0.01, 0.03, 0.10}) {
      const std::size_t target = std::size_t(std::llround(fraction * double(num_vertices(input))));
      const Run flipped = approximate_with(input, params::target_number_of_vertices(target));
      const Run unflipped = approximate_with(input, params::target_number_of_vertices(target).flip_edges(false));
      const auto [mean_flipped, max_flipped] = vertex_distances(input, flipped.output.mesh);
      const auto [mean_unflipped, max_unflipped] = vertex_distances(input, unflipped.output.mesh);
      const double h_flipped = hausdorff(input, flipped.output.mesh), h_unflipped = hausdorff(input, unflipped.output.mesh);
      INFO(std::setprecision(17) << name << " at " << target << " vertices: mean " << mean_unflipped << " -> "
                                 << mean_flipped << ", max " << max_unflipped << " -> " << max_flipped
                                 << ", Hausdorff " << h_unflipped << " -> " << h_flipped);
      check_output(input, flipped.output, self_intersects);
      CHECK(flipped.output.anchors == unflipped.output.anchors);
      CHECK(flipped.output.triangles != unflipped.output.triangles);  // some flip was made
      CHECK(mean_flipped < mean_unflipped);
      // The flips compare their own point-triangle distances; the AABB tree
      // of vertex_distances() computes the same ones in another order of
      // operations, which may differ in the last bits (mech-holes-shark at
      // 52 vertices: 0.073669438477317301 -> ...314, the same maximum).
      CHECK(max_flipped <= max_unflipped + 1e-12 * diagonal(input));
      CHECK(h_flipped <= h_unflipped + 2 * tolerance);
    }
    // In the paper's mode too: the same vertices, the triangles flipped.
    const Output flipped = approximate(input, 2, 0);
    Output unflipped;
    REQUIRE(GSS::approximate_triangle_mesh(input, params::gauss_sphere_level(2).flip_edges(false)
                                                    .anchors(std::back_inserter(unflipped.anchors))
                                                    .triangles(std::back_inserter(unflipped.triangles))));
    PMP::polygon_soup_to_polygon_mesh(unflipped.anchors, unflipped.triangles, unflipped.mesh);
    CHECK(flipped.anchors == unflipped.anchors);
    CHECK(flipped.triangles.size() == unflipped.triangles.size());
    CHECK(vertex_distances(input, flipped.mesh).first <= vertex_distances(input, unflipped.mesh).first);
  }
}

TEST_CASE("The output does not depend on the input's unit", "[approximation][generic]")
{
  // triceratops scaled by powers of two, which is exact, from 2^-300 to
  // 2^300 (about 1e-90 to 1e90): the same faces of the same input vertices,
  // in both modes, with the error bound scaled too, and the output's points
  // are the input's own. The computations take fourth powers of lengths:
  // without a scaling of their own, meshes of about 1e80 came back as they
  // were, and the error-driven mode stopped at three times the count asked
  // for on a mesh of 2^60 (1e18).
  const Surface_mesh m = read_data_mesh<Surface_mesh>("triceratops.off");
  const double d = diagonal(m);
  auto run = [&](int k, int mode) {
    Surface_mesh s = m;
    for(SM_vertex v : vertices(s))
      s.point(v) = Point_3(std::ldexp(s.point(v).x(), k), std::ldexp(s.point(v).y(), k), std::ldexp(s.point(v).z(), k));
    std::vector<Point_3> points;
    std::vector<SM_vertex> vertices_of_input;
    std::vector<std::array<std::size_t, 3>> triangles;
    auto np = params::anchors(std::back_inserter(points))
                .anchor_vertices(std::back_inserter(vertices_of_input))
                .triangles(std::back_inserter(triangles));
    const bool valid = mode == 0   ? GSS::approximate_triangle_mesh(s, np.gauss_sphere_level(2))
                       : mode == 1 ? GSS::approximate_triangle_mesh(s, np.target_number_of_vertices(300))
                                   : GSS::approximate_triangle_mesh(s, np.max_error(std::ldexp(0.005 * d, k)));
    REQUIRE(valid);
    std::size_t moved = 0;
    for(std::size_t i = 0; i < points.size(); ++i)
      moved += !(points[i] == s.point(vertices_of_input[i]));
    CHECK(moved == 0);
    std::set<std::array<std::size_t, 3>> faces;
    for(const auto& t : triangles) {
      std::array<std::size_t, 3> f{{vertices_of_input[t[0]].idx(), vertices_of_input[t[1]].idx(),
                                    vertices_of_input[t[2]].idx()}};
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
      faces.insert(f);
    }
    return faces;
  };
  for(int mode : {0, 1, 2}) {
    const auto unit = run(0, mode);
    if(mode == 1)
      CHECK(unit.size() == 596);  // 300 vertices, genus 0
    for(int k : {-300, -100, -20, 20, 60, 100, 300}) {
      INFO("mode " << mode << ", scaled by 2^" << k);
      CHECK(run(k, mode) == unit);
    }
  }
}

TEST_CASE("The error-driven mode: a target below the skeleton, an error bound, bad values",
          "[approximation][error_driven]")
{
  const Surface_mesh input = read_data_mesh<Surface_mesh>("fandisk.off");
  // The skeleton of level 0 alone has more than 4 vertices. With the level
  // given, it is kept: the smallest valid result is given, and said to miss
  // the target.
  const std::set<std::size_t> skeleton = skeleton_anchors(input, 4, 0);
  const Run few = approximate_with(input, params::target_number_of_vertices(4).gauss_sphere_level(0));
  INFO("skeleton of level 0: " << skeleton.size() << " vertices, output " << few.output.anchors.size());
  CHECK_FALSE(few.target_reached);
  CHECK_FALSE(few.skeleton_released);
  std::set<std::size_t> present;
  for(SM_vertex v : few.output.anchor_vertices)
    present.insert(v.idx());
  CHECK(std::includes(present.begin(), present.end(), skeleton.begin(), skeleton.end()));
  check_output(input, few.output, false);
  // Without it, the skeleton is released and the collapses go below it.
  const std::size_t below = skeleton_anchors(input, 4).size() / 2;
  const Run released = approximate_with(input, params::target_number_of_vertices(below));
  CHECK(released.skeleton_released);
  CHECK(released.target_reached);
  CHECK(released.output.anchors.size() == below);
  check_output(input, released.output, false);
  // Below what the surface allows: the collapses to 4 vertices crossed the
  // surface and their repair kept 44, where a target of 5 gives 5. The
  // passes toward larger targets give the fewest they found: no more than
  // the smallest target reached, and still said to miss the target.
  const Run five = approximate_with(input, params::target_number_of_vertices(5));
  REQUIRE(five.target_reached);
  for(std::size_t t : {1, 4}) {
    const Run tiny = approximate_with(input, params::target_number_of_vertices(t));
    INFO("target " << t << ": " << tiny.output.anchors.size() << " vertices, " << five.output.anchors.size()
                   << " for a target of 5");
    CHECK_FALSE(tiny.target_reached);
    CHECK(tiny.output.anchors.size() <= five.output.anchors.size());
    check_output(input, tiny.output, false, false);
  }
  // elephant-with-holes to 350 kept 364 (its holes' boundaries hold about
  // 350 vertices, and the repair more), where a pass to 175 ends at 350:
  // the count nearest to the target, which is then reached.
  {
    const Surface_mesh holes = read_data_mesh<Surface_mesh>("elephant-with-holes.off");
    const Run r = approximate_with(holes, params::target_number_of_vertices(350));
    INFO("elephant-with-holes to 350: " << r.output.anchors.size() << " vertices");
    CHECK(r.output.anchors.size() <= 350);
    CHECK(r.output.anchors.size() >= 340);
    CHECK(r.target_reached);
    check_output(holes, r.output, PMP::does_self_intersect(holes));
  }
  // The error bound alone: a tighter one keeps more vertices.
  const double d = diagonal(input);
  const Run loose = approximate_with(input, params::max_error(0.01 * d));
  const Run tight = approximate_with(input, params::max_error(0.001 * d));
  INFO("vertices at 1 % and 0.1 % of the diagonal: " << loose.output.anchors.size() << ", "
                                                      << tight.output.anchors.size());
  CHECK(loose.target_reached);
  CHECK(tight.target_reached);
  CHECK(loose.output.anchors.size() < tight.output.anchors.size());
  check_output(input, tight.output, false);
  CHECK_FALSE(loose.skeleton_released);  // the bound held collapses
  // A bound that refuses no collapse: the skeleton alone would hold the
  // vertices (65 at its creases, 74 with the whole level-2 skeleton given),
  // so it is released and the collapses go below it; with the level given,
  // it stays.
  const Run unbounded = approximate_with(input, params::max_error(1e9 * d));
  const Run level_kept = approximate_with(input, params::max_error(1e9 * d).gauss_sphere_level(2));
  const Run paper = approximate_with(input, params::gauss_sphere_level(2));
  INFO("max_error 1e9 * diagonal: " << unbounded.output.anchors.size() << " vertices, with level 2 given "
                                    << level_kept.output.anchors.size() << ", paper mode at level 2 "
                                    << paper.output.anchors.size());
  CHECK(unbounded.skeleton_released);
  CHECK(unbounded.target_reached);
  CHECK_FALSE(level_kept.skeleton_released);
  CHECK(unbounded.output.anchors.size() < paper.output.anchors.size());
  CHECK(unbounded.output.anchors.size() < level_kept.output.anchors.size());
  check_output(input, unbounded.output, false);
  CHECK_THROWS_AS(GSS::approximate_triangle_mesh(input, params::target_number_of_vertices(0)), std::invalid_argument);
  CHECK_THROWS_AS(GSS::approximate_triangle_mesh(input, params::max_error(-1.0)), std::invalid_argument);
}
