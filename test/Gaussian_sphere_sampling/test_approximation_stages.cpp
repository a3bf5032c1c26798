// Tests of the stages of the approximation (paper, Section 6), each alone.

#include "test_meshes.h"

#include <CGAL/Gaussian_sphere_sampling/internal/classify_working_mesh.h>
#include <CGAL/Gaussian_sphere_sampling/internal/complete_by_quadrics.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Input_surface.h>
#include <CGAL/Gaussian_sphere_sampling/internal/partition_faces.h>
#include <CGAL/Gaussian_sphere_sampling/internal/repair_self_intersections.h>
#include <CGAL/Gaussian_sphere_sampling/internal/select_skeleton.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Random.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>

using namespace gss_test;

namespace {

// The working mesh of m classified against a sphere, with its partitions.
struct Classified
{
  GSS::internal::Working_mesh<Point_3> mesh;
  std::vector<SM_vertex> input;
  std::vector<GSS::internal::Index> partition;
  std::size_t partitions;
  GSS::internal::Large_array<std::size_t> pierced;
};

Classified classify(const Surface_mesh& m, std::size_t level, unsigned seed)
{
  Classified c;
  GSS::internal::make_working_mesh(m, get(CGAL::vertex_point, m), c.mesh, c.input);
  CGAL::Random rng(seed);
  const GSS::Gauss_sphere<K> sphere(level, rng);
  GSS::internal::classify_working_mesh<CGAL::Sequential_tag>(c.mesh, sphere);
  GSS::internal::pierced_triangles<CGAL::Sequential_tag>(c.mesh, sphere, c.pierced);
  c.partitions = GSS::internal::partition_faces(c.mesh, c.partition);
  return c;
}

} // namespace

TEST_CASE("Large arrays: values as a std::vector's, large blocks on huge-page boundaries", "[stages][memory]")
{
  using GSS::internal::Large_array;
  // Below and above the 2 MiB from which the blocks are the huge pages'.
  for(const std::size_t n : {std::size_t(1000), std::size_t(3) << 20}) {
    Large_array<std::uint32_t> a(n, 7);
    REQUIRE(a.size() == n);
    CHECK(std::count(a.begin(), a.end(), 7u) == std::ptrdiff_t(n));
    a.resize(2 * n, 9);  // a reallocation keeps the values
    CHECK(std::count(a.begin(), a.end(), 7u) == std::ptrdiff_t(n));
    CHECK(a[2 * n - 1] == 9u);
    const Large_array<std::uint32_t> b = a;
    CHECK(b == a);
    // (On Linux; elsewhere the standard allocator's blocks.)
    using Allocator = GSS::internal::Large_array_allocator<std::uint32_t>;
    if(Allocator::in_huge_pages && 2 * n * sizeof(std::uint32_t) >= Allocator::huge_page)
      CHECK(reinterpret_cast<std::uintptr_t>(a.data()) % Allocator::huge_page == 0);
#if defined(__linux__)
    CHECK(Allocator::in_huge_pages);
#endif
  }
}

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
      const auto& w = c.mesh;
      std::size_t wrong = 0;
      for(GSS::internal::Index k = 0; k < w.corner_vertex.size(); ++k) {
        if(w.opposite[k] == GSS::internal::nil)
          continue;
        const bool same = c.partition[k / 3] == c.partition[w.opposite[k] / 3];
        // A partition is featureless: a non-feature edge joins, an interior
        // feature edge separates two partitions.
        wrong += (same == bool(w.feature[k]));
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
      // corner 3 f + k is the k-th halfedge of the f-th face from halfedge(f)
      auto is_cut = m.add_property_map<SM_edge, bool>("e:cut", false).first;
      std::size_t f = 0;
      for(SM_face face : faces(m)) {
        std::size_t k = 0;
        for(auto h : halfedges_around_face(halfedge(face, m), m))
          if(w.feature[3 * f + k++])
            put(is_cut, edge(h, m), true);
        ++f;
      }
      auto component = m.add_property_map<SM_face, std::size_t>("f:cc", 0).first;
      const std::size_t components = PMP::connected_components(
        m, component, params::edge_is_constrained_map(is_cut));
      CHECK(components == c.partitions);
      // the count alone, as the iterations take it without the numbering
      CHECK(GSS::internal::number_of_partitions(w) == c.partitions);
      m.remove_property_map(is_cut);
      m.remove_property_map(component);
    }
  }
}

// ---------------------------------------------------------------------------
// The cleanup of Figure 7, the feature vertices and the contraction, on a flat
// 8 x 8 grid whose feature edges are set by hand.

#include <CGAL/Gaussian_sphere_sampling/internal/clean_feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/contract_partitions.h>
#include <CGAL/Gaussian_sphere_sampling/internal/flood_anchors.h>
#include <CGAL/Gaussian_sphere_sampling/internal/select_anchors.h>

namespace {

typedef GSS::internal::Working_mesh<Point_3> Working;
typedef GSS::internal::Feature_graph<Point_3> Graph;
typedef GSS::internal::Index Index;
const int grid_size = 8;

Index grid_vertex(int i, int j) { return Index(i * (grid_size + 1) + j); }

Working working_grid()
{
  const Surface_mesh mesh = to_mesh<Surface_mesh>(open_grid(grid_size, false));
  Working w;
  std::vector<SM_vertex> input;
  GSS::internal::make_working_mesh(mesh, get(CGAL::vertex_point, mesh), w, input);
  for(Index v = 0; v < input.size(); ++v)
    REQUIRE(input[v].idx() == v);  // vertex numbers are the grid's
  return w;
}

// A grid whose only feature edges are its boundary edges.
struct Grid
{
  Working mesh = working_grid();
  Graph graph{set_border_features(mesh)};

  static Working& set_border_features(Working& w)
  {
    for(Index c = 0; c < w.corner_vertex.size(); ++c)
      w.feature[c] = w.is_border(c);
    return w;
  }

  // A corner of the edge between two grid points.
  Index edge_between(int i0, int j0, int i1, int j1) const
  {
    const Index a = grid_vertex(i0, j0), b = grid_vertex(i1, j1);
    for(Index c = 0; c < mesh.corner_vertex.size(); ++c)
      if((mesh.vertex(c) == a && mesh.target(c) == b) || (mesh.vertex(c) == b && mesh.target(c) == a))
        return c;
    FAIL("no edge between the grid points");
    return GSS::internal::nil;
  }

  // Marks the path through the given grid points (consecutive points adjacent).
  void add_path(const std::vector<std::pair<int, int>>& points)
  {
    for(std::size_t k = 1; k < points.size(); ++k) {
      const Index c = edge_between(points[k - 1].first, points[k - 1].second, points[k].first, points[k].second);
      REQUIRE(!graph.feature(c));
      mesh.feature[c] = 1;
      mesh.feature[mesh.opposite[c]] = 1;
      ++graph.degree[mesh.vertex(c)];
      ++graph.degree[mesh.target(c)];
    }
  }

  std::size_t features() const
  {
    std::size_t n = 0;
    for(Index c = 0; c < mesh.corner_vertex.size(); ++c)
      n += mesh.feature[c] && (mesh.is_border(c) || c < mesh.opposite[c]);
    return n;
  }

  bool on_border(Index v) const { return mesh.is_border_vertex(v); }
};

std::vector<std::pair<int, int>> straight(int i0, int j0, int i1, int j1)
{
  std::vector<std::pair<int, int>> p;
  const int steps = std::abs(i1 - i0) + std::abs(j1 - j0);
  for(int s = 0; s <= steps; ++s)
    p.emplace_back(i0 + (i1 - i0) * s / steps, j0 + (j1 - j0) * s / steps);
  return p;
}

} // namespace

TEST_CASE("Cleanup (c): a dangling path of feature edges goes", "[stages][cleanup]")
{
  Grid g;
  g.add_path(straight(0, 4, 5, 4));  // from the boundary into the interior, ending nowhere
  REQUIRE(g.features() == 32 + 5);
  const auto stats = GSS::internal::clean_feature_graph(g.graph);
  CHECK(stats.dangling_edges == 5);
  CHECK(g.features() == 32);  // the mesh boundary stays
  for(Index v = 0; v < g.mesh.number_of_vertices(); ++v)
    CHECK(g.graph.degree[v] == (g.on_border(v) ? 2u : 0u));
}

TEST_CASE("Cleanup (a): a partition bounded by one feature vertex merges with its neighbour", "[stages][cleanup]")
{
  Grid g;
  g.add_path(straight(0, 4, 3, 4));  // from the boundary to the loop's feature vertex (3,4)
  g.add_path({{3, 4}, {3, 5}, {4, 5}, {5, 5}, {5, 4}, {5, 3}, {4, 3}, {3, 3}, {3, 4}});  // a loop through (3,4)
  REQUIRE(g.graph.degree[grid_vertex(3, 4)] == 3);
  const auto stats = GSS::internal::clean_feature_graph(g.graph);
  CHECK(stats.loop_edges == 8);
  CHECK(stats.dangling_edges == 3);  // then the path to the loop dangles
  CHECK(g.features() == 32);
}

TEST_CASE("Cleanup (a): an island with no feature vertex merges too", "[stages][cleanup]")
{
  Grid g;
  g.add_path({{3, 3}, {3, 4}, {4, 4}, {4, 3}, {3, 3}});
  const auto stats = GSS::internal::clean_feature_graph(g.graph);
  CHECK(stats.loop_edges == 4);
  CHECK(g.features() == 32);
}

TEST_CASE("Cleanup (b) and (d): of two paths between two feature vertices the shorter goes", "[stages][cleanup]")
{
  Grid g;
  g.add_path(straight(0, 4, 2, 4));                                 // boundary to u = (2,4)
  g.add_path(straight(6, 4, 8, 4));                                 // v = (6,4) to boundary
  g.add_path(straight(2, 4, 6, 4));                                 // the short path u-v, length 4
  g.add_path({{2, 4}, {2, 5}, {2, 6}, {3, 6}, {4, 6}, {5, 6}, {6, 6}, {6, 5}, {6, 4}});  // the long one, length 8
  REQUIRE(g.graph.degree[grid_vertex(2, 4)] == 3);
  const auto stats = GSS::internal::clean_feature_graph(g.graph);
  CHECK(stats.digon_edges == 4);
  CHECK_FALSE(g.graph.feature(g.edge_between(3, 4, 4, 4)));
  CHECK(g.graph.feature(g.edge_between(4, 6, 5, 6)));
  // (d): u and v keep two feature edges each, so they are feature vertices no more
  CHECK(g.graph.degree[grid_vertex(2, 4)] == 2);
  CHECK(g.graph.degree[grid_vertex(6, 4)] == 2);
  CHECK(g.features() == 32 + 2 + 2 + 8);
}

TEST_CASE("Feature vertices: a boundary with none gets three, evenly spaced", "[stages][anchors]")
{
  Grid g;
  std::vector<char> anchor;
  CHECK(GSS::internal::select_anchors(g.graph, anchor).promoted == 3);
  std::vector<Point_3> chosen;
  for(Index v = 0; v < g.mesh.number_of_vertices(); ++v)
    if(anchor[v]) {
      CHECK(g.on_border(v));
      chosen.push_back(g.mesh.point[v]);
    }
  REQUIRE(chosen.size() == 3);
  // along a perimeter of 32, a third is 10.7; no two within 8 of each other
  for(int a = 0; a < 3; ++a)
    for(int b = a + 1; b < 3; ++b) {
      const double along = std::abs(chosen[a].x() - chosen[b].x()) + std::abs(chosen[a].y() - chosen[b].y());
      CHECK(along >= 6.0);  // manhattan distance is at most the arc length, and at least half of it here
    }
}

TEST_CASE("Feature vertices: a partition boundary meeting the mesh boundary", "[stages][anchors]")
{
  Grid g;
  g.add_path(straight(0, 4, 8, 4));  // cuts the grid in two
  std::vector<char> anchor;
  CHECK(GSS::internal::select_anchors(g.graph, anchor).promoted == 2);  // one more on each half's boundary
  CHECK(anchor[grid_vertex(0, 4)]);
  CHECK(anchor[grid_vertex(8, 4)]);
  std::size_t count = 0;
  for(char a : anchor)
    count += a;
  CHECK(count == 4);
}

TEST_CASE("Feature vertices: the corners of a flat sheet's boundary are kept", "[stages][anchors]")
{
  Grid g;
  std::vector<char> anchor;
  // epsilon of level 2 (33.6 degrees): the four right-angle corners turn by more
  const auto stats = GSS::internal::select_anchors(g.graph, anchor, 33.557);
  CHECK(stats.boundary_corners == 4);
  CHECK(stats.promoted == 0);
  for(Index v : {grid_vertex(0, 0), grid_vertex(0, 8), grid_vertex(8, 0), grid_vertex(8, 8)})
    CHECK(anchor[v]);
  std::size_t count = 0;
  for(char a : anchor)
    count += a;
  CHECK(count == 4);
}

TEST_CASE("Contraction: a flat square with four corner anchors becomes two triangles", "[stages][triangulation]")
{
  Grid g;
  std::vector<char> anchor(g.mesh.number_of_vertices(), 0);
  for(Index v : {grid_vertex(0, 0), grid_vertex(0, 8), grid_vertex(8, 0), grid_vertex(8, 8)})
    anchor[v] = 1;
  const GSS::internal::Flood flood = GSS::internal::flood_from_anchors(g.graph, anchor);
  CHECK(flood.unreached == 0);
  GSS::internal::Collapse_engine<Point_3> engine(g.mesh);
  const auto stats = GSS::internal::contract_partitions(engine, g.graph, flood, anchor);
  CHECK(stats.kept_for_validity == 0);
  CHECK(stats.collapses == 81 - 4);
  g.mesh.compact();
  CHECK(g.mesh.number_of_vertices() == 4);
  CHECK(g.mesh.number_of_faces() == 2);
  // the boundary became the four wires between the corners, still features
  std::size_t border = 0;
  for(Index c = 0; c < g.mesh.corner_vertex.size(); ++c)
    border += g.mesh.is_border(c) && g.mesh.feature[c];
  CHECK(border == 4);
  std::set<std::size_t> kept(g.mesh.input.begin(), g.mesh.input.end());
  CHECK(kept == std::set<std::size_t>{grid_vertex(0, 0), grid_vertex(0, 8), grid_vertex(8, 0), grid_vertex(8, 8)});
}

namespace {

// The flood of `anchor` by blocks of `block` vertices, and whether it could
// (it leaves the flood to the one heap otherwise).
bool flood_by_blocks(const Graph& g, std::vector<char>& anchor, Index block, GSS::internal::Flood& flood)
{
  namespace F = GSS::internal::flooding;
  std::vector<F::Node> node;
  const std::vector<Index> reachable = F::moves(g, anchor, node);
  const bool done = F::flood_by_blocks(g.mesh, reachable, node, anchor, flood.unreached, block);
  if(done)
    F::order_by_cells(node, flood.order);
  for(Index v = 0; v < g.mesh.number_of_vertices(); ++v) {
    flood.distance.push_back(node[v].distance);
    flood.parent.push_back(node[v].parent);
  }
  return done;
}

// The floods by blocks of each size and by one heap: the same distances to
// the last bit, parents, order and anchors added.
void check_floods_by_blocks(const Graph& g, const std::vector<char>& anchor, std::initializer_list<Index> blocks)
{
  std::vector<char> one_heap_anchor = anchor;
  const Index one_block = Index(2 * g.mesh.number_of_vertices());  // more than the vertices: the one heap
  const GSS::internal::Flood one_heap = GSS::internal::flood_from_anchors(g, one_heap_anchor, one_block);
  REQUIRE(one_heap.order.size() > 0);
  for(Index block : blocks) {
    INFO("blocks of " << block << " vertices");
    std::vector<char> block_anchor = anchor;
    GSS::internal::Flood by_blocks;
    REQUIRE(flood_by_blocks(g, block_anchor, block, by_blocks));
    CHECK(by_blocks.distance == one_heap.distance);
    CHECK(by_blocks.parent == one_heap.parent);
    CHECK(by_blocks.order == one_heap.order);
    CHECK(by_blocks.unreached == one_heap.unreached);
    CHECK(block_anchor == one_heap_anchor);
  }
}

} // namespace

TEST_CASE("Flooding by blocks: the one heap's flood, ties and parts unreached included", "[stages][triangulation]")
{
  SECTION("A flat grid from its corners: equal distances everywhere")
  {
    Grid g;
    std::vector<char> anchor(g.mesh.number_of_vertices(), 0);
    for(Index v : {grid_vertex(0, 0), grid_vertex(0, 8), grid_vertex(8, 0), grid_vertex(8, 8)})
      anchor[v] = 1;
    check_floods_by_blocks(g.graph, anchor, {1, 4, 16, 64});
  }
  SECTION("A grid with no anchor: one part, seeded at its first vertex")
  {
    Grid g;
    const std::vector<char> anchor(g.mesh.number_of_vertices(), 0);
    check_floods_by_blocks(g.graph, anchor, {1, 8, 32});
    std::vector<char> a = anchor;
    CHECK(GSS::internal::flood_from_anchors(g.graph, a, 8).unreached == 1);
    CHECK(a[0] == 1);
  }
  SECTION("Real meshes at levels 1 to 3, their anchors as the iteration chooses them")
  {
    for(const char* name : {"fandisk.off", "triceratops.off"}) {
      const Surface_mesh m = read_data_mesh<Surface_mesh>(name);
      for(std::size_t level = 1; level <= 3; ++level) {
        INFO(name << " at level " << level);
        Classified c = classify(m, level, 7);
        Graph g(c.mesh);
        GSS::internal::clean_feature_graph(g);
        std::vector<char> anchor;
        GSS::internal::select_anchors(g, anchor);
        check_floods_by_blocks(g, anchor, {1, 64, 1024});
      }
    }
  }
  SECTION("Where the parents would need the one heap's history, the one heap floods")
  {
    // A feature cycle with no anchor, inside a grid flooded from its
    // corners: the part that its first vertex floods reaches the vertices
    // around it, reached before at a greater distance.
    Grid loop;
    loop.add_path({{3, 3}, {3, 4}, {3, 5}, {4, 5}, {5, 5}, {5, 4}, {5, 3}, {4, 3}, {3, 3}});
    // Two points that coincide: a move that adds nothing to its distance.
    Grid coincident;
    coincident.mesh.point[grid_vertex(4, 4)] = coincident.mesh.point[grid_vertex(4, 5)];
    for(Grid* g : {&loop, &coincident}) {
      std::vector<char> anchor(g->mesh.number_of_vertices(), 0);
      for(Index v : {grid_vertex(0, 0), grid_vertex(0, 8), grid_vertex(8, 0), grid_vertex(8, 8)})
        anchor[v] = 1;
      std::vector<char> block_anchor = anchor;
      GSS::internal::Flood unused;
      CHECK(!flood_by_blocks(g->graph, block_anchor, 4, unused));
      CHECK(block_anchor == anchor);  // the anchors it added, taken back
      std::vector<char> a = anchor, b = anchor;
      const GSS::internal::Flood by_blocks = GSS::internal::flood_from_anchors(g->graph, a, 4);
      const GSS::internal::Flood one_heap = GSS::internal::flood_from_anchors(g->graph, b, 1024);
      CHECK(by_blocks.distance == one_heap.distance);
      CHECK(by_blocks.parent == one_heap.parent);
      CHECK(by_blocks.order == one_heap.order);
      CHECK(a == b);
    }
  }
}

namespace {

// The contraction of the cleaned mesh w from `anchor`, in blocks or not
// (contract_partitions()), on a copy of w.
template <typename ConcurrencyTag>
Working contracted(const Working& w, const std::vector<char>& anchor, bool in_blocks,
                   GSS::internal::Contraction_statistics& stats)
{
  Working copy = w;
  const Graph g(copy);
  std::vector<char> a = anchor;
  const GSS::internal::Flood flood = GSS::internal::flood_from_anchors(g, a);
  GSS::internal::Collapse_engine<Point_3> engine(copy);
  stats = GSS::internal::contract_partitions<ConcurrencyTag>(engine, g, flood, a, in_blocks ? 1 : 0);
  return copy;
}

} // namespace

TEST_CASE("Collapses: a vertex with more faces around it than the bound stays", "[stages][triangulation]")
{
  // The centre of a flat regular polygon fanned into triangles collapses
  // into a corner of the polygon; with more than the 128 faces of the
  // bound around it, it stays (a collapse renames every corner of the vertex
  // it removes).
  for(const std::size_t n : {std::size_t(100), std::size_t(128), std::size_t(129), std::size_t(200)}) {
    INFO(n << " faces around the centre");
    Soup fan;
    fan.points.emplace_back(0, 0, 0);
    for(std::size_t i = 0; i < n; ++i) {
      const double a = 6.283185307179586 * double(i) / double(n);
      fan.points.emplace_back(std::cos(a), std::sin(a), 0);
    }
    for(std::size_t i = 0; i < n; ++i)
      fan.triangles.push_back({{0, 1 + i, 1 + (i + 1) % n}});
    const Surface_mesh mesh = to_mesh<Surface_mesh>(fan);
    Working w;
    std::vector<SM_vertex> input;
    GSS::internal::make_working_mesh(mesh, get(CGAL::vertex_point, mesh), w, input);
    Index centre = GSS::internal::nil, corner = GSS::internal::nil;
    for(Index v = 0; v < w.number_of_vertices(); ++v) {
      if(w.point[v] == Point_3(0, 0, 0))
        centre = v;
      if(w.point[v] == Point_3(1, 0, 0))
        corner = v;
    }
    REQUIRE(centre != GSS::internal::nil);
    REQUIRE(corner != GSS::internal::nil);
    GSS::internal::Collapse_bounds bounds;
    CHECK(bounds.max_faces_around_removed_vertex == 128);
    GSS::internal::Collapse_engine<Point_3> engine(w, bounds);
    CHECK(engine.try_collapse(centre, corner) == (n <= 128));
    CHECK((w.vertex_corner[centre] == GSS::internal::nil) == (n <= 128));
  }
}

TEST_CASE("Contraction in blocks: the same with both tags, and a valid mesh", "[stages][triangulation]")
{
  // The two blocks of free cells are contracted by two workers at the same
  // time with Parallel_tag; a collapse of one that read or wrote what the
  // other changes would make the result depend on the schedule.
  for(const char* name : {"fandisk.off", "triceratops.off"}) {
    const Surface_mesh m = read_data_mesh<Surface_mesh>(name);
    for(std::size_t level = 1; level <= 3; ++level) {
      INFO(name << " at level " << level);
      Classified c = classify(m, level, 3);
      std::vector<char> anchor;
      {
        Graph g(c.mesh);
        GSS::internal::clean_feature_graph(g);
        GSS::internal::select_anchors(g, anchor);
      }
      GSS::internal::Contraction_statistics whole, sequential, parallel;
      Working a = contracted<CGAL::Sequential_tag>(c.mesh, anchor, false, whole);
      Working b = contracted<CGAL::Sequential_tag>(c.mesh, anchor, true, sequential);
      for(int run = 0; run < 3; ++run) {
        Working p = contracted<CGAL::Parallel_tag>(c.mesh, anchor, true, parallel);
        CHECK(p.corner_vertex == b.corner_vertex);
        CHECK(p.opposite == b.opposite);
        CHECK(p.feature == b.feature);
        CHECK(p.face_removed == b.face_removed);
        CHECK(p.vertex_corner == b.vertex_corner);
        CHECK(parallel.collapses == sequential.collapses);
        CHECK(parallel.kept_for_validity == sequential.kept_for_validity);
      }
      // Cells contracted in another order: about as many collapses, and a
      // valid mesh whose faces each have three vertices.
      CHECK(double(sequential.collapses) >= 0.95 * double(whole.collapses));
      CHECK(double(sequential.collapses) <= 1.05 * double(whole.collapses));
      b.compact();
      REQUIRE(b.number_of_faces() > 0);
      for(Index k = 0; k < b.corner_vertex.size(); ++k) {
        const Index o = b.opposite[k];
        CHECK(b.vertex(k) != b.target(k));
        if(o != GSS::internal::nil) {
          CHECK(b.opposite[o] == k);
          CHECK(b.vertex(o) == b.target(k));
        }
      }
      CHECK(!GSS::internal::has_pinched_vertex(b));
    }
  }
}

namespace {

// A slab [0,10] x [0,10] x [0,t], its top and bottom sheets n x n grids.
GSS::internal::Working_mesh<Point_3> slab(double t, std::vector<SM_vertex>& input, int n = 10)
{
  Surface_mesh m = to_mesh<Surface_mesh>(subdivided_cube(n));
  for(SM_vertex v : vertices(m)) {
    const Point_3 p = m.point(v);
    m.point(v) = Point_3(p.x() * 10 / n, p.y() * 10 / n, p.z() * t / n);
  }
  GSS::internal::Working_mesh<Point_3> w;
  GSS::internal::make_working_mesh(m, get(CGAL::vertex_point, m), w, input);
  return w;
}

} // namespace

TEST_CASE("Input surface: a test whose walk would follow a long band is cut short", "[stages][input_surface]")
{
  // A face across the inside of a closed band (a tube 0.5 tall, 2000
  // vertices around): its centroid is 0.26 from the band at 26.6 degrees,
  // and the walk from its nearest corner, at 0 degrees, follows the band for
  // about 150 vertices.
  const std::size_t m = 2000;
  const Surface_mesh band = to_mesh<Surface_mesh>(ring_band(m, 0.5));
  GSS::internal::Working_mesh<Point_3> w;
  std::vector<SM_vertex> input;
  GSS::internal::make_working_mesh(band, get(CGAL::vertex_point, band), w, input);
  const GSS::internal::Working_mesh<Point_3> reference = GSS::internal::input_reference(w);
  const GSS::internal::Input_surface<Point_3> surface(reference);
  auto vertex_at = [&](double x, double y, double z) {
    for(Index v = 0; v < w.number_of_vertices(); ++v)
      if(CGAL::squared_distance(w.point[v], Point_3(x, y, z)) < 1e-20)
        return v;
    FAIL("no vertex at " << x << ' ' << y << ' ' << z);
    return GSS::internal::nil;
  };
  const Index bottom = vertex_at(1, 0, 0), top = vertex_at(1, 0, 0.5), quarter = vertex_at(0, 1, 0);
  // (bottom, top, quarter) faces the axis, against the band's outward faces
  CHECK(surface.points_against(w, bottom, top, quarter));
  CHECK_FALSE(surface.points_against(w, bottom, quarter, top));
  CHECK_FALSE(surface.points_against(w, bottom, quarter, top, 1000));
  // cut short, both are "may point against"
  CHECK(surface.points_against(w, bottom, top, quarter, 16));
  CHECK(surface.points_against(w, bottom, quarter, top, 16));
}

TEST_CASE("Face grid: the faces near a point, each once", "[stages][input_surface]")
{
  std::vector<SM_vertex> input;
  // The fine cube's grid has more cells than faces meet (it is hollow): the
  // largest searches read the occupied cells instead of the search's box.
  for(const auto& shape : {std::make_pair(10.0, 10), std::make_pair(0.1, 10), std::make_pair(10.0, 30)}) {
    const double t = shape.first;
    const GSS::internal::Working_mesh<Point_3> w = slab(t, input, shape.second);
    const GSS::internal::Face_grid<Point_3> grid(w);
    CGAL::Random rng(7);
    std::size_t facing_checks = 0;  // faces that a facing search passed over
    for(int trial = 0; trial < 200; ++trial) {
      const std::array<double, 3> p{{rng.get_double(-2, 12), rng.get_double(-2, 12), rng.get_double(-2, 12)}};
      const double r = trial < 100 ? rng.get_double(0, 1.5) : rng.get_double(0, 20);
      std::vector<Index> visited;
      grid.for_each_face_near(p, r, [&](Index f) { visited.push_back(f); });
      std::vector<Index> expected;  // the faces whose bounding box is within r of p
      for(Index f = 0; f < w.number_of_faces(); ++f) {
        CGAL::Bbox_3 b;
        for(int k = 0; k < 3; ++k)
          b += w.point[w.corner_vertex[3 * f + k]].bbox();
        double squared = 0;
        for(int k = 0; k < 3; ++k) {
          const double gap = p[k] < b.min(k) ? b.min(k) - p[k] : (p[k] > b.max(k) ? p[k] - b.max(k) : 0);
          squared += gap * gap;
        }
        if(squared <= r * r)
          expected.push_back(f);
      }
      std::sort(visited.begin(), visited.end());
      INFO("t " << t << ", n " << shape.second << ", trial " << trial << ", r " << r);
      CHECK(std::adjacent_find(visited.begin(), visited.end()) == visited.end());  // each once
      CHECK(visited == expected);
      // Facing a direction: among those, each face that points against it
      // (its normal at more than 90 degrees), each once; the faces that
      // point its way may be passed over.
      std::array<double, 3> d{{rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1)}};
      if(trial % 4 == 0)
        d = {{0, 0, trial % 8 == 0 ? 1. : -1.}};  // the slab's sheets: half its faces against, half along
      const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if(!(length > 0))
        continue;
      for(double& x : d)
        x /= length;
      // (and those within 60 degrees of it are passed over: the filter works)
      std::vector<Index> facing_visited, against, along;
      grid.for_each_face_near(p, r, [&](Index f) { facing_visited.push_back(f); }, &d);
      for(Index f : expected) {
        const auto n = CGAL::cross_product(w.point[w.corner_vertex[3 * f + 1]] - w.point[w.corner_vertex[3 * f]],
                                           w.point[w.corner_vertex[3 * f + 2]] - w.point[w.corner_vertex[3 * f]]);
        const double dot = n.x() * d[0] + n.y() * d[1] + n.z() * d[2];
        if(dot < 0)
          against.push_back(f);
        if(dot > 0.5 * std::sqrt(n.squared_length()))
          along.push_back(f);
      }
      std::sort(facing_visited.begin(), facing_visited.end());
      CHECK(std::adjacent_find(facing_visited.begin(), facing_visited.end()) == facing_visited.end());
      CHECK(std::includes(expected.begin(), expected.end(), facing_visited.begin(), facing_visited.end()));
      CHECK(std::includes(facing_visited.begin(), facing_visited.end(), against.begin(), against.end()));
      std::vector<Index> along_visited;
      std::set_intersection(along.begin(), along.end(), facing_visited.begin(), facing_visited.end(),
                            std::back_inserter(along_visited));
      CHECK(along_visited.empty());
      facing_checks += along.size();
    }
    CHECK(facing_checks > 0);
  }
}

TEST_CASE("Input surface: a face across a thin part points against the other sheet", "[stages][input_surface]")
{
  // A triangle with one corner on the slab's top sheet and two on its
  // bottom: its centroid is a third of the thickness above the bottom sheet,
  // whose normal points down, and the top corner is the corner nearest to
  // it, from which a walk on the input reaches only top faces.
  const double t = 0.1;
  std::vector<SM_vertex> input;
  const GSS::internal::Working_mesh<Point_3> w = slab(t, input);
  auto vertex_at = [&](double x, double y, double z) {
    for(Index v = 0; v < w.number_of_vertices(); ++v)
      if(w.point[v] == Point_3(x, y, z))
        return v;
    FAIL("no vertex at " << x << ' ' << y << ' ' << z);
    return GSS::internal::nil;
  };
  const Index top = vertex_at(5, 5, t), left = vertex_at(2, 8, 0), right = vertex_at(8, 8, 0);
  const GSS::internal::Working_mesh<Point_3> reference = GSS::internal::input_reference(w);
  const GSS::internal::Input_surface<Point_3> surface(reference);
  // (top, right, left) faces up, against the bottom sheet below its centroid
  CHECK(surface.points_against(w, top, right, left));
  CHECK_FALSE(surface.points_against(w, top, left, right));
  // a face lying on the top sheet, and the same face reversed
  CHECK_FALSE(surface.points_against(w, vertex_at(4, 4, t), vertex_at(6, 4, t), vertex_at(6, 6, t)));
  CHECK(surface.points_against(w, vertex_at(4, 4, t), vertex_at(6, 6, t), vertex_at(6, 4, t)));
}

TEST_CASE("Overlapping boxes: each pair that meets once, slivers and touching boxes too", "[stages][self_intersection]")
{
  CGAL::Random rng(11);
  // Coordinates on a coarse lattice, so that many boxes touch exactly: 0 to
  // `range` in quarters (get_int's upper bound is excluded).
  auto coordinate = [&](double range) { return 0.25 * double(rng.get_int(0, int(4 * range) + 1)); };
  auto random_box = [&](double size) {
    const double x = coordinate(20), y = coordinate(20), z = coordinate(20);
    return CGAL::Bbox_3(x, y, z, x + coordinate(size), y + coordinate(size), z + coordinate(size));
  };
  for(int trial = 0; trial < 4; ++trial) {
    std::vector<GSS::internal::Numbered_box> few;
    std::vector<CGAL::Bbox_3> many;
    const int few_count = trial == 3 ? 1 : 300;
    for(int i = 0; i < few_count; ++i)
      few.push_back({random_box(i % 100 == 0 ? 15 : 1), GSS::internal::Index(i)});
    for(int j = 0; j < 3000; ++j)  // every 50th a sliver across the others
      many.push_back(j % 50 == 0 ? random_box(12) : random_box(trial == 2 ? 0 : 1.5));
    std::vector<char> none(many.size(), 0);
    for(std::size_t j = 0; j < many.size(); j += 7)
      none[j] = 1;  // boxes that box_of() says are not there
    std::vector<std::pair<GSS::internal::Index, GSS::internal::Index>> found, expected;
    GSS::internal::for_each_overlapping_pair(
      few, many.size(),
      [&](std::size_t j, CGAL::Bbox_3& b) {
        b = many[j];
        return !none[j];
      },
      [&](const GSS::internal::Numbered_box& x, GSS::internal::Index j) { found.emplace_back(x.id, j); });
    for(const GSS::internal::Numbered_box& x : few)
      for(std::size_t j = 0; j < many.size(); ++j)
        if(!none[j] && CGAL::do_overlap(x.box, many[j]))
          expected.emplace_back(x.id, GSS::internal::Index(j));
    std::sort(found.begin(), found.end());
    std::sort(expected.begin(), expected.end());
    INFO("trial " << trial);
    CHECK(expected.size() > std::size_t(trial == 3 ? 0 : 100));
    CHECK(std::adjacent_find(found.begin(), found.end()) == found.end());  // each once
    CHECK(found == expected);
  }
}

TEST_CASE("Self-intersection test: the pairs with a changed face that PMP finds", "[stages][self_intersection]")
{
  // triceratops with some vertices thrown about, so that faces cross their
  // neighbours and faces farther away; the faces around three in four thrown
  // vertices and every 50th face count as changed, and some faces as removed.
  const Surface_mesh triceratops = read_data_mesh<Surface_mesh>("triceratops.off");
  GSS::internal::Working_mesh<Point_3> w;
  std::vector<SM_vertex> input;
  GSS::internal::make_working_mesh(triceratops, get(CGAL::vertex_point, triceratops), w, input);
  CGAL::Random rng(5);
  const CGAL::Bbox_3 box = CGAL::bbox_3(w.point.begin(), w.point.end());
  const double reach = 0.02 * (box.xmax() - box.xmin());
  std::vector<char> changed(w.number_of_faces(), 0);
  for(GSS::internal::Index f = 0; f < w.number_of_faces(); f += 50)
    changed[f] = 1;
  for(int i = 0; i < 60; ++i) {
    const GSS::internal::Index v = GSS::internal::Index(rng.get_int(0, int(w.number_of_vertices())));
    w.point[v] = w.point[v] + Vector_3(rng.get_double(-reach, reach), rng.get_double(-reach, reach),
                                       rng.get_double(-reach, reach));
    if(i % 4 != 0)  // the others' crossings are the input's, as far as the test knows
      w.for_each_corner_around(v, [&](GSS::internal::Index c) { changed[GSS::internal::face_of(c)] = 1; });
  }
  // At most one removed face at each vertex, so that the live faces are a
  // polygon mesh (polygon_soup_to_polygon_mesh()'s precondition below).
  std::vector<char> lost_a_face(w.number_of_vertices(), 0);
  for(GSS::internal::Index f = 3; f < w.number_of_faces(); f += 97) {
    const GSS::internal::Index* c = &w.corner_vertex[3 * f];
    if(lost_a_face[c[0]] || lost_a_face[c[1]] || lost_a_face[c[2]])
      continue;
    w.face_removed[f] = 1;
    lost_a_face[c[0]] = lost_a_face[c[1]] = lost_a_face[c[2]] = 1;
  }

  // The live faces as a soup (face i of the soup is live face live[i]),
  // whose intersecting pairs PMP gives.
  Soup soup;
  soup.points.assign(w.point.begin(), w.point.end());
  std::vector<GSS::internal::Index> live;
  for(GSS::internal::Index f = 0; f < w.number_of_faces(); ++f)
    if(!w.face_removed[f]) {
      live.push_back(f);
      const GSS::internal::Index* c = &w.corner_vertex[3 * f];
      soup.triangles.push_back({{c[0], c[1], c[2]}});
    }
  const Surface_mesh thrown = to_mesh<Surface_mesh>(soup);
  REQUIRE(num_faces(thrown) == live.size());
  std::vector<std::pair<SM_face, SM_face>> pairs;
  PMP::self_intersections(thrown, std::back_inserter(pairs));
  typedef std::array<GSS::internal::Index, 6> Pair;  // the corners of the changed face, then those of the other
  auto corners = [&](GSS::internal::Index f, GSS::internal::Index g) {
    const GSS::internal::Index *a = &w.corner_vertex[3 * f], *b = &w.corner_vertex[3 * g];
    return Pair{{a[0], a[1], a[2], b[0], b[1], b[2]}};
  };
  std::vector<Pair> expected;
  for(const auto& p : pairs) {
    GSS::internal::Index f = live[std::size_t(p.first)], g = live[std::size_t(p.second)];
    if(!changed[f] || (changed[g] && g < f))
      std::swap(f, g);  // the changed one first; of two changed ones, the lower
    if(changed[f])
      expected.push_back(corners(f, g));
  }
  const std::vector<GSS::internal::Index> result =
    GSS::internal::vertices_of_new_intersections<CGAL::Sequential_tag>(w, [&](GSS::internal::Index f) { return changed[f] != 0; });
  REQUIRE(result.size() % 6 == 0);
  std::vector<Pair> found;
  for(std::size_t i = 0; i < result.size(); i += 6)
    found.push_back(Pair{{result[i], result[i + 1], result[i + 2], result[i + 3], result[i + 4], result[i + 5]}});
  std::sort(found.begin(), found.end());
  std::sort(expected.begin(), expected.end());
  INFO(pairs.size() << " pairs, " << expected.size() << " with a changed face");
  CHECK(expected.size() >= 20);
  CHECK(pairs.size() > expected.size());  // pairs of unchanged faces are left out
  CHECK(found == expected);

  // A redone round tests only some faces (fresh: two in three changed faces,
  // every 7th unchanged one): the pairs with a changed face and a fresh one.
  auto fresh = [&](GSS::internal::Index f) { return (changed[f] && f % 3 != 0) || (!changed[f] && f % 7 == 0); };
  std::set<std::pair<GSS::internal::Index, GSS::internal::Index>> expected_fresh, found_fresh;
  for(const auto& p : pairs) {
    const GSS::internal::Index f = live[std::size_t(p.first)], g = live[std::size_t(p.second)];
    if((changed[f] || changed[g]) && (fresh(f) || fresh(g)))
      expected_fresh.emplace((std::min)(f, g), (std::max)(f, g));
  }
  const std::vector<GSS::internal::Index> faces = GSS::internal::new_intersections<CGAL::Sequential_tag>(
    w, [&](GSS::internal::Index f) { return changed[f] != 0; }, fresh);
  REQUIRE(faces.size() % 2 == 0);
  for(std::size_t i = 0; i < faces.size(); i += 2)
    CHECK(found_fresh.emplace((std::min)(faces[i], faces[i + 1]), (std::max)(faces[i], faces[i + 1])).second);
  INFO(expected_fresh.size() << " pairs with a changed face and a fresh one");
  CHECK(expected_fresh.size() >= 10);
  CHECK(expected_fresh.size() < expected.size());
  CHECK(found_fresh == expected_fresh);

  // With Parallel_tag, ranges of 2048 faces are scanned on the threads (three
  // ranges here): the same pairs in the same order.
  CHECK(GSS::internal::vertices_of_new_intersections<CGAL::Parallel_tag>(
          w, [&](GSS::internal::Index f) { return changed[f] != 0; }) == result);
  CHECK(GSS::internal::new_intersections<CGAL::Parallel_tag>(
          w, [&](GSS::internal::Index f) { return changed[f] != 0; }, fresh) == faces);
}

TEST_CASE("Repair rounds: a redone contraction tests only the faces it made anew", "[stages][self_intersection]")
{
  Grid g;
  const GSS::internal::Working_mesh<Point_3> before = g.mesh;
  // Round 1: two collapses; one of the faces they made is found in a defect.
  GSS::internal::Tested_faces<Point_3> tested;
  std::vector<std::array<Index, 3>> corners(g.mesh.number_of_faces());
  std::vector<char> changed(g.mesh.number_of_faces(), 0), removed(g.mesh.number_of_faces(), 0);
  Index defective = GSS::internal::nil;
  {
    GSS::internal::Collapse_engine<Point_3> engine(g.mesh);
    REQUIRE(engine.try_collapse(grid_vertex(2, 2), grid_vertex(2, 3)));
    REQUIRE(engine.try_collapse(grid_vertex(6, 6), grid_vertex(6, 5)));
    for(Index f = 0; f < g.mesh.number_of_faces(); ++f) {
      CHECK(tested.fresh(engine, f) == engine.changed(f));  // nothing recorded yet
      corners[f] = {{g.mesh.corner_vertex[3 * f], g.mesh.corner_vertex[3 * f + 1], g.mesh.corner_vertex[3 * f + 2]}};
      changed[f] = engine.changed(f);
      removed[f] = g.mesh.face_removed[f];
      const Index* c = &g.mesh.corner_vertex[3 * f];
      const bool at_first = c[0] == grid_vertex(2, 3) || c[1] == grid_vertex(2, 3) || c[2] == grid_vertex(2, 3);
      if(changed[f] && !g.mesh.face_removed[f] && at_first && defective == GSS::internal::nil)
        defective = f;  // a face of the first collapse
    }
    REQUIRE(defective != GSS::internal::nil);
    tested.record(engine, {defective});
    for(Index f = 0; f < g.mesh.number_of_faces(); ++f)
      CHECK(tested.fresh(engine, f) == (g.mesh.face_removed[f] || f == defective));
  }
  // Round 2, from the mesh as it was: only the second collapse, and another.
  g.mesh = before;
  GSS::internal::Collapse_engine<Point_3> engine(g.mesh);
  REQUIRE(engine.try_collapse(grid_vertex(6, 6), grid_vertex(6, 5)));
  REQUIRE(engine.try_collapse(grid_vertex(4, 2), grid_vertex(4, 3)));
  // A face is as before if it was there, in no defect, changed by the
  // collapses as before or not, with the same corners; the two faces that
  // the first collapse removed are back, but were never tested.
  std::size_t fresh = 0, same = 0;
  for(Index f = 0; f < g.mesh.number_of_faces(); ++f) {
    const bool as_before = !g.mesh.face_removed[f] && !removed[f] && f != defective &&
                           changed[f] == char(engine.changed(f)) &&
                           corners[f] == std::array<Index, 3>{{g.mesh.corner_vertex[3 * f], g.mesh.corner_vertex[3 * f + 1],
                                                               g.mesh.corner_vertex[3 * f + 2]}};
    CHECK(tested.fresh(engine, f) == !as_before);
    fresh += engine.changed(f) && !as_before;
    same += engine.changed(f) && as_before;
  }
  CHECK(same >= 4);   // the faces of the collapse at (6, 6), made again
  CHECK(fresh >= 4);  // those of the collapse at (4, 2), and those that (2, 2) no longer changes
}

// fandisk as the error-driven mode collapses it: its working mesh, input
// points, vertex quadrics and an engine with the mode's 45-degree bound.
struct Fandisk_collapses
{
  GSS::internal::Working_mesh<Point_3> w;
  std::vector<Point_3> points;
  GSS::internal::Large_array<GSS::internal::Quadric> cells;
  GSS::internal::Collapse_engine<Point_3> engine;

  static GSS::internal::Working_mesh<Point_3> read()
  {
    const Surface_mesh fandisk = read_data_mesh<Surface_mesh>("fandisk.off");
    GSS::internal::Working_mesh<Point_3> w;
    std::vector<SM_vertex> input;
    GSS::internal::make_working_mesh(fandisk, get(CGAL::vertex_point, fandisk), w, input);
    return w;
  }
  static GSS::internal::Collapse_bounds bounds()
  {
    GSS::internal::Collapse_bounds b;
    b.max_reference_deviation_degrees = 45;
    return b;
  }
  Fandisk_collapses() : w(read()), points(w.point.begin(), w.point.end()), cells(GSS::internal::vertex_quadrics(w)), engine(w, bounds()) {}
};

TEST_CASE("Quadrics: gathered into another vertex's frame, they measure the same distances", "[stages][error_driven]")
{
  // Three vertices far from the origin (where float coordinates would keep
  // about a thousandth of a unit), each with planes through it; a's quadric
  // gathered into b's frame, then b's into c's, as collapses a -> b -> c do.
  using GSS::internal::Quadric;
  using GSS::internal::Quadric_form;
  using GSS::internal::Vec3;
  const std::array<Vec3, 3> origin{{{{1000.25, -2000.5, 3000.125}}, {{1000.75, -2000.25, 3000.5}}, {{1001.5, -1999.75, 3000.25}}}};
  struct Plane
  {
    Vec3 n;
    double weight;
  };
  std::array<std::vector<Plane>, 3> planes;
  std::array<Quadric, 3> q;
  CGAL::Random rng(7);
  for(int i = 0; i < 3; ++i)
    for(int k = 0; k < 4; ++k) {
      Vec3 n{{rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1)}};
      const double l = std::sqrt(GSS::internal::dot3(n, n));
      n = {{n[0] / l, n[1] / l, n[2] / l}};
      const double weight = rng.get_double(0.5, 2);
      planes[i].push_back({n, weight});
      q[i].add_plane_through_origin(n[0], n[1], n[2], weight);
      q[i].area += float(weight);
    }
  // The sum over the planes gathered, measured directly in double precision.
  auto direct = [&](int last, const Vec3& x) {
    double e = 0;
    for(int i = 0; i <= last; ++i)
      for(const Plane& p : planes[i]) {
        const double d = GSS::internal::dot3(p.n, GSS::internal::sub3(x, origin[i]));
        e += p.weight * d * d;
      }
    return e;
  };
  Quadric_form(q[0], origin[0]).add_to(q[1], origin[1]);
  Quadric_form(q[1], origin[1]).add_to(q[2], origin[2]);
  double area = 0;
  for(const auto& p : planes)
    for(const Plane& x : p)
      area += x.weight;
  CHECK(q[2].area == Approx(area).epsilon(1e-6));
  for(int trial = 0; trial < 20; ++trial) {
    const Vec3 x{{origin[2][0] + rng.get_double(-2, 2), origin[2][1] + rng.get_double(-2, 2),
                  origin[2][2] + rng.get_double(-2, 2)}};
    const double expected = direct(2, x);
    INFO("at " << x[0] << " " << x[1] << " " << x[2]);
    CHECK(Quadric_form(q[2], origin[2])(x) == Approx(expected).epsilon(1e-5));
    // b's own quadric, a's gathered, in b's frame
    CHECK(Quadric_form(q[1], origin[1])(x) == Approx(direct(1, x)).epsilon(1e-5));
  }
  // at its own vertex, a quadric of planes through it alone measures zero
  CHECK(Quadric_form(q[0], origin[0])(origin[0]) == 0);
}

TEST_CASE_METHOD(Fandisk_collapses, "Quadric collapses: each vertex moves to its cell's vertex of least error", "[stages][error_driven]")
{
  GSS::internal::Completion_settings settings;
  settings.target_vertices = 200;
  const std::vector<char> locked(w.number_of_vertices(), 0);
  const auto stats = GSS::internal::collapse_by_quadrics(engine, cells, locked, settings);
  REQUIRE(stats.vertices == 200);
  const std::size_t faces_before = w.number_of_faces() - std::count(w.face_removed.begin(), w.face_removed.end(), 1);
  std::vector<Index> live;
  std::vector<double> cost;
  for(Index v = 0; v < w.number_of_vertices(); ++v)
    if(w.vertex_corner[v] != GSS::internal::nil) {
      live.push_back(v);
      cost.push_back(GSS::internal::quadric_cost(cells[v], w, v, w.point[v]));
    }
  const std::size_t moved = GSS::internal::move_to_best_cell_vertices(engine, cells, [](Index) { return true; });
  INFO(moved << " of 200 vertices moved");
  CHECK(moved > 0);
  CHECK(moved < 200);
  const auto& into = engine.collapsed_into();
  std::size_t seen_moves = 0;
  for(std::size_t k = 0; k < live.size(); ++k) {
    const Index u = live[k];
    if(w.vertex_corner[u] != GSS::internal::nil)
      continue;  // stayed
    // moved to a vertex of its cell, which is live now, at a lower error
    const Index to = into[u];
    REQUIRE(to != GSS::internal::nil);
    CHECK(w.vertex_corner[to] != GSS::internal::nil);
    CHECK(GSS::internal::quadric_cost(cells[u], w, u, w.point[to]) < cost[k]);
    ++seen_moves;
  }
  CHECK(seen_moves == moved);
  // every removed vertex still leads to a live one, without a cycle
  for(Index v = 0; v < w.number_of_vertices(); ++v) {
    Index r = v;
    std::size_t steps = 0;
    while(into[r] != GSS::internal::nil && steps <= w.number_of_vertices()) {
      r = into[r];
      ++steps;
    }
    CHECK(w.vertex_corner[r] != GSS::internal::nil);
  }
  // the same surface's connectivity, on input vertices with their points
  w.compact();
  CHECK(w.number_of_vertices() == 200);
  CHECK(w.number_of_faces() == faces_before);
  CHECK(GSS::internal::has_consistent_faces(w));
  for(Index v = 0; v < w.number_of_vertices(); ++v)
    CHECK(w.point[v] == points[w.input[v]]);
}

TEST_CASE_METHOD(Fandisk_collapses, "Quadric collapses: the coarse passes keep the locked vertices and the bounds", "[stages][error_driven]")
{
  // The passes run on large meshes only (pass_min_vertices); here from
  // fandisk's 6475 vertices down to 4 times the target, then the heap.
  GSS::internal::Completion_settings settings;
  settings.target_vertices = 300;
  settings.pass_factor = 4;
  settings.pass_min_vertices = 0;
  std::vector<char> locked(w.number_of_vertices(), 0);
  for(Index v = 0; v < w.number_of_vertices(); v += 97)
    locked[v] = GSS::internal::in_skeleton;
  const auto stats = GSS::internal::collapse_by_quadrics(engine, cells, locked, settings);
  INFO(stats.passes << " passes, " << stats.pass_collapses << " of " << stats.collapses << " collapses");
  CHECK(stats.passes >= 2);
  // the passes stop at 4 times the target at the latest (sooner when the
  // best targets left are refused), the heap goes on to it
  CHECK(stats.pass_collapses > w.number_of_vertices() / 2);
  CHECK(stats.pass_collapses <= w.number_of_vertices() - 4 * 300);
  CHECK(stats.collapses == w.number_of_vertices() - 300);
  REQUIRE(stats.vertices == 300);
  for(Index v = 0; v < w.number_of_vertices(); ++v)
    if(locked[v])
      CHECK(w.vertex_corner[v] != GSS::internal::nil);
  // no face turned beyond the bound from the input face it descends from
  const double cosine = std::cos(45 * CGAL_PI / 180);
  for(Index f = 0; f < w.number_of_faces(); ++f) {
    if(w.face_removed[f])
      continue;
    std::array<double, 3> n;
    REQUIRE(GSS::internal::unit_face_normal(w, f, n));
    const auto& r = w.reference_normal[f];
    if(r[0] != 0 || r[1] != 0 || r[2] != 0)  // a degenerate input face has none
      CHECK(n[0] * r[0] + n[1] * r[1] + n[2] * r[2] >= cosine - 1e-6);
  }
  w.compact();
  CHECK(w.number_of_vertices() == 300);
  CHECK(GSS::internal::has_consistent_faces(w));
  for(Index v = 0; v < w.number_of_vertices(); ++v)
    CHECK(w.point[v] == points[w.input[v]]);
}

TEST_CASE("Skeleton: only the vertices at a crease of the input stay locked", "[stages][error_driven]")
{
  // Checked against CGAL's own face normals, on a CAD mesh with creases of
  // 90 degrees and more and on an organic one whose creases are few.
  for(const char* name : {"fandisk.off", "bunny00.off", "mech-holes-shark.off"}) {
    const Surface_mesh m = read_data_mesh<Surface_mesh>(name);
    GSS::internal::Working_mesh<Point_3> w;
    std::vector<SM_vertex> input;
    GSS::internal::make_working_mesh(m, get(CGAL::vertex_point, m), w, input);
    std::vector<char> locked(w.number_of_vertices(), 1);
    const std::size_t kept = GSS::internal::keep_crease_vertices(w, locked, 60);
    std::size_t expected = 0;
    for(std::size_t v = 0; v < locked.size(); ++v) {
      const SM_vertex sv = input[v];
      bool crease = m.is_border(sv);
      std::vector<K::Vector_3> normals;
      for(auto f : CGAL::faces_around_target(m.halfedge(sv), m))
        if(f != Surface_mesh::null_face()) {
          const K::Vector_3 n = PMP::compute_face_normal(f, m);
          if(n == CGAL::NULL_VECTOR)
            continue;  // a degenerate face has no normal, and the rule leaves it out
          for(const K::Vector_3& o : normals)
            crease = crease || n * o < std::cos(60 * CGAL_PI / 180);
          normals.push_back(n);
        }
      INFO(name << " vertex " << sv.idx());
      CHECK(bool(locked[v]) == crease);
      expected += crease ? 1 : 0;
    }
    INFO(name << ": " << kept << " of " << locked.size() << " at a crease");
    CHECK(kept == expected);
    // fandisk's creases are its features (689 vertices), mech-holes-shark's
    // too (317); bunny00 is closed and has no fold over 36 degrees: its
    // error-driven mode has no skeleton (select_skeleton() then runs no
    // iteration).
    if(std::string(name) == "bunny00.off")
      CHECK(kept == 0);
    else
      CHECK(kept > 300);
  }
}

TEST_CASE("Working mesh: the Morton numbering keeps the mesh and brings neighbours near in memory", "[stages][working_mesh]")
{
  typedef GSS::internal::Index Index;
  const Surface_mesh bunny = read_data_mesh<Surface_mesh>("bunny00.off");
  GSS::internal::Working_mesh<Point_3> before, w;
  std::vector<SM_vertex> input_before, input;
  GSS::internal::make_working_mesh(bunny, get(CGAL::vertex_point, bunny), before, input_before);
  GSS::internal::make_working_mesh(bunny, get(CGAL::vertex_point, bunny), w, input);
  // Feature marks on some corners, by their input vertices: the marks, zero
  // as the mesh is read, follow their corners when there are some.
  auto marked = [](SM_vertex a, SM_vertex b) { return (std::size_t(a) + 3 * std::size_t(b)) % 5 == 0; };
  std::size_t marks = 0;
  for(Index c = 0; c < w.corner_vertex.size(); ++c) {
    w.feature[c] = marked(input[w.vertex(c)], input[w.target(c)]);
    marks += w.feature[c];
  }
  REQUIRE(marks > 0);
  GSS::internal::sort_spatially(w, input);
  std::size_t marks_after = 0, misplaced = 0;
  for(Index c = 0; c < w.corner_vertex.size(); ++c) {
    marks_after += w.feature[c];
    misplaced += w.feature[c] != char(marked(input[w.vertex(c)], input[w.target(c)]));
  }
  CHECK(marks_after == marks);
  CHECK(misplaced == 0);
  REQUIRE(w.number_of_vertices() == before.number_of_vertices());
  REQUIRE(w.number_of_faces() == before.number_of_faces());
  CHECK(GSS::internal::has_consistent_faces(w));
  // Each vertex is an input vertex once, with its point, and is its own input number.
  std::set<SM_vertex> seen;
  for(Index v = 0; v < w.number_of_vertices(); ++v) {
    CHECK(w.input[v] == v);
    CHECK(w.point[v] == bunny.point(input[v]));
    CHECK(w.corner_vertex[w.vertex_corner[v]] == v);
    seen.insert(input[v]);
  }
  CHECK(seen.size() == num_vertices(bunny));
  // The same faces on the same input vertices, the same turn, the same
  // reference normals; twins joined as before.
  typedef std::array<SM_vertex, 3> Face;
  auto key = [](Face f) {
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    return f;
  };
  std::map<Face, std::array<float, 3>> faces_before;
  for(Index f = 0; f < before.number_of_faces(); ++f)
    faces_before[key({{input_before[before.corner_vertex[3 * f]], input_before[before.corner_vertex[3 * f + 1]],
                       input_before[before.corner_vertex[3 * f + 2]]}})] = before.reference_normal[f];
  for(Index f = 0; f < w.number_of_faces(); ++f) {
    const auto found = faces_before.find(
      key({{input[w.corner_vertex[3 * f]], input[w.corner_vertex[3 * f + 1]], input[w.corner_vertex[3 * f + 2]]}}));
    REQUIRE(found != faces_before.end());
    CHECK(found->second == w.reference_normal[f]);
  }
  for(Index c = 0; c < w.corner_vertex.size(); ++c)
    if(w.opposite[c] != GSS::internal::nil)
      CHECK((w.opposite[w.opposite[c]] == c && w.vertex(w.opposite[c]) == w.target(c)));
  CHECK(w.input_fold_cosine == before.input_fold_cosine);
  // Why it is done: the numbers of the two ends of an edge are closer.
  auto median_gap = [](const GSS::internal::Working_mesh<Point_3>& m) {
    std::vector<Index> gaps;
    for(Index c = 0; c < m.corner_vertex.size(); ++c) {
      const Index a = m.vertex(c), b = m.target(c);
      gaps.push_back(a > b ? a - b : b - a);
    }
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    return gaps[gaps.size() / 2];
  };
  INFO("median gap between the ends of an edge: " << median_gap(before) << " before, " << median_gap(w) << " after");
  CHECK(median_gap(w) < median_gap(before));
  CHECK(median_gap(w) < 64);  // 5 on bunny00, whose scan order gives 8687
}
