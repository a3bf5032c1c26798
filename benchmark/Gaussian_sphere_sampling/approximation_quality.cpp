// Approximation quality of approximate_triangle_mesh() against CGAL's own
// Variational Shape Approximation (VSA) and CGAL's edge-collapse
// simplification (Garland-Heckbert and Lindstrom-Turk policies), each given the
// same number of vertices: symmetric Hausdorff distance and mean distance
// between input and output, in percent of the input's bounding-box diagonal.
// The goal is, at our vertex count, a lower Hausdorff distance than VSA's on
// every mesh; the edge collapses are measured beside it. The program also
// sets our vertex counts beside those of the paper's Figure 8.
//
// VSA's output size is driven by its number of proxies, not by a vertex count:
// the proxy count is searched until VSA's anchors are within 3% of our vertex
// count (or the closest count after --vsa-tries tries). The edge collapses stop
// exactly at our vertex count, unless they run out of collapsible edges first.
//
// Usage: approximation_quality [--meshes a,b,c] [--quick] [--vsa-tries N]
//                              [--output FILE.md] [--csv FILE.csv]
// (--quick: fandisk and triceratops only)

#include "benchmark_machine.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

// CGAL's Garland-Heckbert policies include <Eigen/Dense>: without Eigen 3 on
// the include path (the CMake target does not link CGAL::Eigen3_support), the
// program is built without them and their columns stay empty.
#if defined(__has_include)
#  if __has_include(<Eigen/Dense>)
#    define GSS_HAS_GARLAND_HECKBERT 1
#    include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#  endif
#endif
#ifndef GSS_HAS_GARLAND_HECKBERT
#  define GSS_HAS_GARLAND_HECKBERT 0
#endif

// After the mesh headers: internal/Mesh_arrays.h calls CGAL::faces() and
// CGAL::edges() qualified, which finds only the overloads declared before it.
#include <CGAL/Gaussian_sphere_sampling.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace GSS = CGAL::Gaussian_sphere_sampling;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace VSA = CGAL::Surface_mesh_approximation;
namespace SMS = CGAL::Surface_mesh_simplification;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef std::array<std::size_t, 3> Triangle;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;

// All approximations are timed sequentially, as VSA and the edge collapse have
// no parallel version.
// The Hausdorff distance takes Parallel_tag only where CGAL allows it: CGAL 5.5
// refuses Parallel_tag at compile time without both TBB and METIS.
#if defined(CGAL_LINKED_WITH_TBB) && defined(CGAL_METIS_ENABLED)
typedef CGAL::Parallel_tag Distance_concurrency_tag;
const char* const distance_concurrency = "Parallel_tag";
#else
typedef CGAL::Sequential_tag Distance_concurrency_tag;
const char* const distance_concurrency = "Sequential_tag (CGAL's Parallel_tag needs TBB and METIS)";
#endif

namespace {

const std::vector<std::string> all_meshes = {"fandisk", "triceratops", "bunny00", "armadillo",
                                             "elephant", "knot1", "mech-holes-shark", "elephant-with-holes"};
const std::vector<std::string> quick_meshes = {"fandisk", "triceratops"};
const std::size_t first_level = 1, last_level = 4;

// VSA's anchors within this fraction of our vertex count count as the same size.
const double vertex_count_tolerance = 0.03;

// The mean distance is measured on this many points spread uniformly (by
// area) on each mesh: enough for three significant digits on these meshes,
// and the same count on every mesh so that the means compare.
const std::size_t sample_size = 100000;

double seconds_since(const std::chrono::steady_clock::time_point& start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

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

// What is measured once per input mesh and reused for every output.
struct Input
{
  std::string name;
  Mesh mesh;
  double diagonal = 0;
  std::vector<Point_3> samples;
  Tree tree;
};

struct Errors
{
  double hausdorff = -1;     // percent of the diagonal; -1: not measured
  double mean_in_out = -1;   // input samples to the output
  double mean_out_in = -1;   // output samples to the input
  double mean() const { return 0.5 * (mean_in_out + mean_out_in); }
};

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
  return e;
}

// How an output soup became the mesh that is measured.
enum Soup_status { AS_IS, REORIENTED, REPAIRED };

const char* to_string(Soup_status s)
{
  return s == AS_IS ? "mesh" : (s == REORIENTED ? "reoriented" : "repaired soup");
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
    }
  }
  PMP::polygon_soup_to_polygon_mesh(points, triangles, m);
  return m;
}

// One edge-collapse simplification of the input.
struct Simplification
{
  std::size_t vertices = 0, faces = 0;
  double seconds = 0;
  int collapsed = 0;  // edges, as returned by edge_collapse()
  bool run = false;
  Errors errors;

  bool measured() const { return errors.hausdorff >= 0; }
};

struct Row
{
  std::string mesh;
  std::size_t input_vertices = 0, input_faces = 0;
  double diagonal = 0;
  std::size_t level = 0;
  std::string error;  // what went wrong, if anything; the rest is then unset

  // ours
  std::size_t vertices = 0, faces = 0, iterations = 0;
  double seconds = 0;
  bool valid = false;
  Soup_status status = AS_IS;
  Errors errors;

  // VSA
  std::size_t vsa_proxies = 0, vsa_max_proxies = 0, vsa_vertices = 0, vsa_faces = 0, vsa_tries = 0;
  double vsa_seconds = 0, vsa_search_seconds = 0;
  bool vsa_manifold = false;
  Soup_status vsa_status = AS_IS;
  Errors vsa_errors;

  // Edge collapse: Garland-Heckbert (plane quadrics) and Lindstrom-Turk
  Simplification gh, lt;

  bool vsa_measured() const { return vsa_errors.hausdorff >= 0; }
  bool beats(const Simplification& s) const
  {
    return s.measured() && errors.hausdorff >= 0 && errors.hausdorff < s.errors.hausdorff;
  }
  double ratio(const Simplification& s) const
  {
    return s.errors.hausdorff > 0 ? errors.hausdorff / s.errors.hausdorff : 0;
  }
  bool same_size() const
  {
    return std::abs(double(vsa_vertices) - double(vertices)) <= vertex_count_tolerance * double(vertices);
  }
  double ratio() const { return vsa_errors.hausdorff > 0 ? errors.hausdorff / vsa_errors.hausdorff : 0; }
  bool goal_met() const { return vsa_measured() && errors.hausdorff >= 0 && errors.hausdorff < vsa_errors.hausdorff; }
};

struct Vsa_run
{
  std::size_t proxies = 0;
  std::vector<Point_3> anchors;
  std::vector<Triangle> triangles;
  bool manifold = false;
  double seconds = 0;
};

Vsa_run run_vsa(const Mesh& m, std::size_t proxies)
{
  Vsa_run r;
  r.proxies = proxies;
  const auto start = std::chrono::steady_clock::now();
  r.manifold = VSA::approximate_triangle_mesh(
    m, CGAL::parameters::seeding_method(VSA::HIERARCHICAL).max_number_of_proxies(proxies)
         .number_of_iterations(30)
         .anchors(std::back_inserter(r.anchors)).triangles(std::back_inserter(r.triangles)));
  r.seconds = seconds_since(start);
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

enum Collapse_policy { GARLAND_HECKBERT, LINDSTROM_TURK };

// Simplifies a copy of the input down to target vertices, then measures it.
// GCC warns, wrongly, that the default Eigen matrix with which the GH policies
// add their quadric property map may be used uninitialized.
#if GSS_HAS_GARLAND_HECKBERT && defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
Simplification run_edge_collapse(const Input& in, std::size_t target, Collapse_policy policy)
{
  Simplification s;
#if !GSS_HAS_GARLAND_HECKBERT
  if(policy == GARLAND_HECKBERT)
    return s;  // not built: s.run stays false
#endif
  Mesh m = in.mesh;
  const Vertex_count_stop_predicate stop(m, target);
  if(policy == GARLAND_HECKBERT) {
#if GSS_HAS_GARLAND_HECKBERT
    // GarlandHeckbert_policies is, in CGAL 5.5, a deprecated alias of this class.
    typedef SMS::GarlandHeckbert_plane_policies<Mesh, K> GH_policies;
    const auto start = std::chrono::steady_clock::now();
    GH_policies policies(m);  // constructed inside the timing
    s.collapsed = SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(policies.get_cost())
                                                .get_placement(policies.get_placement()));
    s.seconds = seconds_since(start);
#endif
  } else {
    const auto start = std::chrono::steady_clock::now();
    s.collapsed = SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                                                .get_placement(SMS::LindstromTurk_placement<Mesh>()));
    s.seconds = seconds_since(start);
  }
  s.run = true;
  m.collect_garbage();
  s.vertices = num_vertices(m);
  s.faces = num_faces(m);
  s.errors = measure(in, m);
  return s;
}
#if GSS_HAS_GARLAND_HECKBERT && defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic pop
#endif

void run_level(const Input& in, std::size_t level, std::size_t vsa_tries, Row& row)
{
  std::vector<Point_3> anchors;
  std::vector<Triangle> triangles;
  std::size_t iterations = 0;
  try {
    const auto start = std::chrono::steady_clock::now();
    row.valid = GSS::approximate_triangle_mesh(
      in.mesh, CGAL::parameters::gauss_sphere_level(level).random_seed(0)
                 .anchors(std::back_inserter(anchors)).triangles(std::back_inserter(triangles))
                 .visitor([&](const GSS::Approximation_iteration&) { ++iterations; }));
    row.seconds = seconds_since(start);
  } catch(const std::exception& e) {
    row.error = e.what();
    std::cerr << "  level " << level << ": " << row.error << "\n";
    return;
  }
  row.vertices = anchors.size();
  row.faces = triangles.size();
  row.iterations = iterations;
  row.errors = measure(in, to_mesh(anchors, triangles, row.status));
  std::cerr << "  level " << level << ": " << row.vertices << " vertices, " << row.seconds << " s, Hausdorff "
            << row.errors.hausdorff << " %\n";
  if(row.vertices == 0)
    return;

  std::size_t tries = 0;
  const auto search_start = std::chrono::steady_clock::now();
  Vsa_run vsa = search_vsa(in.mesh, row.vertices, vsa_tries, tries);
  row.vsa_search_seconds = seconds_since(search_start);
  row.vsa_tries = tries;
  row.vsa_proxies = vsa.proxies;
  row.vsa_max_proxies = vsa_max_proxies(in.mesh);
  row.vsa_vertices = vsa.anchors.size();
  row.vsa_faces = vsa.triangles.size();
  row.vsa_seconds = vsa.seconds;
  row.vsa_manifold = vsa.manifold;
  row.vsa_errors = measure(in, to_mesh(std::move(vsa.anchors), std::move(vsa.triangles), row.vsa_status));
  std::cerr << "  VSA: " << row.vsa_vertices << " vertices, " << row.vsa_seconds << " s, Hausdorff "
            << row.vsa_errors.hausdorff << " %\n";

  row.gh = run_edge_collapse(in, row.vertices, GARLAND_HECKBERT);
  std::cerr << "  GH: " << row.gh.vertices << " vertices, " << row.gh.seconds << " s, Hausdorff "
            << row.gh.errors.hausdorff << " %\n";
  row.lt = run_edge_collapse(in, row.vertices, LINDSTROM_TURK);
  std::cerr << "  LT: " << row.lt.vertices << " vertices, " << row.lt.seconds << " s, Hausdorff "
            << row.lt.errors.hausdorff << " %\n";
}

std::string fixed(double x, int digits)
{
  if(x < 0)
    return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

std::string notes(const Row& r)
{
  std::vector<std::string> n;
  if(!r.error.empty())
    return "ours failed: " + r.error;
  if(!r.valid)
    n.push_back("ours: not a valid 2-manifold");
  if(r.status != AS_IS)
    n.push_back(std::string("ours: ") + to_string(r.status));
  if(r.vertices > 0 && !r.same_size())
    n.push_back("VSA off by " + fixed(100 * std::abs(double(r.vsa_vertices) - double(r.vertices)) / double(r.vertices), 1) +
                " % after " + std::to_string(r.vsa_tries) + " tries" +
                (r.vsa_proxies == r.vsa_max_proxies ? ", at VSA's most proxies (faces / 3)" : ""));
  if(r.vertices > 0 && !r.vsa_manifold)
    n.push_back("VSA: not 2-manifold");
  if(r.vertices > 0 && r.vsa_status != AS_IS)
    n.push_back(std::string("VSA: ") + to_string(r.vsa_status));
  for(const auto& peer : {std::make_pair("GH", &r.gh), std::make_pair("LT", &r.lt)}) {
    const Simplification& s = *peer.second;
    if(s.run && s.vertices != r.vertices)
      n.push_back(std::string(peer.first) + " stopped at " + std::to_string(s.vertices) + " vertices");
    if(s.run && !s.measured())
      n.push_back(std::string(peer.first) + ": not measured (empty or not a triangle mesh)");
  }
  if(r.vertices > 0 && !GSS_HAS_GARLAND_HECKBERT)
    n.push_back("GH: not built (no Eigen 3)");
  std::string s;
  for(const std::string& x : n)
    s += (s.empty() ? "" : "; ") + x;
  return s;
}

std::string csv_line(const Row& r)
{
  std::ostringstream s;
  s << std::setprecision(6) << r.mesh << ',' << r.input_vertices << ',' << r.input_faces << ',' << r.diagonal << ','
    << r.level << ',' << r.vertices << ',' << r.faces << ',' << r.iterations << ',' << r.seconds << ','
    << (r.valid ? 1 : 0) << ',' << to_string(r.status) << ',' << r.errors.hausdorff << ',' << r.errors.mean() << ','
    << r.errors.mean_in_out << ',' << r.errors.mean_out_in << ',' << r.vsa_proxies << ',' << r.vsa_vertices << ','
    << r.vsa_faces << ',' << r.vsa_tries << ',' << r.vsa_seconds << ',' << r.vsa_search_seconds << ','
    << (r.vsa_manifold ? 1 : 0) << ',' << to_string(r.vsa_status) << ',' << r.vsa_errors.hausdorff << ','
    << r.vsa_errors.mean() << ',' << r.vsa_errors.mean_in_out << ',' << r.vsa_errors.mean_out_in << ','
    << r.ratio() << ',' << (r.goal_met() ? 1 : 0);
  for(const Simplification* p : {&r.gh, &r.lt})
    s << ',' << p->vertices << ',' << p->faces << ',' << p->collapsed << ',' << p->seconds << ','
      << p->errors.hausdorff << ',' << p->errors.mean() << ',' << p->errors.mean_in_out << ','
      << p->errors.mean_out_in << ',' << r.ratio(*p) << ',' << (r.beats(*p) ? 1 : 0);
  s << ",\"" << r.error << "\"\n";
  return s.str();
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

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> mesh_names = all_meshes;
  std::string output, csv;
  std::size_t vsa_tries = 10;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if(arg == "--quick") {
        mesh_names = quick_meshes;
      } else if((arg == "--meshes" || arg == "--output" || arg == "--csv" || arg == "--vsa-tries") && i + 1 < argc) {
        const std::string value = argv[++i];
        if(arg == "--meshes") mesh_names = split(value);
        else if(arg == "--output") output = value;
        else if(arg == "--csv") csv = value;
        else vsa_tries = (std::max)(std::size_t(1), std::size_t(std::stoul(value)));
      } else {
        throw std::invalid_argument(arg);
      }
    }
  } catch(const std::exception&) {
    std::cerr << "usage: " << argv[0]
              << " [--meshes a,b,c] [--quick] [--vsa-tries N] [--output FILE.md] [--csv FILE.csv]\n";
    return EXIT_FAILURE;
  }
  // On a shared machine the load tells how far the times can be trusted.
  std::string load_1, load_5, load_15;
  std::ifstream("/proc/loadavg") >> load_1 >> load_5 >> load_15;
  const std::string load_average = load_1 + " / " + load_5 + " / " + load_15 + " (1 / 5 / 15 min)";
  const auto run_start = std::chrono::steady_clock::now();

  std::vector<Row> rows;
  for(const std::string& name : mesh_names) {
    const std::string path = std::string(GSS_DATA_DIR) + "/" + name + ".off";
    Input in;
    in.name = name;
    if(!CGAL::IO::read_polygon_mesh(path, in.mesh) || is_empty(in.mesh) || !CGAL::is_triangle_mesh(in.mesh)) {
      std::cerr << "error: " << path << " is not a readable, non-empty triangle mesh\n";
      return EXIT_FAILURE;
    }
    const CGAL::Bbox_3 box = PMP::bbox(in.mesh);
    in.diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                            CGAL::square(box.zmax() - box.zmin()));
    in.samples = sample(in.mesh);
    in.tree.insert(faces(in.mesh).first, faces(in.mesh).second, in.mesh);
    in.tree.accelerate_distance_queries();
    std::cerr << name << ": " << num_vertices(in.mesh) << " vertices, " << num_faces(in.mesh) << " faces\n";
    for(std::size_t level = first_level; level <= last_level; ++level) {
      Row row;
      row.mesh = name;
      row.input_vertices = num_vertices(in.mesh);
      row.input_faces = num_faces(in.mesh);
      row.diagonal = in.diagonal;
      row.level = level;
      run_level(in, level, vsa_tries, row);
      rows.push_back(row);
    }
  }
  const double total_seconds = seconds_since(run_start);

  // The report, in Markdown.
  std::ostringstream md;
  md << "# Approximation quality against VSA and edge collapse\n\n"
     << "Produced by `benchmark/Gaussian_sphere_sampling/approximation_quality.cpp`.\n\n"
     << gss_benchmark::machine_lines()
     << "- Load average before the run: " << load_average << "; whole run " << fixed(total_seconds / 60, 1)
     << " min\n"
     << "- Ours: `CGAL::Gaussian_sphere_sampling::approximate_triangle_mesh`, `Sequential_tag`, "
        "`random_seed(0)`, levels " << first_level << " to " << last_level << "; iterations: calls of the visitor\n"
     << "- VSA: `CGAL::Surface_mesh_approximation::approximate_triangle_mesh`, `HIERARCHICAL` seeding, "
        "`number_of_iterations(30)`, other parameters by default; `max_number_of_proxies` searched (at most "
     << vsa_tries << " runs) until VSA's anchors are within " << fixed(100 * vertex_count_tolerance, 0)
     << " % of our vertex count, else the closest count\n"
     << "- GH and LT: `CGAL::Surface_mesh_simplification::edge_collapse` on a copy of the input `Surface_mesh`, "
        "with the cost and placement of `GarlandHeckbert_plane_policies<Mesh, K>` (what CGAL 5.5's deprecated "
        "`GarlandHeckbert_policies` names; default parameters) and of `LindstromTurk_cost` / "
        "`LindstromTurk_placement` (the defaults); stopped once `number_of_vertices()` is our vertex count, "
        "then `collect_garbage()`"
     << (GSS_HAS_GARLAND_HECKBERT ? "" : "; **GH not built**: CGAL's Garland-Heckbert policies need Eigen 3, "
                                         "which was not on the include path")
     << "\n"
     << "- Times: wall clock of one call of each function (for VSA: the run kept by the search; for GH: with the "
        "construction of the policies object)\n"
     << "- Hausdorff: `PMP::bounded_error_symmetric_Hausdorff_distance<" << distance_concurrency
     << ">`, error bound 1e-4 of the input's bounding-box diagonal. Mean: " << sample_size << " points sampled uniformly at random on each of the two "
        "meshes, distance to the other mesh by an AABB tree, mean of the two directions. "
        "Both in percent of the input's bounding-box diagonal.\n"
     << "- Output meshes: built by `PMP::polygon_soup_to_polygon_mesh`; a soup that is no polygon mesh is "
        "first oriented by `PMP::orient_polygon_soup`, and if that is not enough repaired by "
        "`PMP::repair_polygon_soup` (the notes say so)\n\n";

  md << "| mesh | level | ours: vertices | faces | iterations | Hausdorff % | mean % | s "
        "| VSA: vertices | proxies | Hausdorff % | mean % | s | ratio ours / VSA "
        "| GH: vertices | Hausdorff % | mean % | s | LT: vertices | Hausdorff % | mean % | s "
        "| ratio ours / GH | ratio ours / LT | notes |\n"
     << "|:-----|------:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:"
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:-----|\n";
  for(const Row& r : rows) {
    md << "| " << r.mesh << " (" << r.input_vertices << " v) | " << r.level << " | ";
    if(!r.error.empty()) {
      md << "- | - | - | - | - | - | - | - | - | - | - | - | - | - | - | - | - | - | - | - | - | - | "
         << notes(r) << " |\n";
      continue;
    }
    md << r.vertices << " | " << r.faces << " | " << r.iterations << " | " << fixed(r.errors.hausdorff, 3) << " | "
       << fixed(r.errors.mean(), 4) << " | " << fixed(r.seconds, 3) << " | " << r.vsa_vertices << " | "
       << r.vsa_proxies << " | " << fixed(r.vsa_errors.hausdorff, 3) << " | " << fixed(r.vsa_errors.mean(), 4)
       << " | " << fixed(r.vsa_seconds, 3) << " | " << (r.vsa_measured() ? fixed(r.ratio(), 2) : "-") << " | ";
    for(const Simplification* p : {&r.gh, &r.lt}) {
      if(p->run)
        md << p->vertices << " | " << fixed(p->errors.hausdorff, 3) << " | " << fixed(p->errors.mean(), 4) << " | "
           << fixed(p->seconds, 3) << " | ";
      else
        md << "- | - | - | - | ";
    }
    md << (r.gh.measured() ? fixed(r.ratio(r.gh), 2) : "-") << " | "
       << (r.lt.measured() ? fixed(r.ratio(r.lt), 2) : "-") << " | " << notes(r) << " |\n";
  }

  // The goal, per pair and per mesh.
  std::size_t pairs = 0, met = 0, same_size_pairs = 0, same_size_met = 0;
  std::size_t gh_pairs = 0, gh_beaten = 0, lt_pairs = 0, lt_beaten = 0;
  std::map<std::string, std::pair<std::size_t, std::size_t>> per_mesh;  // met, pairs
  std::vector<std::string> order;
  for(const Row& r : rows) {
    if(!per_mesh.count(r.mesh))
      order.push_back(r.mesh);
    auto& m = per_mesh[r.mesh];
    ++pairs;
    ++m.second;
    if(r.goal_met()) {
      ++met;
      ++m.first;
    }
    gh_pairs += r.gh.measured() ? 1 : 0;
    gh_beaten += r.beats(r.gh) ? 1 : 0;
    lt_pairs += r.lt.measured() ? 1 : 0;
    lt_beaten += r.beats(r.lt) ? 1 : 0;
    if(r.error.empty() && r.same_size()) {
      ++same_size_pairs;
      same_size_met += r.goal_met() ? 1 : 0;
    }
  }
  std::size_t meshes_met = 0;
  for(const auto& m : per_mesh)
    meshes_met += m.second.first == m.second.second ? 1 : 0;
  md << "\nGoal: **at our vertex count, a lower Hausdorff distance than CGAL's VSA given the same vertex count, "
        "on every mesh**. It holds for **" << met << " of " << pairs << "** mesh/level pairs, and at every level on "
     << meshes_met << " of " << per_mesh.size() << " meshes (";
  for(std::size_t i = 0; i < order.size(); ++i)
    md << (i ? ", " : "") << order[i] << " " << per_mesh[order[i]].first << "/" << per_mesh[order[i]].second;
  md << "): goal " << (met == pairs && pairs > 0 ? "met" : "not met") << ". Of the " << same_size_pairs
     << " pairs where VSA's vertex count is within " << fixed(100 * vertex_count_tolerance, 0)
     << " % of ours, it holds for " << same_size_met
     << "; in the others VSA has fewer vertices than ours, which favours ours. "
     << "Against the edge collapses at our vertex count, ours has the lower Hausdorff distance in **" << gh_beaten
     << " of " << gh_pairs << "** pairs against Garland-Heckbert and **" << lt_beaten << " of " << lt_pairs
     << "** against Lindstrom-Turk (out of " << pairs << " mesh/level pairs).\n";

  // The paper's Figure 8: vertex counts at levels 3, 2 and 1.
  const std::map<std::string, std::array<std::size_t, 3>> paper = {{"triceratops", {1650, 820, 202}},
                                                                   {"fandisk", {146, 69, 42}}};
  md << "\n## The paper's Figure 8\n\n"
     << "Vertex counts of the paper beside ours (levels 3, 2, 1), with the Hausdorff distance of ours.\n\n"
     << "| mesh | level | paper: vertices | ours: vertices | ours / paper | ours: Hausdorff % |\n"
     << "|:-----|------:|---:|---:|---:|---:|\n";
  for(const std::string name : {"triceratops", "fandisk"})
    for(std::size_t i = 0; i < 3; ++i) {
      const std::size_t level = 3 - i;
      const auto r = std::find_if(rows.begin(), rows.end(),
                                  [&](const Row& x) { return x.mesh == name && x.level == level; });
      md << "| " << name << " | " << level << " | " << paper.at(name)[i] << " | ";
      if(r == rows.end() || !r->error.empty())
        md << "- | - | - |\n";
      else
        md << r->vertices << " | " << fixed(double(r->vertices) / double(paper.at(name)[i]), 2) << " | "
           << fixed(r->errors.hausdorff, 3) << " |\n";
    }

  if(!gss_benchmark::publish_report(md.str(), output))
    return EXIT_FAILURE;
  if(!csv.empty()) {
    std::ofstream out(csv);
    out << "mesh,input_vertices,input_faces,bbox_diagonal,level,ours_vertices,ours_faces,ours_iterations,"
           "ours_seconds,ours_valid,ours_output,ours_hausdorff_pct,ours_mean_pct,ours_mean_input_to_output_pct,"
           "ours_mean_output_to_input_pct,vsa_proxies,vsa_vertices,vsa_faces,vsa_tries,vsa_seconds,"
           "vsa_search_seconds,vsa_manifold,vsa_output,vsa_hausdorff_pct,vsa_mean_pct,"
           "vsa_mean_input_to_output_pct,vsa_mean_output_to_input_pct,hausdorff_ratio_ours_vsa,goal_met";
    for(const std::string p : {"gh", "lt"}) {
      for(const char* c : {"vertices", "faces", "collapsed_edges", "seconds", "hausdorff_pct", "mean_pct",
                           "mean_input_to_output_pct", "mean_output_to_input_pct"})
        out << ',' << p << '_' << c;
      out << ",hausdorff_ratio_ours_" << p << ",ours_beats_" << p;
    }
    out << ",error\n";
    for(const Row& r : rows)
      out << csv_line(r);
    if(!out) {
      std::cerr << "error: cannot write " << csv << "\n";
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
