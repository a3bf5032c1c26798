// Surface approximation of a Surface_mesh (the paper's Algorithm 1).
// Usage: approximate_surface_mesh [mesh [level [seed [output.off]]]]
//        (default: fandisk.off 2 0, no output file)
// Exit codes: 0 success, 1 bad arguments, 2 unreadable or unsuitable mesh,
// 3 output not written.

#include <CGAL/Gaussian_sphere_sampling.h>

#include "read_example_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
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

  std::vector<K::Point_3> anchors;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> iteration_vertices;
  const auto start = std::chrono::steady_clock::now();
  const bool valid = GSS::approximate_triangle_mesh(
    mesh, CGAL::parameters::gauss_sphere_level(level).random_seed(seed)
            .anchors(std::back_inserter(anchors)).triangles(std::back_inserter(triangles))
            .visitor([&](const GSS::Approximation_iteration& it) {
              iteration_vertices.push_back(it.vertices);
            }));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::cout << "input: " << path << ", " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n"
            << "Gauss sphere: level " << level << ", epsilon " << GSS::Gauss_sphere<K>::epsilon(level)
            << " degrees, seed " << seed << "\n"
            << "iterations: " << iteration_vertices.size() << " (vertices:";
  for(std::size_t n : iteration_vertices)
    std::cout << ' ' << n;
  std::cout << ")\noutput: " << anchors.size() << " vertices, " << triangles.size() << " faces, "
            << (valid ? "2-manifold and oriented" : "NOT a valid 2-manifold") << "\n"
            << "time: " << seconds << " s\n";

  if(argc > 4) {
    Mesh out;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(anchors, triangles, out);
    if(!CGAL::IO::write_polygon_mesh(argv[4], out, CGAL::parameters::stream_precision(17))) {
      std::cerr << "error: cannot write " << argv[4] << "\n";
      return 3;
    }
  }
  return valid ? 0 : 2;
}
