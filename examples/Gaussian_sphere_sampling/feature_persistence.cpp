// Persistence of feature edges and vertices over random orientations of the
// Gauss sphere (paper, Section 5, Figure 5).
// Usage: feature_persistence [mesh [level [orientations]]]   (default: triceratops.off 3 100)
// Exit codes: 0 success, 1 bad arguments, 2 unreadable or unsuitable mesh.

#include <CGAL/Gaussian_sphere_sampling.h>

#include "read_example_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <array>
#include <iostream>
#include <stdexcept>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::edge_descriptor edge_descriptor;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
namespace GSS = CGAL::Gaussian_sphere_sampling;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string(GSS_DATA_DIR) + "/triceratops.off";
  std::size_t level = 3, orientations = 100;
  try {
    for(int i = 2; i < argc; ++i)  // (std::stoul takes "-1" for the largest number)
      if(argv[i][0] == '-')
        throw std::invalid_argument(argv[i]);
    if(argc > 2) level = std::stoul(argv[2]);
    if(argc > 3) orientations = std::stoul(argv[3]);
  } catch(const std::exception&) {
    std::cerr << "error: level and orientations must be non-negative integers\n";
    return 1;
  }
  if(level > GSS::Gauss_sphere<K>::max_level || orientations == 0) {
    std::cerr << "error: need level <= " << GSS::Gauss_sphere<K>::max_level << " and orientations > 0\n";
    return 1;
  }

  Polyhedron mesh;
  if(!read_example_mesh(path, mesh))
    return 2;

  // Polyhedron_3 has no internal storage for these values: dynamic property maps.
  auto edge_persistence = get(CGAL::dynamic_edge_property_t<double>(), mesh);
  auto vertex_persistence = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  GSS::compute_feature_persistence(mesh, edge_persistence, vertex_persistence,
                                   CGAL::parameters::gauss_sphere_level(level).number_of_iterations(orientations));

  // A histogram of edge persistence in tenths, and the persistent edges: those
  // that are features in at least 90% of the orientations.
  std::array<std::size_t, 11> histogram{};
  std::size_t persistent = 0;
  for(edge_descriptor e : edges(mesh)) {
    const double p = get(edge_persistence, e);
    ++histogram[std::size_t(p * 10)];
    persistent += (p >= 0.9);
  }
  std::size_t persistent_vertices = 0;
  for(vertex_descriptor v : vertices(mesh))
    persistent_vertices += (get(vertex_persistence, v) >= 0.9);

  std::cout << "mesh: " << path << " (" << num_vertices(mesh) << " vertices, " << num_edges(mesh) << " edges)\n"
            << "level " << level << ", " << orientations << " orientations\n"
            << "edge persistence histogram (tenths):";
  for(std::size_t h : histogram)
    std::cout << ' ' << h;
  std::cout << "\npersistent edges: " << persistent << "\npersistent vertices: " << persistent_vertices << "\n";
  return 0;
}
