// Feature detection against one random orientation of the Gauss sphere.
// Usage: detect_features [mesh [level [seed [output.ply]]]]   (default: fandisk.off 2 0)
// With output.ply, writes the mesh with each face coloured by the Gauss
// triangle its normal pierces, as in the paper's Figure 3.
// Exit codes: 0 success, 1 bad arguments, 2 unreadable or unsuitable mesh,
// 3 output not written.

#include <CGAL/Gaussian_sphere_sampling.h>

#include "read_example_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/IO/Color.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;
namespace GSS = CGAL::Gaussian_sphere_sampling;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string(GSS_DATA_DIR) + "/fandisk.off";
  std::size_t level = 2;
  unsigned int seed = 0;
  try {
    for(int i = 2; i < argc; ++i)  // (std::stoul takes "-1" for the largest number)
      if(argv[i][0] == '-')
        throw std::invalid_argument(argv[i]);
    if(argc > 2) level = std::stoul(argv[2]);
    if(argc > 3) seed = unsigned(std::stoul(argv[3]));
  } catch(const std::exception&) {
    std::cerr << "error: level and seed must be non-negative integers\n";
    return 1;
  }
  if(level > GSS::Gauss_sphere<K>::max_level) {
    std::cerr << "error: level " << level << " exceeds " << GSS::Gauss_sphere<K>::max_level << "\n";
    return 1;
  }

  Mesh mesh;
  if(!read_example_mesh(path, mesh))
    return 2;

  auto is_feature = mesh.add_property_map<edge_descriptor, bool>("e:is_feature", false).first;
  auto degree = mesh.add_property_map<vertex_descriptor, std::size_t>("v:feature_degree", 0).first;
  auto gauss_triangle = mesh.add_property_map<face_descriptor, std::size_t>("f:gauss_triangle", 0).first;

  const auto start = std::chrono::steady_clock::now();
  const std::size_t feature_edges = GSS::detect_feature_edges(
    mesh, is_feature,
    CGAL::parameters::gauss_sphere_level(level).random_seed(seed)
      .vertex_feature_degree_map(degree).face_gauss_triangle_map(gauss_triangle));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::size_t feature_vertices = 0;
  for(vertex_descriptor v : vertices(mesh))
    feature_vertices += (get(degree, v) > 2);

  std::cout << "mesh: " << path << "\n"
            << "vertices: " << num_vertices(mesh) << ", faces: " << num_faces(mesh) << ", edges: " << num_edges(mesh) << "\n"
            << "Gauss sphere: level " << level << ", " << GSS::Gauss_sphere<K>(level).number_of_triangles()
            << " triangles, epsilon " << GSS::Gauss_sphere<K>::epsilon(level) << " degrees, seed " << seed << "\n"
            << "feature edges: " << feature_edges << "\n"
            << "feature vertices: " << feature_vertices << "\n"
            << "time: " << seconds * 1000 << " ms\n";

  if(argc > 4) {
    // A colour per Gauss triangle, spread over the hues by a golden-ratio walk.
    auto color = mesh.add_property_map<face_descriptor, CGAL::IO::Color>("f:color").first;
    for(face_descriptor f : faces(mesh)) {
      const std::size_t t = get(gauss_triangle, f);
      const double h = (t * 0.618033988749895 - std::floor(t * 0.618033988749895));
      put(color, f, CGAL::IO::Color((unsigned char)(128 + 127 * std::sin(6.2832 * h)),
                                    (unsigned char)(128 + 127 * std::sin(6.2832 * (h + 0.33))),
                                    (unsigned char)(128 + 127 * std::sin(6.2832 * (h + 0.67)))));
    }
    mesh.remove_property_map(is_feature);
    mesh.remove_property_map(degree);
    mesh.remove_property_map(gauss_triangle);
    if(!CGAL::IO::write_polygon_mesh(argv[4], mesh, CGAL::parameters::stream_precision(17))) {
      std::cerr << "error: cannot write " << argv[4] << "\n";
      return 3;
    }
  }
  return 0;
}
