// Tests of the stages of the approximation (paper, Section 6), each alone.

#include "test_meshes.h"

#include <CGAL/Gaussian_sphere_sampling/internal/partition_faces.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <set>

using namespace gss_test;

namespace {

struct Classified
{
  GSS::internal::Mesh_arrays<Surface_mesh, K> arrays;
  std::vector<std::size_t> pierced, degree, partition;
  std::vector<char> feature;
  std::size_t partitions;
};

Classified classify(const Surface_mesh& m, std::size_t level, unsigned seed)
{
  Classified c;
  c.arrays = GSS::internal::mesh_arrays_from_parameters<CGAL::Sequential_tag>(m, params::default_values());
  CGAL::Random rng(seed);
  GSS::internal::classify_faces<CGAL::Sequential_tag>(c.arrays, GSS::Gauss_sphere<K>(level, rng), c.pierced);
  GSS::internal::mark_feature_edges(c.arrays, c.pierced, c.feature, c.degree);
  c.partitions = GSS::internal::partition_faces(c.arrays, c.feature, c.partition);
  return c;
}

} // namespace

TEST_CASE("Partitions: a cube has its 6 sides", "[stages][partition]")
{
  const Surface_mesh cube = to_mesh<Surface_mesh>(subdivided_cube(5));
  for(std::size_t level = 0; level <= 4; ++level) {
    const Classified c = classify(cube, level, unsigned(level));
    CHECK(c.partitions == 6);
    std::set<std::size_t> numbers(c.partition.begin(), c.partition.end());
    CHECK(numbers.size() == 6);
    CHECK(*numbers.rbegin() == 5);  // numbered 0..5
  }
}

TEST_CASE("Partitions: the featureless regions of real meshes", "[stages][partition]")
{
  for(const char* name : {"fandisk.off", "mech-holes-shark.off"}) {
    Surface_mesh m = read_data_mesh<Surface_mesh>(name);
    for(std::size_t level : {1, 2, 3}) {
      INFO(name << " level " << level);
      const Classified c = classify(m, level, 2);
      std::size_t wrong = 0;
      for(std::size_t e = 0; e < c.arrays.edge_table.size(); ++e) {
        const auto& edge = c.arrays.edge_table[e];
        if(edge.face[1] == GSS::internal::npos)
          continue;
        const bool same = c.partition[edge.face[0]] == c.partition[edge.face[1]];
        // A partition is featureless: a non-feature edge joins, an interior
        // feature edge separates two partitions.
        wrong += (same == bool(c.feature[e]));
      }
      CHECK(wrong == 0);
      // Each partition pierces one Gauss triangle, and is connected: as many
      // partitions as connected components of the mesh cut along feature edges.
      std::vector<std::size_t> id_of_partition(c.partitions, GSS::internal::npos);
      for(std::size_t f = 0; f < c.partition.size(); ++f) {
        std::size_t& id = id_of_partition[c.partition[f]];
        if(id == GSS::internal::npos)
          id = c.pierced[f];
        wrong += (id != c.pierced[f]);
      }
      CHECK(wrong == 0);
      auto is_cut = m.add_property_map<SM_edge, bool>("e:cut", false).first;
      for(std::size_t e = 0; e < c.arrays.edges.size(); ++e)
        put(is_cut, c.arrays.edges[e], c.feature[e] != 0);
      auto component = m.add_property_map<SM_face, std::size_t>("f:cc", 0).first;
      const std::size_t components = PMP::connected_components(
        m, component, params::edge_is_constrained_map(is_cut));
      CHECK(components == c.partitions);
      m.remove_property_map(is_cut);
      m.remove_property_map(component);
    }
  }
}
