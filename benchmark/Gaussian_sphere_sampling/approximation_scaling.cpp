// Scaling of approximate_triangle_mesh() with the size of the input, and its
// speed against meshoptimizer's meshopt_simplify() driven to the same number
// of vertices.
//
// The inputs are bunny00.off Loop-subdivided 1, 2 and 3 times (about 0.3, 1.2
// and 4.8 million faces) and fandisk.off subdivided 3 times (about 0.83
// million faces). The goals: the time per input face is flat within 30% from
// the smallest to the largest bunny (linear growth), and the whole run on the
// 1.2 million face bunny is faster than meshopt_simplify() reaching the same
// number of vertices.
//
// Usage: approximation_scaling [--quick] [--output FILE.md]
//   --quick  only the bunny subdivided 1 and 2 times

#include "benchmark_machine.h"
#include "meshopt_peer.h"

#include <CGAL/Gaussian_sphere_sampling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/tags.h>

#include <sys/resource.h>
#ifdef __GLIBC__
#  include <malloc.h>
#endif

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
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace GSS = CGAL::Gaussian_sphere_sampling;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

namespace {

using namespace gss_benchmark;

const std::size_t levels[] = {3, 2};

// The value of the first "key: value" line of a /proc file starting with key.
double resident_memory_mib()
{
  return std::atof(gss_benchmark::first_value("/proc/self/status", "VmRSS").c_str()) / 1024.0;
}

struct Input
{
  std::string name;          // file name
  unsigned int steps = 0;    // Loop subdivision steps
  std::size_t vertices = 0, faces = 0;
  double subdivision_seconds = 0;
  double mesh_mib = 0;       // resident memory with the mesh loaded and subdivided
  double peak_mib = 0;       // ru_maxrss after the runs on this input
  bool peak_reset = false;   // whether the peak was reset before this input
  bool scaling = false;      // one of the bunnies of the scaling series
};

struct Run
{
  std::size_t input;         // into the inputs
  std::size_t level;
  bool parallel = false;
  std::vector<GSS::Approximation_iteration> iterations;
  std::size_t vertices = 0, faces = 0;
  bool valid = false;
  Times seconds;             // of the whole call

  // The last iteration removed no vertex (else the iterations hit their limit).
  bool converged() const
  {
    const std::size_t n = iterations.size();
    return n >= 2 && iterations[n - 1].vertices == iterations[n - 2].vertices;
  }
};

template <typename ConcurrencyTag>
Run approximate(const Mesh& mesh, std::size_t input, std::size_t level)
{
  Run run;
  run.input = input;
  run.level = level;
  run.parallel = std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value;
  GSS::Gauss_sphere<K>::epsilon(level);  // builds the hierarchy cached per level
  std::vector<Point_3> anchors;
  std::vector<std::array<std::size_t, 3>> triangles;
  const Stopwatch stopwatch;
  run.valid = GSS::approximate_triangle_mesh<ConcurrencyTag>(
    mesh, CGAL::parameters::gauss_sphere_level(level)
            .random_seed(0)
            .anchors(std::back_inserter(anchors))
            .triangles(std::back_inserter(triangles))
            .visitor([&](const GSS::Approximation_iteration& it) { run.iterations.push_back(it); }));
  run.seconds = stopwatch.elapsed();
  run.vertices = anchors.size();
  run.faces = triangles.size();
  std::cerr << "  ours, level " << level << (run.parallel ? ", Parallel_tag" : "") << ": " << run.vertices
            << " vertices, " << run.iterations.size() << " iterations, " << run.seconds.wall << " s\n";
  return run;
}

// meshopt_simplify() to the vertex count of `ours`, then `repeats` more runs
// at the closest target, of which the median times are compared.
struct Comparison
{
  std::string regime;
  Run ours;
  Meshopt_series calibration;
  std::vector<Meshopt_run> repeats;

  const Meshopt_run& meshopt() const { return calibration.closest(); }
  Times meshopt_seconds() const
  {
    std::vector<double> wall, cpu;
    for(const Meshopt_run& r : repeats) {
      wall.push_back(r.seconds.wall);
      cpu.push_back(r.seconds.cpu);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
  }
};

Comparison compare(const std::string& regime, const Run& ours, const Soup& soup, int repeats = 3)
{
  Comparison c{regime, ours, simplify_to(soup, ours.vertices), {}};
  for(int i = 0; i < repeats; ++i)
    c.repeats.push_back(simplify(soup, c.meshopt().target_index_count));
  return c;
}

template <typename T>
double sum_of(const Run& r, T GSS::Approximation_iteration::*field)
{
  double s = 0;
  for(const auto& it : r.iterations)
    s += it.*field;
  return s;
}

std::string fixed(double x, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

bool read_mesh(const std::string& path, Mesh& mesh)
{
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || is_empty(mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "error: " << path << " is not a readable, non-empty triangle mesh\n";
    return false;
  }
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  bool quick = false;
  std::string output;
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--quick") {
      quick = true;
    } else if(arg == "--output" && i + 1 < argc) {
      output = argv[++i];
    } else {
      std::cerr << "usage: " << argv[0] << " [--quick] [--output FILE.md]\n";
      return EXIT_FAILURE;
    }
  }
  // On a shared machine the load tells how far the times can be trusted.
  std::string load_1, load_5, load_15;
  std::ifstream("/proc/loadavg") >> load_1 >> load_5 >> load_15;
  const std::string load_average = load_1 + " / " + load_5 + " / " + load_15 + " (1 / 5 / 15 min)";

  struct Series
  {
    std::string name;
    std::vector<unsigned int> steps;
    bool scaling;
  };
  std::vector<Series> series = {{"bunny00.off", quick ? std::vector<unsigned int>{1, 2}
                                                      : std::vector<unsigned int>{1, 2, 3}, true}};
  if(!quick)
    series.push_back({"fandisk.off", {3}, false});
  const unsigned int comparison_steps = 2;  // the 1.2 million face bunny

  std::vector<Input> inputs;
  std::vector<Run> runs;
  std::vector<Comparison> comparisons;
  for(const Series& s : series) {
    Mesh mesh;
    if(!read_mesh(std::string(GSS_DATA_DIR) + "/" + s.name, mesh))
      return EXIT_FAILURE;
    unsigned int done = 0;
    double subdivision_seconds = 0;
    for(unsigned int steps : s.steps) {
      // Each step subdivides the previous input once more, so that one mesh at a time is kept.
      const Stopwatch stopwatch;
      CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(steps - done));
      subdivision_seconds += stopwatch.elapsed().wall;
      done = steps;
      Input in;
      in.name = s.name;
      in.steps = steps;
      in.scaling = s.scaling;
      in.vertices = num_vertices(mesh);
      in.faces = num_faces(mesh);
      in.subdivision_seconds = subdivision_seconds;
      in.mesh_mib = resident_memory_mib();
      in.peak_reset = reset_peak_memory();
      std::cerr << s.name << ", " << steps << " Loop steps: " << in.faces << " faces\n";
      const std::size_t id = inputs.size();
      inputs.push_back(in);
      for(std::size_t level : levels) {
        runs.push_back(approximate<CGAL::Sequential_tag>(mesh, id, level));
        if(s.scaling && steps == comparison_steps)  // side by side, to the vertex count just reached
          comparisons.push_back(compare("fresh", runs.back(), to_soup(mesh)));
      }
#ifdef CGAL_LINKED_WITH_TBB
      if(s.scaling && steps == comparison_steps)
        runs.push_back(approximate<CGAL::Parallel_tag>(mesh, id, levels[0]));
#endif
      inputs[id].peak_mib = gss_benchmark::peak_memory_mib();
    }
  }

  // The same comparison at the first level with memory reused. By default glibc
  // maps each block larger than its mmap threshold afresh and unmaps it on free,
  // so that each call pays the page faults of the first touch of its arrays,
  // expensive in virtual machines. With unmapping disabled and after one
  // warm-up call of each, the calls reuse pages already mapped, as in a
  // long-running application: what remains is the work of the algorithm.
#ifdef __GLIBC__
  {
    Mesh mesh;
    if(!read_mesh(std::string(GSS_DATA_DIR) + "/" + series.front().name, mesh))
      return EXIT_FAILURE;
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(comparison_steps));
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, (std::numeric_limits<int>::max)());
    std::cerr << "reused memory, " << num_faces(mesh) << " faces\n";
    const Soup soup = to_soup(mesh);
    std::size_t id = 0;
    while(!(inputs[id].scaling && inputs[id].steps == comparison_steps))
      ++id;
    approximate<CGAL::Sequential_tag>(mesh, id, levels[0]);  // warm-up
    // The calibration runs of meshopt_simplify() warm it up.
    comparisons.push_back(compare("reused", approximate<CGAL::Sequential_tag>(mesh, id, levels[0]), soup));
  }
#endif

  // The report, in Markdown.
  std::string end_1, end_5, end_15;
  std::ifstream("/proc/loadavg") >> end_1 >> end_5 >> end_15;
  std::ostringstream md;
  md << "# Scaling of the approximation\n\n"
     << "Produced by `benchmark/Gaussian_sphere_sampling/approximation_scaling.cpp`"
     << (quick ? " with `--quick`" : "") << ".\n\n"
     << gss_benchmark::machine_lines()
     << "- meshoptimizer " << MESHOPTIMIZER_VERSION / 1000 << "." << MESHOPTIMIZER_VERSION % 1000 / 10 << "\n"
     << "- Load average: " << load_average << " before the run, " << end_1 << " / " << end_5 << " / " << end_15
     << " after it; on a shared machine the wall-clock times vary with the load, the processor times less\n"
     << "- `approximate_triangle_mesh()` with `CGAL::Sequential_tag` unless noted, `random_seed(0)`, default "
        "`number_of_iterations`; one call per row. Memory: glibc's default regime unless noted, where each call "
        "maps its large arrays afresh and pays the page faults of their first touch, expensive in a virtual "
        "machine (see the classification throughput report)\n\n";

  md << "## Inputs\n\n"
     << "Peak memory: `getrusage` `ru_maxrss` after the runs on the input"
     << (inputs.empty() || inputs.front().peak_reset ? ", the peak reset (`/proc/self/clear_refs`) "
                                                       "once the input was subdivided, so that it is "
                                                       "the peak of the runs on this input alone"
                                                     : ", the peak of the process so far")
     << "; mesh alone: the resident memory before the runs.\n\n"
     << "| input | Loop steps | vertices | faces | subdivision: s | mesh alone: MiB | peak: MiB |\n"
     << "|:------|---:|---:|---:|---:|---:|---:|\n";
  for(const Input& in : inputs)
    md << "| `" << in.name << "` | " << in.steps << " | " << in.vertices << " | " << in.faces << " | "
       << fixed(in.subdivision_seconds, 1) << " | " << fixed(in.mesh_mib, 0) << " | " << fixed(in.peak_mib, 0)
       << " |\n";

  auto input_name = [&](const Run& r) {
    const Input& in = inputs[r.input];
    return in.name.substr(0, in.name.find('.')) + " x" + std::to_string(in.steps) +
           (r.parallel ? ", Parallel_tag" : "");
  };
  auto per_face = [&](const Run& r, double seconds) { return 1e6 * seconds / double(inputs[r.input].faces); };
  md << "\n## Ours: times and time per input face\n\n"
     << "First iteration: the visitor's seconds of iteration 1. Whole run: the call (the copy into the working "
        "mesh, the validity checks and the output included), wall clock and processor time; iterations alone: "
        "the sum of the visitor's seconds. Converged: the last iteration removed no vertex; *no* means that "
        "the iterations stopped at their limit.\n\n"
     << "| input | faces | level | iterations | converged | output vertices | output faces | valid "
        "| first iteration: s | iterations alone: s | whole run: s | whole run: CPU s "
        "| first iteration: us/face | whole run: us/face |\n"
     << "|:------|---:|---:|---:|:---|---:|---:|:---|---:|---:|---:|---:|---:|---:|\n";
  for(const Run& r : runs) {
    const double first = r.iterations.empty() ? 0 : r.iterations.front().seconds;
    md << "| " << input_name(r) << " | " << inputs[r.input].faces << " | " << r.level << " | " << r.iterations.size()
       << " | " << (r.converged() ? "yes" : "no") << " | " << r.vertices << " | " << r.faces << " | "
       << (r.valid ? "yes" : "NO") << " | " << fixed(first, 2) << " | "
       << fixed(sum_of(r, &GSS::Approximation_iteration::seconds), 2) << " | " << fixed(r.seconds.wall, 2) << " | "
       << fixed(r.seconds.cpu, 2) << " | " << fixed(per_face(r, first), 2) << " | "
       << fixed(per_face(r, r.seconds.wall), 2) << " |\n";
  }

  md << "\n## Ours: where the time goes\n\n"
     << "Seconds by stage as the visitor reports them, over all iterations and for the first: classification "
        "(mesh arrays, classification, feature edges), cleanup (partition cleanup of Figure 7 and feature "
        "vertices), triangulation (wiring, contraction and self-intersection repair); other: the rest of the "
        "iterations (garbage collection); setup and output: the whole run minus the iterations.\n\n"
     << "| input | level | all: classification | all: cleanup | all: triangulation | all: other "
        "| first: classification | first: cleanup | first: triangulation | setup and output |\n"
     << "|:------|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const Run& r : runs) {
    if(r.iterations.empty())
      continue;
    const double c = sum_of(r, &GSS::Approximation_iteration::seconds_classification);
    const double p = sum_of(r, &GSS::Approximation_iteration::seconds_cleanup);
    const double t = sum_of(r, &GSS::Approximation_iteration::seconds_triangulation);
    const double all = sum_of(r, &GSS::Approximation_iteration::seconds);
    const auto& first = r.iterations.front();
    md << "| " << input_name(r) << " | " << r.level << " | " << fixed(c, 2) << " | " << fixed(p, 2) << " | "
       << fixed(t, 2) << " | " << fixed(all - c - p - t, 2) << " | " << fixed(first.seconds_classification, 2)
       << " | " << fixed(first.seconds_cleanup, 2) << " | " << fixed(first.seconds_triangulation, 2) << " | "
       << fixed(r.seconds.wall - all, 2) << " |\n";
  }

  md << "\nThe vertices left by the first iteration: the feature vertices, those promoted to keep holes and "
        "polygons, those kept because no valid collapse removes them, and the rest: anchors added by the "
        "self-intersection repair (which keeps whole cells uncontracted) or where the flooding did not reach.\n\n"
     << "Repair rounds: the contractions redone to remove self-intersections, each from a copy of the "
        "iteration's input, in the first iteration and in all.\n\n"
     << "| input | level | input vertices | after iteration 1 | feature | promoted | kept | rest "
        "| repair rounds: first | repair rounds: all |\n"
     << "|:------|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const Run& r : runs) {
    if(r.iterations.empty() || r.parallel)
      continue;
    const auto& it = r.iterations.front();
    const std::size_t explained = it.feature_vertices + it.promoted_vertices + it.kept_vertices;
    md << "| " << input_name(r) << " | " << r.level << " | " << inputs[r.input].vertices << " | " << it.vertices
       << " | " << it.feature_vertices << " | " << it.promoted_vertices << " | " << it.kept_vertices << " | "
       << (it.vertices > explained ? it.vertices - explained : 0) << " | " << it.repair_rounds << " | "
       << std::size_t(sum_of(r, &GSS::Approximation_iteration::repair_rounds)) << " |\n";
  }

  md << "\nVertices after each iteration:\n\n";
  for(const Run& r : runs) {
    if(r.parallel)
      continue;
    md << "- " << input_name(r) << ", level " << r.level << ":";
    for(const auto& it : r.iterations)
      md << ' ' << it.vertices;
    md << "\n";
  }

  // Linearity over the bunny series, sequential runs.
  std::vector<std::size_t> series_inputs;
  for(std::size_t i = 0; i < inputs.size(); ++i)
    if(inputs[i].scaling)
      series_inputs.push_back(i);
  md << "\n## Goal: linear growth\n\n"
     << "Microseconds per input face on the bunny series, sequential; the goal is met when the largest input's "
        "time per face is within 30% of the smallest's (ratio between 0.77 and 1.3).\n\n"
     << "| level | measure |";
  for(std::size_t i : series_inputs)
    md << " " << inputs[i].faces << " faces |";
  md << " largest / smallest | met |\n|---:|:---|";
  for(std::size_t i = 0; i < series_inputs.size(); ++i)
    md << "---:|";
  md << "---:|:---|\n";
  for(std::size_t level : levels)
    for(const bool whole : {false, true}) {
      std::vector<double> us;
      for(std::size_t i : series_inputs)
        for(const Run& r : runs)
          if(r.input == i && r.level == level && !r.parallel && !r.iterations.empty())
            us.push_back(per_face(r, whole ? r.seconds.wall : r.iterations.front().seconds));
      if(us.size() != series_inputs.size() || us.size() < 2)
        continue;
      const double ratio = us.back() / us.front();
      md << "| " << level << " | " << (whole ? "whole run" : "first iteration") << " |";
      for(double u : us)
        md << " " << fixed(u, 2) << " |";
      md << " " << fixed(ratio, 2) << " | " << (ratio <= 1.3 && ratio >= 1 / 1.3 ? "yes" : "no") << " |\n";
    }

  md << "\n## Goal: faster than meshopt_simplify\n\n"
     << "On the bunny subdivided " << comparison_steps << " times, in one run: our whole run against "
     << "`meshopt_simplify()` (`target_error` 1, no option) to the same number of vertices (the vertices its "
        "output indexes, which `meshopt_optimizeVertexFetch()` would keep), the target index count rescaled by "
        "the ratio of the vertex counts until within 1%, then " << (comparisons.empty() ? 0 : comparisons.front().repeats.size())
     << " runs at that target, of which the median. Only the call of `meshopt_simplify()` is timed, not the "
        "conversion to its arrays. *Fresh*: the regime of the tables above; *reused*: unmapping disabled "
        "(`mallopt(M_MMAP_MAX, 0)`) and each timed call after a warm-up call, so that the page faults of the "
        "first touch are gone. The goal is met when the wall-clock ratio is below 1.\n\n"
     << "| memory | level | ours: vertices | ours: s | ours: CPU s | meshopt: target indices | meshopt: vertices "
        "| difference | meshopt: error | meshopt: s | meshopt: CPU s | ours / meshopt | CPU: ours / meshopt | met |\n"
     << "|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---|\n";
  for(const Comparison& c : comparisons) {
    const Meshopt_run& m = c.meshopt();
    const Times t = c.meshopt_seconds();
    const double ratio = c.ours.seconds.wall / t.wall;
    md << "| " << c.regime << " | " << c.ours.level << " | " << c.ours.vertices << " | "
       << fixed(c.ours.seconds.wall, 2) << " | " << fixed(c.ours.seconds.cpu, 2) << " | " << m.target_index_count
       << " | " << m.vertices << " | " << fixed(100 * relative_difference(m.vertices, c.ours.vertices), 1)
       << "% | " << fixed(m.error, 4) << " | " << fixed(t.wall, 2) << " | " << fixed(t.cpu, 2) << " | "
       << fixed(ratio, 2) << " | " << fixed(c.ours.seconds.cpu / t.cpu, 2) << " | " << (ratio < 1 ? "yes" : "no")
       << " |\n";
  }
  md << "\nAll meshopt runs (target indices: vertices, wall-clock seconds):\n\n";
  for(const Comparison& c : comparisons) {
    md << "- " << c.regime << ", level " << c.ours.level << ": calibration";
    for(const Meshopt_run& m : c.calibration.runs)
      md << " " << m.target_index_count << ": " << m.vertices << ", " << fixed(m.seconds.wall, 2) << " s;";
    md << " repeats";
    for(const Meshopt_run& m : c.repeats)
      md << " " << fixed(m.seconds.wall, 2) << " s";
    md << "\n";
  }

  if(!gss_benchmark::publish_report(md.str(), output))
    return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
