// Throughput of face classification on a mesh of at least a million faces,
// against the cost of computing the face normals alone: the floor that any
// classification has to pay. The goal is that classification costs at most
// twice as much.
//
// Usage: classification_throughput [mesh] [--faces N] [--runs N] [--output FILE.md]

#include "benchmark_machine.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/tags.h>

// After the mesh headers: internal/Mesh_arrays.h calls CGAL::faces() and
// CGAL::edges() qualified, which finds only the overloads declared before it.
#include <CGAL/Gaussian_sphere_sampling/detect_feature_edges.h>
#include <CGAL/Gaussian_sphere_sampling/internal/classify_faces.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Mesh_arrays.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parallel_for.h>

#include <sys/resource.h>
#ifdef __GLIBC__
#  include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace GSS = CGAL::Gaussian_sphere_sampling;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;

namespace {

// The floor: the traversal internal::make_mesh_arrays() does for the normals,
// into a fresh vector as there, without the degeneracy test.
template <typename ConcurrencyTag>
std::vector<Vector_3> face_normals(const Mesh& mesh, const std::vector<Mesh::Face_index>& faces)
{
  const auto vpm = get(CGAL::vertex_point, mesh);
  std::vector<Vector_3> normals(faces.size());
  GSS::internal::for_each_index<ConcurrencyTag>(faces.size(), [&](std::size_t i) {
    const halfedge_descriptor h = halfedge(faces[i], mesh);
    const Point_3& p = get(vpm, source(h, mesh));
    normals[i] = CGAL::cross_product(get(vpm, target(h, mesh)) - p,
                                     get(vpm, target(next(h, mesh), mesh)) - p);
  });
  return normals;
}

// Median wall-clock seconds of `runs` calls of f, after one warm-up call that
// pages the mesh in and builds the Gauss sphere hierarchy cached per level.
template <typename F>
double median_seconds(int runs, const F& f)
{
  f();
  std::vector<double> seconds;
  for(int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    f();
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

typedef Mesh::Property_map<edge_descriptor, bool> Edge_map;

struct Row
{
  std::string step;
  std::string level;
  double seconds;
  std::string note;
};

// Every measurement once, in a fixed order: the rows of two calls match.
std::vector<Row> run_suite(const Mesh& mesh, Edge_map edge_map, int runs)
{
  const std::vector<Mesh::Face_index> face_list(faces(mesh).begin(), faces(mesh).end());
  const auto vpm = get(CGAL::vertex_point, mesh);
  const auto vim = get(CGAL::vertex_index, mesh);
  const auto fim = get(CGAL::face_index, mesh);

  std::vector<Row> rows;
  auto measure = [&](const std::string& step, const std::string& level, const auto& f) {
    rows.push_back({step, level, median_seconds(runs, f), ""});
    std::cerr << "  " << step << ", level " << level << ": " << rows.back().seconds << " s\n";
  };

  std::vector<Vector_3> normals;
  measure("(a) face normals", "-", [&] { normals = face_normals<CGAL::Sequential_tag>(mesh, face_list); });
  measure("(a) face normals, Parallel_tag", "-", [&] {
    normals = face_normals<CGAL::Parallel_tag>(mesh, face_list);
  });
  auto arrays = GSS::internal::make_mesh_arrays<CGAL::Sequential_tag>(mesh, vpm, vim, fim, K());
  measure("(d) make_mesh_arrays", "-", [&] {
    arrays = GSS::internal::make_mesh_arrays<CGAL::Sequential_tag>(mesh, vpm, vim, fim, K());
  });
  rows.back().note = std::to_string(arrays.degenerate_faces.size()) + " degenerate faces";

  for(std::size_t L = 1; L <= 4; ++L) {
    const std::string level = std::to_string(L);
    // The orientation that detect_feature_edges() draws by default (random_seed 0).
    CGAL::Random rng(0);
    const GSS::Gauss_sphere<K> sphere(L, rng);
    std::vector<std::size_t> pierced;
    measure("(d) classify_faces", level, [&] {
      std::vector<std::size_t> p;
      GSS::internal::classify_faces<CGAL::Sequential_tag>(arrays, sphere, p);
      pierced.swap(p);
    });
    std::vector<char> is_feature;
    std::vector<std::size_t> degree;
    std::size_t marked = 0, sequential = 0, parallel = 0;
    measure("(d) mark_feature_edges", level, [&] {
      marked = GSS::internal::mark_feature_edges(arrays, pierced, is_feature, degree);
    });
    const auto np = CGAL::parameters::gauss_sphere_level(L);
    measure("(b) detect_feature_edges", level, [&] {
      sequential = GSS::detect_feature_edges(mesh, edge_map, np);
    });
    rows.back().note = std::to_string(sequential) + " feature edges";
    measure("(c) detect_feature_edges, Parallel_tag", level, [&] {
      parallel = GSS::detect_feature_edges<CGAL::Parallel_tag>(mesh, edge_map, np);
    });
    rows.back().note = parallel == sequential && marked == sequential ? "same result as (b)"
                                                                       : "RESULT DIFFERS FROM (b)";
  }
  return rows;
}

double find_seconds(const std::vector<Row>& rows, const std::string& step, const std::string& level)
{
  for(const Row& r : rows)
    if(r.step == step && r.level == level)
      return r.seconds;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::string filename = GSS_DATA_DIR "/fandisk.off", output;
  std::size_t target_faces = 1000000;
  int runs = 5;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if((arg == "--faces" || arg == "--runs" || arg == "--output") && i + 1 < argc) {
        const std::string value = argv[++i];
        if(arg == "--faces") target_faces = std::stoul(value);
        else if(arg == "--runs") runs = (std::max)(1, std::stoi(value));
        else output = value;
      } else if(arg.compare(0, 2, "--") == 0) {
        throw std::invalid_argument(arg);
      } else {
        filename = arg;
      }
    }
  } catch(const std::exception&) {
    std::cerr << "usage: " << argv[0] << " [mesh] [--faces N] [--runs N] [--output FILE.md]\n";
    return EXIT_FAILURE;
  }
  // On a shared machine the load tells how far the times can be trusted.
  std::string load_1, load_5, load_15;
  std::ifstream("/proc/loadavg") >> load_1 >> load_5 >> load_15;
  const std::string load_average = load_1 + " / " + load_5 + " / " + load_15 + " (1 / 5 / 15 min)";

  Mesh mesh;
  if(!std::ifstream(filename)) {
    std::cerr << "error: cannot open mesh file " << filename << "\n";
    return EXIT_FAILURE;
  }
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || num_faces(mesh) == 0 || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "error: " << filename << " is not a readable non-empty triangle mesh\n";
    return EXIT_FAILURE;
  }
  const std::size_t input_faces = num_faces(mesh);
  // Each Loop iteration multiplies the number of faces by 4.
  unsigned int iterations = 0;
  for(std::size_t f = input_faces; f < target_faces; f *= 4)
    ++iterations;
  if(iterations > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(iterations));
  const std::size_t n = num_faces(mesh);
  const double mesh_memory = gss_benchmark::peak_memory_mib();
  std::cerr << filename << ": " << input_faces << " faces, " << iterations << " Loop iterations, "
            << n << " faces\n";
  const Edge_map edge_map = mesh.add_property_map<edge_descriptor, bool>("e:gss_is_feature", false).first;

  // Two memory regimes. By default glibc maps each block larger than its mmap
  // threshold (32 MiB at most) afresh and unmaps it on free, so that every call
  // pays the page faults of the first touch of its arrays, expensive in virtual
  // machines. With unmapping disabled the calls reuse pages already mapped, as
  // in a long-running application: what remains is the work of the algorithm.
  std::cerr << "fresh memory\n";
  const std::vector<Row> fresh = run_suite(mesh, edge_map, runs);
  std::vector<Row> reused;
#ifdef __GLIBC__
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, (std::numeric_limits<int>::max)());
  std::cerr << "reused memory\n";
  reused = run_suite(mesh, edge_map, runs);
#endif

  // The report, in Markdown.
  std::ostringstream md;
  md << std::fixed;
  md << "# Classification throughput\n\n"
     << "Produced by `benchmark/Gaussian_sphere_sampling/classification_throughput.cpp`.\n\n"
     << gss_benchmark::machine_lines()
     << "- Mesh: `" << filename.substr(filename.find_last_of('/') + 1) << "`, " << input_faces
     << " faces, " << iterations << " Loop subdivision iterations: **" << n << " faces**, "
     << num_edges(mesh) << " edges, " << num_vertices(mesh) << " vertices\n"
     << "- Times: median of " << runs << " runs after one warm-up run, wall clock; "
     << "load average before the run: " << load_average << "\n"
     << "- Peak memory (getrusage ru_maxrss): " << std::setprecision(0) << mesh_memory
     << " MiB after loading and subdividing, " << gss_benchmark::peak_memory_mib() << " MiB at the end\n\n"
     << "*Fresh memory*: glibc's default, every call maps its large arrays afresh and pays "
        "the page faults of their first touch. *Reused memory*: unmapping disabled "
        "(`mallopt(M_MMAP_MAX, 0)`), the calls reuse pages already mapped. "
        "Ratio: time of the step over the time of (a), the sequential face normals, "
        "in the same regime.\n\n";

  const bool both = !reused.empty();
  md << "| step | level | fresh: ms | fresh: Mfaces/s | fresh: ratio |"
     << (both ? " reused: ms | reused: Mfaces/s | reused: ratio |" : "") << " note |\n"
     << "|:-----|------:|---:|---:|---:|" << (both ? "---:|---:|---:|" : "") << ":-----|\n";
  auto cells = [&](double seconds, double floor) {
    std::ostringstream c;
    c << std::fixed << std::setprecision(1) << 1e3 * seconds << " | " << std::setprecision(2)
      << n / seconds / 1e6 << " | " << seconds / floor << " |";
    return c.str();
  };
  for(std::size_t i = 0; i < fresh.size(); ++i)
    md << "| " << fresh[i].step << " | " << fresh[i].level << " | "
       << cells(fresh[i].seconds, fresh.front().seconds) << " "
       << (both ? cells(reused[i].seconds, reused.front().seconds) + " " : "") << fresh[i].note << " |\n";

  md << "\nGoal: **classification costs at most twice the face normals**: "
        "(b) `detect_feature_edges`, sequential, at most 2 x (a).\n\n"
     << "| level | fresh: (b) / (a) | met |" << (both ? " reused: (b) / (a) | met |" : "") << "\n"
     << "|------:|---:|:---|" << (both ? "---:|:---|" : "") << "\n";
  auto goal = [&](const std::vector<Row>& rows, const std::string& level) {
    const double ratio = find_seconds(rows, "(b) detect_feature_edges", level) / rows.front().seconds;
    std::ostringstream c;
    c << std::fixed << std::setprecision(2) << ratio << " | " << (ratio <= 2 ? "yes" : "no") << " |";
    return c.str();
  };
  for(const std::string level : {"1", "2", "3", "4"})
    md << "| " << level << " | " << goal(fresh, level) << (both ? " " + goal(reused, level) : "") << "\n";

  if(!gss_benchmark::publish_report(md.str(), output))
    return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
