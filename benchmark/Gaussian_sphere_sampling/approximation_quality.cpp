// The measuring instrument of the benchmark report (run by
// benchmark/run_benchmarks.py, which writes benchmark/RESULTS.md): our
// approximation and its peers on one input mesh, measured the same way.
//
// Peers, each driven to our vertex count at a level: CGAL's Variational Shape
// Approximation (VSA; its proxy count searched until its anchors are within 3%
// of our vertex count, or the closest count after --vsa-tries runs), CGAL's
// edge collapse with the Garland-Heckbert and the Lindstrom-Turk policies,
// meshoptimizer's meshopt_simplify() (its target index count searched until
// within 1%) and OpenMesh's decimater with ModQuadric.
//
// Measures: vertices, faces, the algorithm's wall-clock seconds apart from I/O
// and conversions, the symmetric Hausdorff distance and the mean distance (in
// percent of the input's bounding-box diagonal), and the normal deviation: for
// each input face, the angle between its normal and that of the output face
// nearest to its centroid, the face that replaces it; the largest and the
// area-weighted mean over the input. For ours also the iterations, the
// seconds of the first iteration and the seconds per stage.
//
// Shape and validity of every output: the largest fold (the angle between the
// normals of two adjacent faces; the input's own largest fold is measured
// too), the folds sharper than 150 degrees and than anything in the input,
// the inverted faces (normal against that of the input face nearest to the
// face's centroid), whether it is a valid 2-manifold as returned, whether each
// connected component keeps its Euler characteristic and boundary cycles,
// whether it self-intersects (and whether the input does), and how many of
// its vertices are not, with bit-identical coordinates, vertices of the input.
//
// Usage:
//   approximation_quality measure --input MESH --csv FILE [--name NAME]
//       [--levels 1,2,3,4]       levels of ours, each with every peer
//       [--ours-levels 0,5,6]    further levels of ours alone (the paper's Figure 9)
//       [--deviations 10,20]     ours by max_normal_deviation, in degrees
//       [--iteration-series 2,3] ours capped at 1, 2, 3, ... iterations (Figure 10)
//       [--seeds 1,2,3,4] [--seed-levels 1,2,3]  ours with other random seeds (Figure 8)
//       [--parallel-levels 3]    ours with CGAL::Parallel_tag (needs TBB)
//       [--methods vsa,gh,lt,meshopt,openmesh] [--vsa-tries N] [--outputs DIR]
//       [--timing-runs N]        each method of the levels, targets and
//                                max-errors studies run N times, in turn with
//                                the others, its time the median (VSA once:
//                                its search is many runs)
//     Only when built with GSS_BENCH_ERROR_DRIVEN (the error-driven mode):
//       [--targets L1,L4,1%,10%] ours by target_number_of_vertices: our count
//                                at a level, or a percentage of the input's vertices
//       [--max-errors 0.3,1]     ours by max_error, in percent of the diagonal
//       [--target-methods gh,meshopt]  the peers of these two studies
//       [--no-flip-levels 1,2]   ours at a level with flip_edges(false)
//   approximation_quality run METHOD --input MESH --output MESH
//       [--level L] [--target VERTICES] [--parameter P]
//     One method on one mesh in a process of its own, for the whole-process
//     time and peak memory: reads, runs, writes, then prints one line of
//     key=value (P: VSA's proxy count, meshoptimizer's target index count).
//   approximation_quality read --input MESH
//     Only reads the mesh and prints the resident memory before and after
//     and the peak (key=value): the memory of the input mesh alone.
//   approximation_quality subdivide --input MESH --steps S --output MESH
//     Loop subdivision (CGAL's Subdivision_method_3), for the large inputs.
//   approximation_quality capabilities
//     Prints error_driven=0|1 tbb=0|1: what this build can measure.
// Exit codes: 0 done, 1 usage (an option of the error-driven mode in a build
// without it included), 2 unreadable input, 3 unwritable output, 4 a failure
// (an assertion) inside a method.

#include "benchmark_machine.h"
#include "meshopt_peer.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/tags.h>

// After the mesh headers: internal/Mesh_arrays.h calls CGAL::faces() and
// CGAL::edges() qualified, which finds only the overloads declared before it.
#include <CGAL/Gaussian_sphere_sampling.h>

// OpenMesh's properties append default-constructed, hence uninitialized,
// vectors, of which GCC warns.
#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <vector>

#ifdef __GLIBC__
#  include <malloc.h>
#endif

namespace GSS = CGAL::Gaussian_sphere_sampling;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace VSA = CGAL::Surface_mesh_approximation;
namespace SMS = CGAL::Surface_mesh_simplification;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef std::array<std::size_t, 3> Triangle;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;

// OpenMesh in double precision, as the other methods.
struct Double_traits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
typedef OpenMesh::TriMesh_ArrayKernelT<Double_traits> Open_mesh;

// The Hausdorff distance takes Parallel_tag only where CGAL allows it: CGAL 5.5
// refuses Parallel_tag at compile time without both TBB and METIS. All
// approximations are timed sequentially, as the peers have no parallel version.
#if defined(CGAL_LINKED_WITH_TBB) && defined(CGAL_METIS_ENABLED)
typedef CGAL::Parallel_tag Distance_concurrency_tag;
#else
typedef CGAL::Sequential_tag Distance_concurrency_tag;
#endif

namespace {

using gss_benchmark::Stopwatch;

enum Exit_code { EXIT_DONE = 0, EXIT_USAGE = 1, EXIT_INPUT = 2, EXIT_OUTPUT = 3, EXIT_ALGORITHM = 4 };

// VSA's anchors within this fraction of our vertex count count as the same size.
const double vertex_count_tolerance = 0.03;

// The mean distance is measured on this many points spread uniformly (by
// area) on each mesh: enough for three significant digits on these meshes,
// and the same count on every mesh so that the means compare.
const std::size_t sample_size = 100000;

// Ours is capped at the library's default number of iterations, except in
// the series of the paper's Figure 10.
const std::size_t ours_iteration_cap = 100;

// The iteration caps of the paper's Figure 10; a series stops at the first
// cap at which the run converged.
const std::size_t iteration_caps[] = {1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 25, 30, 40, 50, 70, 100};

std::vector<Point_3> sample(const Mesh& m)
{
  std::vector<Point_3> points;
  // A fixed seed, so that two runs measure the same points. random_seed
  // only picks the triangles: CGAL 5.5 draws the point inside each triangle
  // from the default generator, which is seeded here too.
  CGAL::get_default_random() = CGAL::Random(1);
  PMP::sample_triangle_mesh(m, std::back_inserter(points),
                            CGAL::parameters::use_random_uniform_sampling(true)
                              .number_of_points_on_faces(sample_size)
                              .do_sample_vertices(false).do_sample_edges(false)
                              .random_seed(1));
  return points;
}

double mean_distance(const std::vector<Point_3>& points, const Tree& tree)
{
  double sum = 0;
  for(const Point_3& p : points)
    sum += std::sqrt(CGAL::to_double(tree.squared_distance(p)));
  return points.empty() ? 0 : sum / double(points.size());
}

// The unit normal of a face, or the null vector for a degenerate one.
Vector_3 unit_normal(const Mesh& m, Mesh::Face_index f)
{
  const Mesh::Halfedge_index h = m.halfedge(f);
  const Vector_3 n = CGAL::cross_product(m.point(m.target(h)) - m.point(m.source(h)),
                                         m.point(m.target(m.next(h))) - m.point(m.source(h)));
  const double length = std::sqrt(n.squared_length());
  return length > 0 ? n / length : Vector_3(0, 0, 0);
}

std::vector<Vector_3> face_normals(const Mesh& m)
{
  std::vector<Vector_3> normals(m.num_faces());
  for(Mesh::Face_index f : faces(m))
    normals[f.idx()] = unit_normal(m, f);
  return normals;
}

Point_3 face_centroid(const Mesh& m, Mesh::Face_index f)
{
  const Mesh::Halfedge_index h = m.halfedge(f);
  return CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
}

// The bits of a point's coordinates: the output vertices that are input
// vertices are those with bit-identical coordinates.
struct Point_bits
{
  std::array<std::uint64_t, 3> bits;
  explicit Point_bits(const Point_3& p)
  {
    const double xyz[3] = {p.x(), p.y(), p.z()};
    std::memcpy(bits.data(), xyz, sizeof(xyz));
  }
  bool operator==(const Point_bits& other) const { return bits == other.bits; }
};

struct Point_bits_hash
{
  std::size_t operator()(const Point_bits& p) const
  {
    std::uint64_t h = 0;
    for(std::uint64_t b : p.bits)
      h = (h ^ b) * 0x100000001b3ull;
    return std::size_t(h ^ (h >> 29));
  }
};

// A connected component's Euler characteristic and number of boundary
// cycles; a mesh's topology is the sorted list of those of its components.
typedef std::vector<std::pair<long, long>> Topology;

// What is measured once per input mesh and reused for every output.
struct Input
{
  std::string name;
  Mesh mesh;
  double diagonal = 0;
  std::vector<Point_3> samples;
  Tree tree;
  std::vector<Vector_3> normals;  // by face index
  double max_fold = 0;            // degrees
  int self_intersecting = -1;     // whether the input itself does (PMP::does_self_intersect)
  Topology topology;
  std::unordered_set<Point_bits, Point_bits_hash> points;
};

struct Errors
{
  double hausdorff = -1;      // percent of the diagonal; -1: not measured
  double mean_in_out = -1;    // input samples to the output
  double mean_out_in = -1;    // output samples to the input
  double max_angle = -1;      // normal deviation, degrees: the largest,
  double p95_angle = -1;      // the one that 95 % of the input's area does not exceed,
  double mean_angle = -1;     // and the area-weighted mean
  double mean() const { return mean_in_out < 0 ? -1 : 0.5 * (mean_in_out + mean_out_in); }
};

// The normal deviation: each input face against the output face nearest to
// its centroid. Degenerate faces, which have no normal, are left out.
void measure_normal_deviation(const Input& in, const Mesh& out, const Tree& out_tree, Errors& e)
{
  const std::vector<Vector_3> out_normals = face_normals(out);
  double largest = 0, weighted = 0, area = 0;
  std::vector<std::pair<double, double>> angle_area;
  for(Mesh::Face_index f : faces(in.mesh)) {
    const Vector_3& n = in.normals[f.idx()];
    if(n == CGAL::NULL_VECTOR)
      continue;
    const Vector_3& m = out_normals[out_tree.closest_point_and_primitive(face_centroid(in.mesh, f)).second.idx()];
    if(m == CGAL::NULL_VECTOR)
      continue;
    const double angle = std::acos((std::max)(-1.0, (std::min)(1.0, n * m))) * 180.0 / CGAL_PI;
    const double a = CGAL::to_double(PMP::face_area(f, in.mesh));
    largest = (std::max)(largest, angle);
    weighted += a * angle;
    area += a;
    angle_area.emplace_back(angle, a);
  }
  std::sort(angle_area.begin(), angle_area.end());
  double covered = 0;
  e.p95_angle = largest;
  for(const auto& x : angle_area)
    if((covered += x.second) >= 0.95 * area) {
      e.p95_angle = x.first;
      break;
    }
  e.max_angle = largest;
  e.mean_angle = area > 0 ? weighted / area : 0;
}

// The folds of a mesh: at each edge between two faces, the angle between
// their normals, 180 degrees for two faces folded onto each other. Edges at a
// degenerate face, which has no normal, are left out.
struct Folds
{
  double largest = 0;       // degrees
  std::size_t sharper = 0;  // edges with a fold beyond the threshold
};

Folds measure_folds(const Mesh& m, const std::vector<Vector_3>& normals, double threshold)
{
  Folds folds;
  for(Mesh::Edge_index e : edges(m)) {
    if(m.is_border(e))
      continue;
    const Mesh::Halfedge_index h = m.halfedge(e);
    const Vector_3& a = normals[m.face(h).idx()];
    const Vector_3& b = normals[m.face(m.opposite(h)).idx()];
    if(a == CGAL::NULL_VECTOR || b == CGAL::NULL_VECTOR)
      continue;
    const double angle = std::acos((std::max)(-1.0, (std::min)(1.0, a * b))) * 180.0 / CGAL_PI;
    folds.largest = (std::max)(folds.largest, angle);
    if(angle > threshold)
      ++folds.sharper;
  }
  return folds;
}

// A fold of the output counts when it is sharper than this and than every
// fold of the input: a fold the input does not have.
const double fold_threshold_deg = 150;

Topology topology(const Mesh& m)
{
  std::vector<std::size_t> component_of_face(m.num_faces(), 0);
  auto component_map = CGAL::make_property_map(component_of_face);
  const std::size_t faced = PMP::connected_components(m, component_map);
  std::vector<long> chi(faced, 0), cycles(faced, 0);
  for(Mesh::Face_index f : faces(m))
    ++chi[component_of_face[f.idx()]];
  auto component_of_halfedge = [&](Mesh::Halfedge_index h) {
    return component_of_face[(m.is_border(h) ? m.face(m.opposite(h)) : m.face(h)).idx()];
  };
  for(Mesh::Edge_index e : edges(m))
    --chi[component_of_halfedge(m.halfedge(e))];
  std::size_t isolated = 0;
  for(Mesh::Vertex_index v : vertices(m)) {
    if(m.is_isolated(v))
      ++isolated;
    else
      ++chi[component_of_halfedge(m.halfedge(v))];
  }
  std::vector<bool> on_cycle(m.num_halfedges(), false);
  for(Mesh::Halfedge_index h : halfedges(m))
    if(m.is_border(h) && !on_cycle[h.idx()]) {
      ++cycles[component_of_halfedge(h)];
      for(Mesh::Halfedge_index g = h; !on_cycle[g.idx()]; g = m.next(g))
        on_cycle[g.idx()] = true;
    }
  Topology t;
  for(std::size_t c = 0; c < faced; ++c)
    t.emplace_back(chi[c], cycles[c]);
  t.insert(t.end(), isolated, std::make_pair(1L, 0L));  // a lone vertex: a component of its own
  std::sort(t.begin(), t.end());
  return t;
}

// The shape and the validity of an output; -1: not measured.
struct Shape
{
  double max_fold = -1;         // degrees
  long folds = -1;              // edges folded sharper than the input and than fold_threshold_deg
  long inverted = -1;           // faces against the input face nearest to their centroid
  int manifold = -1;            // a valid 2-manifold as the method returned it
  long components = -1, euler = 0, boundary_cycles = 0;
  int topology_kept = -1;       // each component's Euler characteristic and boundary cycles as the input's
  int self_intersecting = -1;
  long foreign_vertices = -1;   // output vertices that are not input vertices
};

void prepare_shape_measures(Input& in)
{
  in.normals = face_normals(in.mesh);
  in.max_fold = measure_folds(in.mesh, in.normals, 180).largest;
  // An output of an input that intersects itself may do so where the input
  // does: the report tells these apart from new self-intersections.
  in.self_intersecting = PMP::does_self_intersect(in.mesh) ? 1 : 0;
  in.topology = topology(in.mesh);
  for(Mesh::Vertex_index v : vertices(in.mesh))
    in.points.insert(Point_bits(in.mesh.point(v)));
}

// as_returned: whether the method's output was a polygon mesh as it came,
// without the orientation or the repair of to_mesh().
Shape measure_shape(const Input& in, const Mesh& out, bool as_returned)
{
  Shape s;
  const std::vector<Vector_3> normals = face_normals(out);
  const Folds folds = measure_folds(out, normals, (std::max)(fold_threshold_deg, in.max_fold));
  s.max_fold = folds.largest;
  s.folds = long(folds.sharper);
  s.inverted = 0;
  for(Mesh::Face_index f : faces(out)) {
    const Vector_3& n = normals[f.idx()];
    if(n == CGAL::NULL_VECTOR)
      continue;
    const Vector_3& m = in.normals[in.tree.closest_point_and_primitive(face_centroid(out, f)).second.idx()];
    if(n * m < 0)
      ++s.inverted;
  }
  bool manifold = as_returned && CGAL::is_valid_polygon_mesh(out);
  for(Mesh::Vertex_index v : vertices(out))
    manifold = manifold && !PMP::is_non_manifold_vertex(v, out);
  s.manifold = manifold ? 1 : 0;
  const Topology t = topology(out);
  s.components = long(t.size());
  for(const auto& c : t) {
    s.euler += c.first;
    s.boundary_cycles += c.second;
  }
  s.topology_kept = t == in.topology ? 1 : 0;
  // CGAL reports a degenerate face as intersecting itself.
  s.self_intersecting = PMP::does_self_intersect(out) ? 1 : 0;
  s.foreign_vertices = 0;
  for(Mesh::Vertex_index v : vertices(out))
    if(!in.points.count(Point_bits(out.point(v))))
      ++s.foreign_vertices;
  return s;
}

Errors measure(const Input& in, const Mesh& out)
{
  Errors e;
  if(is_empty(out) || !CGAL::is_triangle_mesh(out))
    return e;
  const double to_percent = 100 / in.diagonal;
  e.hausdorff = to_percent * PMP::bounded_error_symmetric_Hausdorff_distance<Distance_concurrency_tag>(
                               in.mesh, out, 1e-4 * in.diagonal);
  Tree out_tree(faces(out).first, faces(out).second, out);
  out_tree.accelerate_distance_queries();
  e.mean_in_out = to_percent * mean_distance(in.samples, out_tree);
  e.mean_out_in = to_percent * mean_distance(sample(out), in.tree);
  measure_normal_deviation(in, out, out_tree, e);
  return e;
}

// How an output soup became the mesh that is measured.
enum Soup_status { AS_IS, REORIENTED, REPAIRED, NOT_A_MESH };

const char* to_string(Soup_status s)
{
  return s == AS_IS ? "mesh" : s == REORIENTED ? "reoriented" : s == REPAIRED ? "repaired soup"
                                                                               : "no mesh even after repair";
}

// The polygon mesh of an output soup. A soup that is no polygon mesh as it
// is, nor after orientation, is repaired first (duplicate and degenerate
// triangles removed, non-manifold vertices split by the orientation): the
// distances are then those of the soup's triangles, not of a valid mesh.
Mesh to_mesh(std::vector<Point_3> points, std::vector<Triangle> triangles, Soup_status& status)
{
  Mesh m;
  status = AS_IS;
  if(!PMP::is_polygon_soup_a_polygon_mesh(triangles)) {
    status = REORIENTED;
    const bool oriented = PMP::orient_polygon_soup(points, triangles);
    if(!oriented || !PMP::is_polygon_soup_a_polygon_mesh(triangles)) {
      status = REPAIRED;
      PMP::repair_polygon_soup(points, triangles);
      PMP::orient_polygon_soup(points, triangles);
      if(!PMP::is_polygon_soup_a_polygon_mesh(triangles)) {
        status = NOT_A_MESH;
        return m;  // empty: nothing is measured
      }
    }
  }
  PMP::polygon_soup_to_polygon_mesh(points, triangles, m);
  return m;
}


// One run of one method on the input.
struct Result
{
  std::string method;     // ours, vsa, gh, lt, meshopt, openmesh
  std::string study;      // levels, deviation, iterations, seeds, parallel, target, max_error, no_flip
  std::string setting;    // the level, the deviation, the iteration cap, the target or the bound
  std::size_t level = 0;  // of ours, which the peer is driven to
  std::size_t target = 0; // the vertex count a peer is driven to
  std::size_t vertices = 0, faces = 0, iterations = 0;
  bool converged = false;
  bool valid = true;      // for ours and VSA: what the function returned
  Soup_status status = AS_IS;
  double seconds = 0;      // wall clock of the algorithm alone
  double cpu_seconds = 0;  // its processor time, less disturbed by the other processes of a shared machine
  double seconds_classification = 0, seconds_cleanup = 0, seconds_triangulation = 0;
  double seconds_first_iteration = -1;  // ours: the visitor's seconds of iteration 1
  std::size_t seed = 0;                 // ours: random_seed
  int target_reached = -1;              // ours in the error-driven mode: what the visitor says
  int skeleton_released = -1;           // likewise
  std::size_t timing_runs = 1;  // the runs whose median time `seconds` is
  std::string parameter;  // VSA's proxies, meshoptimizer's target index count
  std::string note;
  Errors errors;
  Shape shape;
  Mesh output;
  bool output_written = true;
};

void set_times(Result& r, const Stopwatch& stopwatch)
{
  const gss_benchmark::Times t = stopwatch.elapsed();
  r.seconds = t.wall;
  r.cpu_seconds = t.cpu;
}

void set_output(Result& r, Mesh m)
{
  r.output = std::move(m);
  r.vertices = num_vertices(r.output);
  r.faces = num_faces(r.output);
}

// What ours is asked for: a level, or max_normal_deviation when degrees > 0,
// or in the error-driven mode a target vertex count or an error bound.
struct Ours_settings
{
  std::size_t level = 0;
  double degrees = 0;
  std::size_t max_iterations = ours_iteration_cap;
  std::size_t seed = 0;
  std::size_t target = 0;  // target_number_of_vertices
  double max_error = 0;    // mesh units
  int flip_edges = -1;     // -1: the library's default
};

// The call alone is timed.
template <typename ConcurrencyTag, typename NamedParameters>
bool call_ours(const Mesh& mesh, const NamedParameters& np, const Ours_settings& s, Result& r)
{
#ifdef GSS_BENCH_ERROR_DRIVEN
  if(s.flip_edges >= 0) {
    const auto flipping = np.flip_edges(s.flip_edges == 1);
    const Stopwatch stopwatch;
    const bool valid = GSS::approximate_triangle_mesh<ConcurrencyTag>(mesh, flipping);
    set_times(r, stopwatch);
    return valid;
  }
#else
  (void)s;
#endif
  const Stopwatch stopwatch;
  const bool valid = GSS::approximate_triangle_mesh<ConcurrencyTag>(mesh, np);
  set_times(r, stopwatch);
  return valid;
}

template <typename ConcurrencyTag>
Result run_ours(const Mesh& mesh, const Ours_settings& s)
{
  Result r;
  r.method = "ours";
  r.level = s.level;
  r.seed = s.seed;
  std::vector<Point_3> anchors;
  std::vector<Triangle> triangles;
  std::vector<GSS::Approximation_iteration> iterations;
  auto visitor = [&](const GSS::Approximation_iteration& it) { iterations.push_back(it); };
  auto common = [&](const auto& np) {
    return np.random_seed(unsigned(s.seed)).number_of_iterations(s.max_iterations)
             .anchors(std::back_inserter(anchors)).triangles(std::back_inserter(triangles)).visitor(visitor);
  };
  try {
    if(s.degrees > 0)
      r.valid = call_ours<ConcurrencyTag>(mesh, common(CGAL::parameters::max_normal_deviation(s.degrees)), s, r);
#ifdef GSS_BENCH_ERROR_DRIVEN
    else if(s.target > 0)
      r.valid = call_ours<ConcurrencyTag>(mesh, common(CGAL::parameters::target_number_of_vertices(s.target)), s, r);
    else if(s.max_error > 0)
      r.valid = call_ours<ConcurrencyTag>(mesh, common(CGAL::parameters::max_error(s.max_error)), s, r);
#endif
    else
      r.valid = call_ours<ConcurrencyTag>(mesh, common(CGAL::parameters::gauss_sphere_level(s.level)), s, r);
  } catch(const std::exception& e) {
    r.note = std::string("failed: ") + e.what();
    r.valid = false;
    return r;
  }
  r.iterations = iterations.size();
#ifdef GSS_BENCH_ERROR_DRIVEN
  r.converged = !iterations.empty() && iterations.back().converged;
  r.target_reached = !iterations.empty() && iterations.back().target_reached ? 1 : 0;
  r.skeleton_released = !iterations.empty() && iterations.back().skeleton_released ? 1 : 0;
#else
  r.converged = r.iterations < s.max_iterations ||
                (r.iterations >= 2 && iterations[r.iterations - 1].vertices == iterations[r.iterations - 2].vertices);
#endif
  if(!iterations.empty())
    r.seconds_first_iteration = iterations.front().seconds;
  for(const auto& it : iterations) {
    r.seconds_classification += it.seconds_classification;
    r.seconds_cleanup += it.seconds_cleanup;
    r.seconds_triangulation += it.seconds_triangulation;
  }
  set_output(r, to_mesh(std::move(anchors), std::move(triangles), r.status));
  return r;
}

struct Vsa_run
{
  std::size_t proxies = 0;
  std::vector<Point_3> anchors;
  std::vector<Triangle> triangles;
  bool manifold = false;
  gss_benchmark::Times seconds;
};

Vsa_run run_vsa(const Mesh& m, std::size_t proxies)
{
  Vsa_run r;
  r.proxies = proxies;
  const Stopwatch stopwatch;
  r.manifold = VSA::approximate_triangle_mesh(
    m, CGAL::parameters::seeding_method(VSA::HIERARCHICAL).max_number_of_proxies(proxies)
         .number_of_iterations(30)
         .anchors(std::back_inserter(r.anchors)).triangles(std::back_inserter(r.triangles)));
  r.seconds = stopwatch.elapsed();
  return r;
}

// VSA takes at most this many proxies: from num_faces / 3 on, it ignores
// max_number_of_proxies and stops adding proxies at an error drop of 0.1,
// with far fewer anchors.
std::size_t vsa_max_proxies(const Mesh& m)
{
  const std::size_t limit = num_faces(m) / 3;
  return limit > 1 ? limit - 1 : 1;
}

// The VSA run whose number of anchors is nearest to target. Scaling the proxy
// count by target / anchors first, as the anchors grow about linearly with the
// proxies, until the target is bracketed; then bisection, as the anchor count
// is not strictly monotone in the proxy count.
Vsa_run search_vsa(const Mesh& m, std::size_t target, std::size_t max_tries, std::size_t& tries)
{
  const std::size_t max_proxies = vsa_max_proxies(m);
  std::size_t below = 0, above = max_proxies + 1;  // proxy counts known to give too few / too many
  std::size_t proxies = (std::max<std::size_t>)(1, target / 2);
  std::set<std::size_t> tried;
  Vsa_run best;
  bool have_best = false;
  auto distance_to_target = [&](const Vsa_run& r) {
    return std::abs(double(r.anchors.size()) - double(target));
  };
  for(tries = 0; tries < max_tries;) {
    proxies = (std::min)((std::max<std::size_t>)(proxies, 1), max_proxies);
    if(!tried.insert(proxies).second)
      break;  // the search went back to a proxy count already run: it cannot get closer
    Vsa_run r = run_vsa(m, proxies);
    ++tries;
    const std::size_t n = r.anchors.size();
    std::cerr << "    VSA " << proxies << " proxies: " << n << " anchors\n";
    if(!have_best || distance_to_target(r) < distance_to_target(best)) {
      best = std::move(r);
      have_best = true;
    }
    if(distance_to_target(best) <= vertex_count_tolerance * double(target))
      break;
    if(n < target)
      below = (std::max)(below, proxies);
    else
      above = (std::min)(above, proxies);
    if(above <= below + 1)
      break;  // two neighbouring proxy counts bracket the target
    if(below > 0 && above <= max_proxies)
      proxies = below + (above - below) / 2;
    else if(n == 0)
      proxies *= 2;
    else
      proxies = std::size_t(std::llround(double(proxies) * double(target) / double(n)));
    // Within the bracket; an overshoot of VSA's range tries its largest proxy count.
    proxies = (std::min)((std::max)(proxies, below + 1), above - 1);
  }
  return best;
}

// Stops the edge collapse when the mesh has no more than a given number of
// vertices. Surface_mesh keeps collapsed vertices, marked as removed, until
// collect_garbage(); number_of_vertices() excludes them.
class Vertex_count_stop_predicate
{
public:
  Vertex_count_stop_predicate(const Mesh& m, std::size_t target) : m_mesh(&m), m_target(target) {}

  template <typename F, typename Profile>
  bool operator()(const F& /*current_cost*/, const Profile& /*profile*/, std::size_t /*initial_edge_count*/,
                  std::size_t /*current_edge_count*/) const
  {
    return m_mesh->number_of_vertices() <= m_target;
  }

private:
  const Mesh* m_mesh;
  std::size_t m_target;
};

Result vsa_result(Vsa_run vsa, std::size_t target, std::size_t max_proxies)
{
  Result r;
  r.method = "vsa";
  r.target = target;
  r.seconds = vsa.seconds.wall;
  r.cpu_seconds = vsa.seconds.cpu;
  r.valid = vsa.manifold;
  r.parameter = std::to_string(vsa.proxies);
  if(vsa.proxies == max_proxies)
    r.note = "at VSA's most proxies (faces / 3)";
  set_output(r, to_mesh(std::move(vsa.anchors), std::move(vsa.triangles), r.status));
  return r;
}

enum Collapse_policy { GARLAND_HECKBERT, LINDSTROM_TURK };

// CGAL's edge collapse on a copy of the input down to target vertices.
// GCC warns, wrongly, that the default Eigen matrix with which the GH policies
// add their quadric property map may be used uninitialized.
#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
Result run_edge_collapse(const Mesh& input, std::size_t target, Collapse_policy policy)
{
  Result r;
  r.method = policy == GARLAND_HECKBERT ? "gh" : "lt";
  r.target = target;
  Mesh m = input;
  const Vertex_count_stop_predicate stop(m, target);
  const Stopwatch stopwatch;
  int collapsed = 0;
  if(policy == GARLAND_HECKBERT) {
    // GarlandHeckbert_policies is, in CGAL 5.5, a deprecated alias of this class.
    SMS::GarlandHeckbert_plane_policies<Mesh, K> policies(m);  // constructed inside the timing
    collapsed = SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(policies.get_cost())
                                              .get_placement(policies.get_placement()));
  } else {
    collapsed = SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                                              .get_placement(SMS::LindstromTurk_placement<Mesh>()));
  }
  set_times(r, stopwatch);
  r.parameter = std::to_string(collapsed) + " collapses";
  m.collect_garbage();
  set_output(r, std::move(m));
  if(r.vertices != target)
    r.note = "stopped at " + std::to_string(r.vertices) + " vertices";
  return r;
}
#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic pop
#endif

// meshopt_simplify() at a target index count (0: searched for the target
// vertex count, the search apart from the timing).
Result run_meshopt(const Mesh& input, std::size_t target, std::size_t target_index_count)
{
  Result r;
  r.method = "meshopt";
  r.target = target;
  const gss_benchmark::Soup soup = gss_benchmark::to_soup(input);
  gss_benchmark::Meshopt_run run;
  if(target_index_count == 0) {
    gss_benchmark::Meshopt_series series = gss_benchmark::simplify_to(soup, target, true);
    run = std::move(series.runs[series.best]);
  } else {
    run = gss_benchmark::simplify(soup, target_index_count, true);
  }
  r.seconds = run.seconds.wall;
  r.cpu_seconds = run.seconds.cpu;
  if(std::abs(double(run.vertices) - double(target)) > 0.01 * double(target))
    r.note = "stopped at " + std::to_string(run.vertices) + " vertices";
  r.parameter = std::to_string(run.target_index_count);
  // meshopt_simplify() keeps a subset of its input's vertices, of which it
  // returns the indices: the output's points are the input's, in double
  // precision, not the float copies that it computed with.
  std::vector<Point_3> input_points;
  for(Mesh::Vertex_index v : vertices(input))
    input_points.push_back(input.point(v));
  std::vector<Point_3> points;
  std::vector<std::size_t> index(soup.vertex_count(), std::size_t(-1));
  std::vector<Triangle> triangles;
  for(std::size_t i = 0; i + 2 < run.indices.size(); i += 3) {
    Triangle t;
    for(int k = 0; k < 3; ++k) {
      const unsigned int v = run.indices[i + std::size_t(k)];
      if(index[v] == std::size_t(-1)) {
        index[v] = points.size();
        points.push_back(input_points[v]);
      }
      t[std::size_t(k)] = index[v];
    }
    triangles.push_back(t);
  }
  set_output(r, to_mesh(std::move(points), std::move(triangles), r.status));
  return r;
}

// OpenMesh's decimater with ModQuadric (no error bound) down to target
// vertices, with ModNormalFlipping (OpenMesh's default bound of 90 degrees)
// so that, like CGAL's edge collapse and meshoptimizer, it does not fold faces
// over; the copy into OpenMesh's mesh and the garbage collection (as CGAL's
// collect_garbage()) are not timed.
Result run_openmesh(const Mesh& input, std::size_t target)
{
  Result r;
  r.method = "openmesh";
  r.target = target;
  Open_mesh om;
  std::vector<Open_mesh::VertexHandle> handle(input.num_vertices());
  for(Mesh::Vertex_index v : vertices(input)) {
    const Point_3& p = input.point(v);
    handle[v.idx()] = om.add_vertex(Open_mesh::Point(p.x(), p.y(), p.z()));
  }
  for(Mesh::Face_index f : faces(input)) {
    std::vector<Open_mesh::VertexHandle> corners;
    for(Mesh::Vertex_index v : vertices_around_face(input.halfedge(f), input))
      corners.push_back(handle[v.idx()]);
    om.add_face(corners);
  }
  // Requested here too, so that the deletion marks outlive the decimater,
  // which releases its own requests, until the garbage collection.
  om.request_vertex_status();
  om.request_edge_status();
  om.request_face_status();
  om.request_face_normals();  // ModNormalFlipping's, computed before the timing
  om.update_face_normals();
  const Stopwatch stopwatch;
  {
    OpenMesh::Decimater::DecimaterT<Open_mesh> decimater(om);
    OpenMesh::Decimater::ModQuadricT<Open_mesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<Open_mesh>::Handle no_flip;
    decimater.add(quadric);
    decimater.add(no_flip);
    decimater.module(quadric).unset_max_err();
    decimater.initialize();
    decimater.decimate_to(target);
    set_times(r, stopwatch);
  }
  om.garbage_collection();
  std::vector<Point_3> points;
  for(Open_mesh::VertexHandle v : om.vertices()) {
    const Open_mesh::Point& p = om.point(v);
    points.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<Triangle> triangles;
  for(Open_mesh::FaceHandle f : om.faces()) {
    Triangle t;
    std::size_t k = 0;
    for(Open_mesh::VertexHandle v : om.fv_range(f))
      t[k++] = std::size_t(v.idx());
    triangles.push_back(t);
  }
  set_output(r, to_mesh(std::move(points), std::move(triangles), r.status));
  if(r.vertices != target)
    r.note = "stopped at " + std::to_string(r.vertices) + " vertices";
  return r;
}

bool read_mesh(const std::string& path, Mesh& mesh)
{
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || is_empty(mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "error: " << path << " is not a readable, non-empty triangle mesh\n";
    return false;
  }
  return true;
}

bool write_mesh(const std::string& path, const Mesh& mesh)
{
  if(!CGAL::IO::write_polygon_mesh(path, mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "error: cannot write " << path << "\n";
    return false;
  }
  return true;
}

std::vector<std::string> split(const std::string& list)
{
  std::vector<std::string> out;
  std::stringstream s(list);
  for(std::string item; std::getline(s, item, ',');)
    if(!item.empty())
      out.push_back(item);
  return out;
}

std::vector<std::size_t> split_numbers(const std::string& list)
{
  std::vector<std::size_t> out;
  for(const std::string& s : split(list))
    out.push_back(std::size_t(std::stoul(s)));
  return out;
}

// The options of a command: --key value pairs after its positional arguments.
class Options
{
public:
  Options(int argc, char** argv, int first, const std::set<std::string>& keys)
  {
    for(int i = first; i < argc; ++i) {
      const std::string key = argv[i];
      if(!keys.count(key) || i + 1 >= argc)
        throw std::invalid_argument(key);
      m_values[key] = argv[++i];
    }
  }
  bool has(const std::string& key) const { return m_values.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const
  {
    const auto it = m_values.find(key);
    return it == m_values.end() ? fallback : it->second;
  }

private:
  std::map<std::string, std::string> m_values;
};

const char* const csv_header =
  "mesh,input_vertices,input_faces,bbox_diagonal,study,setting,method,level,target_vertices,vertices,faces,"
  "iterations,converged,valid,output,seconds,cpu_seconds,seconds_classification,seconds_cleanup,seconds_triangulation,"
  "hausdorff_pct,mean_pct,mean_input_to_output_pct,mean_output_to_input_pct,max_normal_angle_deg,"
  "p95_normal_angle_deg,mean_normal_angle_deg,seconds_first_iteration,seed,target_reached,input_max_fold_deg,"
  "input_self_intersecting,"
  "max_fold_deg,folds,inverted_faces,manifold,components,euler_characteristic,boundary_cycles,topology_kept,"
  "self_intersecting,foreign_vertices,skeleton_released,timing_runs,parameter,note\n";

// A CSV field, with its quotes doubled.
std::string quoted(const std::string& text)
{
  std::string s = "\"";
  for(char c : text)
    s += c == '"' ? std::string("\"\"") : std::string(1, c);
  return s + "\"";
}

std::string csv_line(const Input& in, const Result& r)
{
  std::ostringstream s;
  s << std::setprecision(6) << in.name << ',' << num_vertices(in.mesh) << ',' << num_faces(in.mesh) << ','
    << in.diagonal << ',' << r.study << ',' << r.setting << ',' << r.method << ',' << r.level << ',' << r.target
    << ',' << r.vertices << ',' << r.faces << ',' << r.iterations << ',' << (r.converged ? 1 : 0) << ','
    << (r.valid ? 1 : 0) << ',' << to_string(r.status) << ',' << r.seconds << ',' << r.cpu_seconds << ',' << r.seconds_classification
    << ',' << r.seconds_cleanup << ',' << r.seconds_triangulation << ',' << r.errors.hausdorff << ','
    << r.errors.mean() << ',' << r.errors.mean_in_out << ',' << r.errors.mean_out_in << ','
    << r.errors.max_angle << ',' << r.errors.p95_angle << ',' << r.errors.mean_angle << ','
    << r.seconds_first_iteration << ',' << r.seed << ',' << r.target_reached << ',' << in.max_fold << ','
    << in.self_intersecting << ','
    << r.shape.max_fold << ',' << r.shape.folds << ',' << r.shape.inverted << ',' << r.shape.manifold << ','
    << r.shape.components << ',' << r.shape.euler << ',' << r.shape.boundary_cycles << ','
    << r.shape.topology_kept << ',' << r.shape.self_intersecting << ',' << r.shape.foreign_vertices << ','
    << r.skeleton_released << ',' << r.timing_runs << ',' << quoted(r.parameter) << ',' << quoted(r.note) << "\n";
  return s.str();
}

double bbox_diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 box = PMP::bbox(m);
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

std::string file_stem(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return name.substr(0, name.find_last_of('.'));
}

std::size_t percent_of(std::size_t n, double percent)
{
  return (std::max)(std::size_t(4), std::size_t(std::llround(double(n) * percent / 100)));
}

// Measures every study on one input and writes the rows as they come, so that
// an interrupted run keeps what it measured.
int measure_command(const Options& o)
{
  const std::vector<std::string> targets = split(o.get("--targets"));
  const std::vector<std::string> max_errors = split(o.get("--max-errors"));
  const std::vector<std::size_t> no_flip_levels = split_numbers(o.get("--no-flip-levels"));
#ifndef GSS_BENCH_ERROR_DRIVEN
  if(!targets.empty() || !max_errors.empty() || !no_flip_levels.empty() || o.has("--target-methods")) {
    std::cerr << "error: --targets, --max-errors, --target-methods and --no-flip-levels measure the error-driven "
                 "mode: build with -DGSS_BENCH_ERROR_DRIVEN=ON\n";
    return EXIT_USAGE;
  }
#endif
  Input in;
  if(!read_mesh(o.get("--input"), in.mesh))
    return EXIT_INPUT;
  in.name = o.get("--name", file_stem(o.get("--input")));
  in.diagonal = bbox_diagonal(in.mesh);
  in.samples = sample(in.mesh);
  in.tree.insert(faces(in.mesh).first, faces(in.mesh).second, in.mesh);
  in.tree.accelerate_distance_queries();
  prepare_shape_measures(in);
  const std::vector<std::size_t> levels = split_numbers(o.get("--levels", "1,2,3,4"));
  const std::vector<std::size_t> ours_levels = split_numbers(o.get("--ours-levels"));
  const std::vector<std::size_t> series = split_numbers(o.get("--iteration-series"));
  const std::vector<std::string> deviations = split(o.get("--deviations"));
  const std::vector<std::size_t> seeds = split_numbers(o.get("--seeds"));
  const std::vector<std::size_t> seed_levels = split_numbers(o.get("--seed-levels", "1,2,3"));
  const std::vector<std::size_t> parallel_levels = split_numbers(o.get("--parallel-levels"));
  auto method_set = [](const std::string& list) {
    std::set<std::string> methods;
    for(const std::string& m : split(list)) {
      if(m != "vsa" && m != "gh" && m != "lt" && m != "meshopt" && m != "openmesh")
        throw std::invalid_argument("method " + m);
      methods.insert(m);
    }
    return methods;
  };
  const std::set<std::string> methods = method_set(o.get("--methods", "vsa,gh,lt,meshopt,openmesh"));
  const std::set<std::string> target_methods = method_set(o.get("--target-methods", "gh,meshopt"));
  const std::size_t vsa_tries = (std::max)(std::size_t(1), std::size_t(std::stoul(o.get("--vsa-tries", "10"))));
  const std::string outputs = o.get("--outputs");
  const std::size_t timing_runs = (std::max)(std::size_t(1), std::size_t(std::stoul(o.get("--timing-runs", "1"))));

  std::ofstream csv(o.get("--csv"));
  if(!(csv << csv_header)) {
    std::cerr << "error: cannot write " << o.get("--csv") << "\n";
    return EXIT_OUTPUT;
  }
  std::cerr << in.name << ": " << num_vertices(in.mesh) << " vertices, " << num_faces(in.mesh) << " faces, largest fold "
            << in.max_fold << " deg\n";
  auto record = [&](Result& r, const std::string& study, const std::string& setting) {
    r.study = study;
    r.setting = setting;
    if(r.vertices > 0) {
      r.errors = measure(in, r.output);
      // An output reoriented here may have come out inside out as a whole:
      // measured the other way round, as the method meant it.
      if(r.status != AS_IS && r.errors.mean_angle > 90) {
        PMP::reverse_face_orientations(r.output);
        r.errors = measure(in, r.output);
        r.note += std::string(r.note.empty() ? "" : "; ") + "orientation reversed";
      }
      r.shape = measure_shape(in, r.output, r.status == AS_IS);
    }
    std::cerr << "  " << study << " " << setting << " " << r.method << ": " << r.vertices << " vertices, "
              << r.seconds << " s, Hausdorff " << r.errors.hausdorff << " %, normals " << r.errors.max_angle
              << " deg, fold " << r.shape.max_fold << " deg" << (r.note.empty() ? "" : " (" + r.note + ")") << "\n";
    r.output_written = outputs.empty() || r.vertices == 0 || study != "levels" ||
                       write_mesh(outputs + "/" + in.name + "_" + r.method + "_L" + setting + ".off", r.output);
    if(!r.output_written)
      r.note += std::string(r.note.empty() ? "" : "; ") + "output not written";
    csv << csv_line(in, r) << std::flush;
    r.output.clear();
  };
  // The peers driven to the vertex count of ours (VSA only in the first of
  // the timing runs).
  auto run_peers = [&](const Result& ours, const std::set<std::string>& peers, bool first_run) {
    const std::size_t target = ours.vertices;
    std::vector<Result> results;
    if(target == 0)
      return results;
    if(peers.count("vsa") && first_run) {
      std::size_t tries = 0;
      const std::size_t max_proxies = vsa_max_proxies(in.mesh);
      results.push_back(vsa_result(search_vsa(in.mesh, target, vsa_tries, tries), target, max_proxies));
      if(std::abs(double(results.back().vertices) - double(target)) > vertex_count_tolerance * double(target))
        results.back().note += std::string(results.back().note.empty() ? "" : "; ") + "off by more than 3 % after " +
                               std::to_string(tries) + " runs";
    }
    if(peers.count("gh"))
      results.push_back(run_edge_collapse(in.mesh, target, GARLAND_HECKBERT));
    if(peers.count("lt"))
      results.push_back(run_edge_collapse(in.mesh, target, LINDSTROM_TURK));
    if(peers.count("meshopt"))
      results.push_back(run_meshopt(in.mesh, target, 0));
    if(peers.count("openmesh"))
      results.push_back(run_openmesh(in.mesh, target));
    for(Result& r : results)
      r.level = ours.level;
    return results;
  };
  // Ours by `run`, then the peers at its vertex count, timing_runs times in
  // turn, and each method recorded at its run of median time (of two, the
  // slower): on the shared machines measured, one method's time moved by a
  // fifth and more from one run to the next (meshoptimizer on the subdivided
  // bunny to 1 %: 0.97 to 1.20 s in four report runs, 1.2 to 2.0 s alone),
  // and taking the methods in turn exposes them to the same minutes. The runs
  // of a method give the same mesh; the run of median time is the one
  // measured.
  auto record_with_peers = [&](const auto& run, const std::set<std::string>& peers, const std::string& study,
                               const std::string& setting) {
    std::vector<Result> ours_runs;
    std::vector<std::vector<Result>> peer_runs;  // by peer, then by run
    for(std::size_t k = 0; k < timing_runs; ++k) {
      ours_runs.push_back(run());
      std::vector<Result> peer_results = run_peers(ours_runs.front(), peers, k == 0);
      if(k == 0)
        peer_runs.resize(peer_results.size());
      // The peers of the later runs are those of the first but VSA, which
      // run_peers() puts first.
      const std::size_t offset = peer_runs.size() - peer_results.size();
      for(std::size_t j = 0; j < peer_results.size(); ++j)
        peer_runs[offset + j].push_back(std::move(peer_results[j]));
    }
    auto median_run = [&](std::vector<Result>& runs) -> Result& {
      std::vector<std::size_t> order(runs.size());
      for(std::size_t k = 0; k < runs.size(); ++k)
        order[k] = k;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return runs[a].seconds < runs[b].seconds; });
      Result& r = runs[order[order.size() / 2]];
      if(std::any_of(runs.begin(), runs.end(), [&](const Result& other) { return other.vertices != r.vertices; }))
        r.note += std::string(r.note.empty() ? "" : "; ") + "timing runs of other vertex counts";
      r.timing_runs = runs.size();
      return r;
    };
    Result& ours = median_run(ours_runs);
    record(ours, study, setting);
    for(std::vector<Result>& runs : peer_runs)
      record(median_run(runs), study, setting);
    return ours.vertices;
  };
  auto at_level = [](std::size_t level) {
    Ours_settings s;
    s.level = level;
    return s;
  };
  std::map<std::size_t, std::size_t> count_at_level;  // of ours in paper mode
  for(std::size_t level : levels)
    count_at_level[level] = record_with_peers([&] { return run_ours<CGAL::Sequential_tag>(in.mesh, at_level(level)); },
                                              methods, "levels", std::to_string(level));
  for(std::size_t level : ours_levels) {
    Result ours = run_ours<CGAL::Sequential_tag>(in.mesh, at_level(level));
    count_at_level[level] = ours.vertices;
    record(ours, "levels", std::to_string(level));
  }
  for(const std::string& degrees : deviations) {
    Ours_settings s;
    s.degrees = std::stod(degrees);
    Result ours = run_ours<CGAL::Sequential_tag>(in.mesh, s);
    record(ours, "deviation", degrees);
  }
  for(std::size_t level : series)
    for(std::size_t cap : iteration_caps) {
      Ours_settings s = at_level(level);
      s.max_iterations = cap;
      Result ours = run_ours<CGAL::Sequential_tag>(in.mesh, s);
      const bool converged = ours.converged;
      ours.note = "level " + std::to_string(level);
      record(ours, "iterations", std::to_string(cap));
      if(converged)
        break;  // the later caps give the same mesh
    }
  for(std::size_t seed : seeds)
    for(std::size_t level : seed_levels) {
      Ours_settings s = at_level(level);
      s.seed = seed;
      Result ours = run_ours<CGAL::Sequential_tag>(in.mesh, s);
      record(ours, "seeds", std::to_string(level));
    }
  for(std::size_t level : parallel_levels) {
#ifdef CGAL_LINKED_WITH_TBB
    Result ours = run_ours<CGAL::Parallel_tag>(in.mesh, at_level(level));
#else
    Result ours;
    ours.method = "ours";
    ours.level = level;
    ours.note = "not run: built without TBB";
#endif
    record(ours, "parallel", std::to_string(level));
  }
  for(const std::string& target : targets) {
    Ours_settings s;
    if(target.back() == '%') {
      s.target = percent_of(num_vertices(in.mesh), std::stod(target.substr(0, target.size() - 1)));
    } else if(target.front() == 'L' || target.front() == 'l') {
      const std::size_t level = std::size_t(std::stoul(target.substr(1)));
      if(!count_at_level.count(level))
        count_at_level[level] = run_ours<CGAL::Sequential_tag>(in.mesh, at_level(level)).vertices;
      s.target = count_at_level[level];
    } else {
      throw std::invalid_argument("--targets " + target);
    }
    if(s.target == 0)
      continue;  // the paper mode gave no output at that level: its row says so
    record_with_peers([&] {
      Result ours = run_ours<CGAL::Sequential_tag>(in.mesh, s);
      ours.target = s.target;
      return ours;
    }, target_methods, "target", target);
  }
  for(const std::string& percent : max_errors) {
    Ours_settings s;
    s.max_error = std::stod(percent) / 100 * in.diagonal;
    record_with_peers([&] { return run_ours<CGAL::Sequential_tag>(in.mesh, s); }, target_methods, "max_error",
                      percent);
  }
  for(std::size_t level : no_flip_levels) {
    Ours_settings s = at_level(level);
    s.flip_edges = 0;
    Result ours = run_ours<CGAL::Sequential_tag>(in.mesh, s);
    record(ours, "no_flip", std::to_string(level));
  }
  return csv ? EXIT_DONE : EXIT_OUTPUT;
}

// One method in a process of its own: the whole-process time (measured by
// the caller) and the peak memory of this process (VmHWM) include the reading
// and the writing of the meshes.
int run_command(const std::string& method, const Options& o)
{
  Mesh mesh;
  if(!read_mesh(o.get("--input"), mesh))
    return EXIT_INPUT;
  // The peak of the method's call alone as well (the mesh resident, the
  // reading's freed heap given back first): the reader's own peak is more
  // than twice the mesh.
  const double peak_reading = gss_benchmark::peak_resident_mib();
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  const bool peak_reset = gss_benchmark::reset_peak_memory();
  const std::size_t target = std::size_t(std::stoul(o.get("--target", "0")));
  const std::size_t parameter = std::size_t(std::stoul(o.get("--parameter", "0")));
  Result r;
  if(method == "ours")
  {
    Ours_settings s;
    s.level = std::size_t(std::stoul(o.get("--level", "2")));
    r = run_ours<CGAL::Sequential_tag>(mesh, s);
  }
  else if(method == "vsa")
    r = vsa_result(run_vsa(mesh, parameter), target, vsa_max_proxies(mesh));
  else if(method == "gh" || method == "lt")
    r = run_edge_collapse(mesh, target, method == "gh" ? GARLAND_HECKBERT : LINDSTROM_TURK);
  else if(method == "meshopt")
    r = run_meshopt(mesh, target, parameter);
  else if(method == "openmesh")
    r = run_openmesh(mesh, target);
  else
    throw std::invalid_argument(method);
  const double peak_call = gss_benchmark::peak_resident_mib();
  if(r.vertices == 0) {
    std::cerr << "error: " << method << " gave no output" << (r.note.empty() ? "" : ": " + r.note) << "\n";
    return EXIT_OUTPUT;
  }
  if(!write_mesh(o.get("--output"), r.output))
    return EXIT_OUTPUT;
  const double peak = (std::max)({peak_reading, peak_call, gss_benchmark::peak_resident_mib()});
  std::cout << "method=" << method << " vertices=" << r.vertices << " faces=" << r.faces
            << " seconds=" << r.seconds << " cpu_seconds=" << r.cpu_seconds << " peak_mib=" << peak;
  if(peak_reset)
    std::cout << " call_peak_mib=" << peak_call;
  std::cout << "\n";
  return EXIT_DONE;
}

double resident_mib(const char* key)
{
  return std::atof(gss_benchmark::first_value("/proc/self/status", key).c_str()) / 1024.0;
}

// The resident memory of the input mesh alone: a process that only reads it.
// The heap that the reading freed is given back first, so that what remains
// is the mesh.
int read_command(const Options& o)
{
  const double before = resident_mib("VmRSS");
  Mesh mesh;
  if(!read_mesh(o.get("--input"), mesh))
    return EXIT_INPUT;
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  std::cout << "vertices=" << num_vertices(mesh) << " faces=" << num_faces(mesh) << " rss_before_mib=" << before
            << " rss_after_mib=" << resident_mib("VmRSS") << " peak_mib=" << gss_benchmark::peak_resident_mib()
            << "\n";
  return EXIT_DONE;
}

int subdivide_command(const Options& o)
{
  Mesh mesh;
  if(!read_mesh(o.get("--input"), mesh))
    return EXIT_INPUT;
  const unsigned int steps = unsigned(std::stoul(o.get("--steps", "1")));
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(steps));
  return write_mesh(o.get("--output"), mesh) ? EXIT_DONE : EXIT_OUTPUT;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    if(command == "measure") {
      const Options o(argc, argv, 2, {"--input", "--csv", "--name", "--levels", "--ours-levels", "--deviations",
                                      "--iteration-series", "--methods", "--vsa-tries", "--outputs", "--seeds",
                                      "--seed-levels", "--parallel-levels", "--targets", "--max-errors",
                                      "--target-methods", "--no-flip-levels", "--timing-runs"});
      if(!o.has("--input") || !o.has("--csv"))
        throw std::invalid_argument("--input and --csv are needed");
      return measure_command(o);
    }
    if(command == "run" && argc > 2) {
      const Options o(argc, argv, 3, {"--input", "--output", "--level", "--target", "--parameter"});
      if(!o.has("--input") || !o.has("--output"))
        throw std::invalid_argument("--input and --output are needed");
      return run_command(argv[2], o);
    }
    if(command == "read") {
      const Options o(argc, argv, 2, {"--input"});
      if(!o.has("--input"))
        throw std::invalid_argument("--input is needed");
      return read_command(o);
    }
    if(command == "capabilities" && argc == 2) {
#ifdef GSS_BENCH_ERROR_DRIVEN
      std::cout << "error_driven=1";
#else
      std::cout << "error_driven=0";
#endif
#ifdef CGAL_LINKED_WITH_TBB
      std::cout << " tbb=1\n";
#else
      std::cout << " tbb=0\n";
#endif
      return EXIT_DONE;
    }
    if(command == "subdivide") {
      const Options o(argc, argv, 2, {"--input", "--steps", "--output"});
      if(!o.has("--input") || !o.has("--output"))
        throw std::invalid_argument("--input and --output are needed");
      return subdivide_command(o);
    }
    throw std::invalid_argument(command);
  } catch(const CGAL::Failure_exception& e) {  // a precondition or an assertion of CGAL
    std::cerr << "error: " << e.what() << "\n";
    return EXIT_ALGORITHM;
  } catch(const std::logic_error& e) {  // invalid_argument, and out_of_range from std::stoul
    std::cerr << "error: bad argument " << e.what() << "\nusage: " << argv[0]
              << " measure --input MESH --csv FILE [options] | run METHOD --input MESH --output MESH [options]"
                 " | read --input MESH | subdivide --input MESH --steps S --output MESH | capabilities\n"
                 "(see the comment at the top of the source)\n";
    return EXIT_USAGE;
  }
}
