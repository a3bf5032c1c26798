// Tests of gsa's distances (gsa_measures.h): the symmetric Hausdorff distance
// of its own branch and bound against CGAL's bounded-error one on real meshes,
// against exact values, and on the flat meshes where CGAL's takes minutes.

#include "test_meshes.h"

#include "gsa_measures.h"

#include <CGAL/Polygon_mesh_processing/distance.h>

#include <cmath>
#include <string>

using namespace gss_test;

namespace {

Surface_mesh approximated(const Surface_mesh& mesh, bool error_driven)
{
  Surface_mesh out;
  const bool valid = error_driven
                       ? GSS::approximate_triangle_mesh_into(mesh, out, params::target_number_of_vertices(300))
                       : GSS::approximate_triangle_mesh_into(mesh, out, params::gauss_sphere_level(2));
  REQUIRE(valid);
  return out;
}

} // namespace

TEST_CASE("gsa's Hausdorff distance is CGAL's bounded-error one within their bounds", "[gsa_measures]")
{
  for(const std::string name : {"fandisk.off", "triceratops.off", "bunny00.off", "cheese.off"})
    for(const bool error_driven : {false, true}) {
      INFO(name << (error_driven ? ", to 300 vertices" : ", level 2"));
      const Surface_mesh mesh = read_data_mesh<Surface_mesh>(name);
      const Surface_mesh out = approximated(mesh, error_driven);
      const double diagonal = gsa::diagonal(mesh);
      const gsa::Distances d = gsa::distances(mesh, out);
      const double cgal = 100 / diagonal *
        PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(mesh, out, 1e-4 * diagonal);
      INFO("ours " << d.hausdorff_percent << " %, CGAL's " << cgal << " %");
      CHECK(d.precision_percent <= 0.01);
      // each is within 1e-4 of the diagonal of the true distance
      CHECK(std::abs(d.hausdorff_percent - cgal) <= 0.02);
      CHECK(d.hausdorff_percent > 0.1);
      CHECK(d.mean_percent > 0);
      CHECK(d.mean_percent < d.hausdorff_percent);
    }
}

TEST_CASE("gsa's Hausdorff distance between a cube and the cube moved is the move", "[gsa_measures]")
{
  // [0,1]^3 and [t,1+t] x [0,1]^2: the points of the side x = 0 are t from
  // the moved cube, no point is farther, both ways.
  const double t = 0.1;
  Surface_mesh cube = to_mesh<Surface_mesh>(subdivided_cube(8));
  for(auto v : vertices(cube))
    cube.point(v) = Point_3(cube.point(v).x() / 8, cube.point(v).y() / 8, cube.point(v).z() / 8);
  Surface_mesh moved = cube;
  for(auto v : vertices(moved))
    moved.point(v) = moved.point(v) + Vector_3(t, 0, 0);
  const gsa::Distances d = gsa::distances(cube, moved);
  const double exact = 100 * t / std::sqrt(3.0);
  INFO("measured " << d.hausdorff_percent << " %, exact " << exact << " %");
  CHECK(d.hausdorff_percent <= exact * (1 + 1e-12));
  CHECK(d.hausdorff_percent + d.precision_percent >= exact * (1 - 1e-12));
  CHECK(d.precision_percent <= 0.01);
}

TEST_CASE("gsa measures a flat output over a flat input as zero", "[gsa_measures]")
{
  // A flat 100 x 100 grid to 300 vertices: CGAL's bounded-error Hausdorff
  // distance took 47 s and 1.7 GB on it (its output's pieces are split down
  // to 1e-4 of the diagonal along every edge of the grid), and so did a
  // subdivided cube against its 8 corners.
  for(const bool cube : {false, true}) {
    INFO((cube ? "subdivided cube" : "flat grid"));
    const Surface_mesh mesh = to_mesh<Surface_mesh>(cube ? subdivided_cube(50) : open_grid(100, false));
    const Surface_mesh out = approximated(mesh, !cube);
    CHECK(num_vertices(out) < num_vertices(mesh) / 10);
    const gsa::Distances d = gsa::distances(mesh, out);
    CHECK(d.hausdorff_percent == 0);
    CHECK(d.mean_percent == 0);
    CHECK(d.precision_percent <= 0.01);
    if(cube)
      continue;
    // The pieces are cut along the grid's edges, around its vertices too:
    // halving them where their corners are nearest faces that share only a
    // vertex split 9.5 pieces a face of the grid towards the output and 21.6
    // the other way (1.1 and 10.4 with the cuts).
    const double error = 1e-4 * gsa::diagonal(mesh);
    const gsa::Surface_distance to_grid(mesh), to_out(out);
    gsa::One_sided_hausdorff from_mesh(mesh, to_out, 0), from_out(out, to_grid, 0);
    const auto x = from_mesh(error, std::size_t(-1)), y = from_out(error, std::size_t(-1));
    REQUIRE(x);
    REQUIRE(y);
    CHECK(x->upper <= error);
    CHECK(y->upper <= error);
    INFO("splits: grid to output " << from_mesh.splits() << ", output to grid " << from_out.splits());
    CHECK(from_mesh.splits() <= 2 * num_faces(mesh));
    CHECK(from_out.splits() <= 15 * num_faces(mesh));
  }
}

TEST_CASE("gsa refuses to measure a face too thin for double precision, and measures one just thick enough",
          "[gsa_measures]")
{
  // One triangle of width 1 and height h: twice its area, squared, is h^2,
  // no normal double below about 1.5e-154 (the measures crashed, an exact
  // comparison of a point not finite).
  auto sliver = [](double h) {
    Surface_mesh m;
    const auto a = m.add_vertex(Point_3(0, 0, 0)), b = m.add_vertex(Point_3(1, 0, 0)),
               c = m.add_vertex(Point_3(0.5, h, 0));
    m.add_face(a, b, c);
    return m;
  };
  const Surface_mesh thin = sliver(1e-200), thick = sliver(1e-100);
  CHECK_THROWS_AS(gsa::distances(thin, thin), gsa::Input_error);
  CHECK_THROWS_AS(gsa::distances(thick, thin), gsa::Input_error);
  const gsa::Distances d = gsa::distances(thick, thick);
  CHECK(d.hausdorff_percent == 0);
  // a face whose corners are collinear is measured as the segments it is
  Surface_mesh flat;
  const auto a = flat.add_vertex(Point_3(0, 0, 0)), b = flat.add_vertex(Point_3(1, 0, 0)),
             c = flat.add_vertex(Point_3(2, 0, 0));
  flat.add_face(a, b, c);
  CHECK_NOTHROW(gsa::distances(flat, flat));
}
