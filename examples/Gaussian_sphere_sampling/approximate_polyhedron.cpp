// Surface approximation of a Polyhedron_3, written into an output mesh of
// another type (a Surface_mesh) with approximate_triangle_mesh_into().
// Usage: approximate_polyhedron [mesh [level [output.off]]]   (default: triceratops.off 2)
// Exit codes: 0 success, 1 bad arguments, 2 unreadable or unsuitable mesh,
// 3 output not written.

#include <CGAL/Gaussian_sphere_sampling.h>

#include "read_example_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <iostream>
#include <stdexcept>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
namespace GSS = CGAL::Gaussian_sphere_sampling;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string(GSS_DATA_DIR) + "/triceratops.off";
  std::size_t level = 2;
  try {
    for(int i = 2; i < argc; ++i)  // (std::stoul takes "-1" for the largest number)
      if(argv[i][0] == '-')
        throw std::invalid_argument(argv[i]);
    if(argc > 2) level = std::stoul(argv[2]);
  } catch(const std::exception&) {
    std::cerr << "error: the level must be a non-negative integer\n";
    return 1;
  }
  if(level > GSS::Gauss_sphere<K>::max_level) {
    std::cerr << "error: level " << level << " exceeds " << GSS::Gauss_sphere<K>::max_level << "\n";
    return 1;
  }
  Polyhedron poly;
  if(!read_example_mesh(path, poly))
    return 2;
  Surface_mesh out;
  bool valid = false;
  try {
    valid = GSS::approximate_triangle_mesh_into(poly, out, CGAL::parameters::gauss_sphere_level(level));
  } catch(const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  std::cout << "Polyhedron_3 " << path << ": " << num_vertices(poly) << " vertices -> Surface_mesh: "
            << num_vertices(out) << " vertices, " << num_faces(out) << " faces, "
            << (valid ? "2-manifold and oriented" : "NOT a valid 2-manifold") << "\n";
  if(argc > 3 && !CGAL::IO::write_polygon_mesh(argv[3], out, CGAL::parameters::stream_precision(17))) {
    std::cerr << "error: cannot write " << argv[3] << "\n";
    return 3;
  }
  return valid ? 0 : 2;
}
