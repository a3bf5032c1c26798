// Compiles only if the installed package registers its named parameters and,
// for CGAL::Parallel_tag, brings TBB.
#include <CGAL/Gaussian_sphere_sampling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

int main()
{
  CGAL::Surface_mesh<K::Point_3> mesh;
  CGAL::make_tetrahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(0, 1, 0), K::Point_3(0, 0, 1), mesh);
  auto is_feature = mesh.add_property_map<CGAL::Surface_mesh<K::Point_3>::Edge_index, bool>("e:f", false).first;
  const std::size_t n = CGAL::Gaussian_sphere_sampling::detect_feature_edges<CGAL::Parallel_tag>(
    mesh, is_feature, CGAL::parameters::random_seed(1).gauss_sphere_level(1));
  std::cout << "tetrahedron feature edges: " << n << "\n";
  return n == 6 ? 0 : 1;  // every edge of a tetrahedron folds by more than epsilon(1) = 60 degrees
}
