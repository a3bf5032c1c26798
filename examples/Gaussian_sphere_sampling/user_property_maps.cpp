// Feature detection with property maps supplied by the user: the points come
// from an array of the user's instead of the mesh (here, the mesh stretched
// along z), and the outputs go to dynamic property maps of a Polyhedron_3,
// which has no internal storage for them.
// Usage: user_property_maps [mesh [level]]   (default: fandisk.off 3)
// Exit codes: 0 success, 1 bad arguments, 2 unreadable or unsuitable mesh.

#include <CGAL/Gaussian_sphere_sampling.h>

#include "read_example_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Polyhedron>::edge_descriptor edge_descriptor;
typedef boost::graph_traits<Polyhedron>::face_descriptor face_descriptor;
namespace GSS = CGAL::Gaussian_sphere_sampling;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string(GSS_DATA_DIR) + "/fandisk.off";
  std::size_t level = 3;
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
  Polyhedron mesh;
  if(!read_example_mesh(path, mesh))
    return 2;

  // The user's points: the mesh stretched by 3 along z, in a std::map keyed
  // by vertex, exposed as a vertex point map.
  std::map<vertex_descriptor, K::Point_3> stretched;
  for(vertex_descriptor v : vertices(mesh)) {
    const K::Point_3& p = v->point();
    stretched[v] = K::Point_3(p.x(), p.y(), 3 * p.z());
  }
  auto point_map = boost::make_assoc_property_map(stretched);

  auto is_feature = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  auto gauss_triangle = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  auto degree = get(CGAL::dynamic_vertex_property_t<std::size_t>(), mesh);
  std::size_t own = 0, n = 0;
  try {
    own = GSS::detect_feature_edges(mesh, is_feature, CGAL::parameters::gauss_sphere_level(level));
    n = GSS::detect_feature_edges(
      mesh, is_feature,
      CGAL::parameters::vertex_point_map(point_map).gauss_sphere_level(level)
        .face_gauss_triangle_map(gauss_triangle).vertex_feature_degree_map(degree));
  } catch(const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }

  std::set<std::size_t> pierced;
  for(face_descriptor f : faces(mesh))
    pierced.insert(get(gauss_triangle, f));
  std::size_t feature_vertices = 0;
  for(vertex_descriptor v : vertices(mesh))
    feature_vertices += get(degree, v) > 2;
  std::cout << path << " at level " << level << ": " << own << " feature edges with the mesh's points, " << n
            << " with the points stretched along z\n"
            << "stretched: " << feature_vertices << " feature vertices, " << pierced.size()
            << " Gauss triangles pierced\n";
  return 0;
}
