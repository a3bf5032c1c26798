// gsa: the command-line tool of the Gaussian_sphere_sampling package.
// Reads top to bottom: usage, one function per subcommand, main.

#include "gsa_io.h"
#include "gsa_measures.h"
#include "gsa_options.h"

#include <CGAL/Gaussian_sphere_sampling.h>
#include <CGAL/Real_timer.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#ifndef GSS_VERSION
#  error "GSS_VERSION, the project's version, is defined by the build"
#endif

namespace GSS = CGAL::Gaussian_sphere_sampling;
using namespace gsa;

namespace {

const char* usage_text =
  "gsa: surface approximation by Gaussian sphere sampling\n"
  "\n"
  "usage:\n"
  "  gsa approximate INPUT OUTPUT [--level L | --max-angle DEG] [--iterations N] [--seed S]\n"
  "                  [--vertices N] [--max-error D] [--no-flip]\n"
  "                  [--min-removed F] [--merge-single-faces] [--threads T] [--measure]\n"
  "                  [--stats FILE.json] [--patches FILE.ply] [--quiet]\n"
  "  gsa features INPUT OUTPUT.ply [--level L] [--seed S] [--quiet]\n"
  "  gsa persistence INPUT OUTPUT.ply [--level L] [--rotations N] [--seed S] [--quiet]\n"
  "  gsa distance A B [--quiet]\n"
  "  gsa COMMAND --help\n"
  "  gsa --version\n"
  "\n"
  "Meshes: .off .obj .ply .stl, read and written by extension; coordinates are\n"
  "written exactly (17 digits, binary PLY; STL holds floats). Inputs are repaired\n"
  "and the repairs reported on stderr: duplicated vertices merged (not those of a\n"
  "closed surface), faces that repeat a vertex removed (faces of zero area are\n"
  "kept), non-manifold vertices split, polygons triangulated, and faces\n"
  "reoriented so that the orientation is consistent and closed components face\n"
  "outward. An input whose faces all have zero area is refused.\n"
  "Outputs appear all together or not at all; a run that a signal ends\n"
  "(SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGXFSZ, ...; not SIGKILL) leaves none\n"
  "and ends as the signal ends it.\n"
  "Exit codes: 0 success, 1 bad arguments, 2 unreadable or unsuitable input,\n"
  "3 output not written, 4 the approximation is not a valid surface, 5 out of memory.\n";

const char* approximate_help =
  "gsa approximate INPUT OUTPUT [options]\n"
  "  Approximates INPUT (paper, Algorithm 1); the output's vertices are input vertices.\n"
  "  --level L        Gauss sphere subdivision level, 0..8 (default 2)\n"
  "  --max-angle DEG  instead of --level: the coarsest level whose epsilon is at most DEG, within\n"
  "                   1e-9 degrees (0 < DEG <= 90)\n"
  "  --iterations N   at most N iterations, 1..1000 (default: the library's cap, 100; it stops\n"
  "                   earlier when the vertex set converges, and says so when the cap stops it)\n"
  "  --min-removed F  the vertex set has converged after an iteration that removes fewer than\n"
  "                   this fraction of the vertices, 0 <= F < 1 (default 0.001; 0: until an\n"
  "                   iteration removes no vertex, as the paper)\n"
  "  --vertices N     the error-driven mode: the vertices that the paper's mode keeps at the\n"
  "                   level kept, in at most 8 iterations a level and without its test against the\n"
  "                   input (the skeleton: with --level, often more than the paper's mode\n"
  "                   gives there), the others chosen from the input by\n"
  "                   quadric-ordered collapses down to N vertices (without --level: level 2, or\n"
  "                   coarser until the skeleton has at most N/4 vertices, and of it only the\n"
  "                   vertices at a crease of the input, over 60 degrees; below what level 0\n"
  "                   allows, the skeleton is released so that N is reached)\n"
  "  --max-error D    the error-driven mode, up to an error D in the mesh's units (the root mean\n"
  "                   square distance to the planes of the merged input faces; not a Hausdorff bound),\n"
  "                   the skeleton as with --vertices; without --level, released where the bound\n"
  "                   refuses no collapse. With either, --iterations, --min-removed and\n"
  "                   --merge-single-faces act on the skeleton's iterations\n"
  "  --no-flip        no error-reducing edge flips after the triangulation (on by default)\n"
  "  --merge-single-faces  merges one-face partitions into their closest neighbour (a rule the\n"
  "                   paper does not have; brings the counts of its Figure 8 within 1.3 times)\n"
  "  --seed S         seed of the random orientations (default 0)\n"
  "  --threads T      threads of the parallel stages: classification, anchors,\n"
  "                   contraction, tests and flips (default 1)\n"
  "  --measure        measures the symmetric Hausdorff distance and the mean distance between\n"
  "                   INPUT and OUTPUT (percent of INPUT's bounding-box diagonal), printed and\n"
  "                   written to --stats; without it nothing is measured (it can take longer\n"
  "                   than the approximation). The Hausdorff distance is one attained, at most\n"
  "                   1e-4 of the diagonal below the true one, or the bound is printed\n"
  "  --stats F.json   writes counts, level, epsilon, seed, per-iteration vertices, seconds per\n"
  "                   stage, read_seconds, algorithm_seconds (the library call alone),\n"
  "                   write_seconds, measure_seconds (with --measure) and total_seconds\n"
  "  --patches F.ply  writes the output with faces coloured by partition\n"
  "  --quiet          no progress lines on stderr (repairs of the input are still reported)\n";

const char* features_help =
  "gsa features INPUT OUTPUT.ply [--level L] [--seed S] [--quiet]\n"
  "  Writes INPUT with faces coloured by partition, and OUTPUT.polylines.txt with one line\n"
  "  '2 x0 y0 z0 x1 y1 z1' per feature edge.\n";

const char* persistence_help =
  "gsa persistence INPUT OUTPUT.ply [--level L] [--rotations N] [--seed S] [--quiet]\n"
  "  Writes INPUT (as read, after the repairs reported) with the persistence of each vertex\n"
  "  (the fraction of N random orientations, 1 to 100000, default 100, in which it is a\n"
  "  feature vertex) as the vertex property 'persistence' and as colours (viridis: dark\n"
  "  blue 0, yellow 1). Unless --quiet, a progress line on stderr at most once a second and\n"
  "  after the last orientation.\n";

const char* distance_help =
  "gsa distance A B [--quiet]\n"
  "  Prints the symmetric Hausdorff distance and the mean distance between A and B, in\n"
  "  percent of the diagonal of A's bounding box, as --measure does. Meshes whose sizes\n"
  "  differ by more than 2^30 times, or farther apart than 2^30 times their size, are\n"
  "  refused (exit code 2).\n";

std::size_t level_option(const Arguments& args)
{
  return std::size_t(args.integer("--level", 2, 0, long(GSS::Gauss_sphere<K>::max_level)));
}

unsigned seed_option(const Arguments& args) { return unsigned(args.integer("--seed", 0, 0, UINT_MAX)); }

void require_positional(const Arguments& args, std::size_t n, const char* help)
{
  if(args.positional.size() != n)
    throw Usage_error(std::string("expected ") + std::to_string(n) + " file arguments\n" + help);
}

// What gsa says of the input's repairs, even with --quiet.
void note(const std::string& line) { std::cerr << "gsa: " << line << "\n"; }

std::string fixed_3(double x)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << x;
  return s.str();
}

// Reading a large mesh takes seconds: said before and after, unless quiet.
Mesh read_input(const std::string& path, bool quiet, double* seconds = nullptr)
{
  if(!quiet)
    std::cerr << "reading " << path << " ...\n";
  CGAL::Real_timer timer;
  timer.start();
  Mesh mesh = read_mesh(path, note);
  if(seconds)
    *seconds = timer.time();
  if(!quiet)
    std::cerr << "read " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces in "
              << fixed_3(timer.time()) << " s\n";
  return mesh;
}

int approximate(const Arguments& args)
{
  require_positional(args, 2, approximate_help);
  const std::string input = args.positional[0], output = args.positional[1];
  if(args.has("--level") && args.has("--max-angle"))
    throw Usage_error("give --level or --max-angle, not both");
  const std::size_t level = args.has("--max-angle") ? 0 : level_option(args);
  const double max_angle = args.has("--max-angle") ? args.number("--max-angle", 0, 90) : 0;
  // Checked here, before any work; used only when given (see below).
  const std::size_t iterations = std::size_t(args.integer("--iterations", 0, 1, 1000));
  const unsigned seed = seed_option(args);
  const std::string fraction = "a fraction from 0 to below 1";
  const double min_removed = args.has("--min-removed") ? args.number("--min-removed", -1, 1, fraction)
                                                       : GSS::internal::default_min_removed_fraction;
  if(!(min_removed >= 0 && min_removed < 1))
    throw Usage_error("--min-removed takes " + fraction + ", not '" + args.text("--min-removed") + "'");
  const long threads = args.integer("--threads", 1, 1, 256);
  const std::size_t target = std::size_t(args.integer("--vertices", 0, 3, LONG_MAX));
  const double max_error = args.has("--max-error") ? args.number("--max-error", 0, HUGE_VAL) : 0;
  const bool quiet = args.has("--quiet"), measure = args.has("--measure");
  const std::string stats_path = args.text("--stats"), patches_path = args.text("--patches");
  check_output_path("output", output, {{input, "the input file"}});
  if(!patches_path.empty()) {
    if(extension_of(patches_path) != ".ply")
      throw Usage_error("--patches needs a .ply file (its faces carry the partitions' colours)");
    check_output_path("--patches", patches_path, {{input, "the input file"}, {output, "the same file as OUTPUT"}});
  }
  if(!stats_path.empty()) {
    if(extension_of(stats_path) != ".json")
      throw Usage_error("--stats needs a .json file");
    // (through a link, --stats replaced the input: only the mesh outputs
    // were checked)
    std::vector<std::pair<std::string, std::string>> others{{input, "the input file"}, {output, "the same file as OUTPUT"}};
    if(!patches_path.empty())
      others.emplace_back(patches_path, "the same file as --patches");
    check_distinct_output("--stats", stats_path, others);
  }

  CGAL::Real_timer total;
  total.start();
  double read_seconds = 0;
  const Mesh mesh = read_input(input, quiet, &read_seconds);

  std::vector<GSS::Approximation_iteration> reports;
  auto visitor = [&](const GSS::Approximation_iteration& it) {
    reports.push_back(it);
    if(!quiet)
      std::cerr << "iteration " << it.iteration << ": " << it.vertices << " vertices, " << fixed_3(it.seconds)
                << " s\n";
  };
  const std::size_t used_level = max_angle > 0 ? GSS::internal::approximation_level<K>(
                                                   CGAL::parameters::max_normal_deviation(max_angle))
                                               : level;
  // (within the library's tolerance; the digits that tell them apart)
  if(max_angle > 0 && GSS::Gauss_sphere<K>::epsilon(used_level) > max_angle + GSS::internal::level_angle_tolerance)
    std::cerr << std::setprecision(12) << "gsa: notice: no level's epsilon is at most " << max_angle
              << " degrees: level " << used_level << ", the finest, is used (epsilon "
              << GSS::Gauss_sphere<K>::epsilon(used_level) << " degrees)\n" << std::setprecision(6);
  const auto np = CGAL::parameters::gauss_sphere_level(used_level).random_seed(seed).visitor(visitor)
                    .min_removed_fraction(min_removed)
                    .merge_single_face_partitions(args.has("--merge-single-faces"))
                    .flip_edges(!args.has("--no-flip"));
  Mesh out;
  bool valid = false;
  CGAL::Real_timer algorithm;
  auto run = [&](const auto& parameters) {
    algorithm.start();
#ifdef CGAL_LINKED_WITH_TBB
    if(threads > 1) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
      // (the workers' masks outlive it)
      const partial_files::Workers_hold_signals workers_hold_signals;
      valid = GSS::approximate_triangle_mesh_into<CGAL::Parallel_tag>(mesh, out, parameters);
    } else
#endif
      valid = GSS::approximate_triangle_mesh_into(mesh, out, parameters);
    algorithm.stop();
  };
  // Without --iterations the library's own cap applies, so that gsa and the
  // library stop alike. --vertices and --max-error switch the error-driven
  // mode on; without --level it chooses its level from the target.
  const bool error_driven = target > 0 || args.has("--max-error");
  const bool given_level = args.has("--level") || args.has("--max-angle");
  if(error_driven) {
    // (--iterations, --min-removed and --merge-single-faces act on the
    // skeleton's iterations, at most 8; they were dropped, without a word)
    const auto base = CGAL::parameters::random_seed(seed).visitor(visitor).flip_edges(!args.has("--no-flip"))
                        .min_removed_fraction(min_removed)
                        .merge_single_face_partitions(args.has("--merge-single-faces"))
                        .number_of_iterations(args.has("--iterations") ? iterations
                                                                       : GSS::internal::default_max_iterations);
    if(target > 0 && args.has("--max-error"))
      given_level ? run(base.gauss_sphere_level(used_level).target_number_of_vertices(target).max_error(max_error))
                  : run(base.target_number_of_vertices(target).max_error(max_error));
    else if(target > 0)
      given_level ? run(base.gauss_sphere_level(used_level).target_number_of_vertices(target))
                  : run(base.target_number_of_vertices(target));
    else
      // (with the level always given, --max-error 1e9 kept knot1's level-2
      // skeleton, 989 vertices, where the paper's mode gives 533)
      given_level ? run(base.gauss_sphere_level(used_level).max_error(max_error)) : run(base.max_error(max_error));
  } else if(args.has("--iterations")) {
    run(np.number_of_iterations(iterations));
  } else {
    run(np);
  }
  if(!valid)
    throw std::runtime_error("the approximation is not a valid 2-manifold surface");
  // The level the library used: in the error-driven mode without --level,
  // the skeleton's, chosen from the target (gsa said 2, the default).
  const std::size_t run_level = reports.empty() ? used_level : reports.back().level;
  const std::size_t skeleton_iterations = reports.empty() ? 0 : reports.back().skeleton_iterations;
  const bool converged = !reports.empty() && reports.back().converged;
  if(target >= num_vertices(mesh))
    std::cerr << "gsa: notice: --vertices " << target << " is not below the input's " << num_vertices(mesh)
              << " vertices: no vertex is removed\n";
  if(error_driven && !reports.empty() && reports.back().skeleton_released) {
    if(target > 0)
      std::cerr << "gsa: notice: with the Gauss sphere's skeleton kept, the collapses stopped above " << target
                << " vertices: the skeleton was released and the collapses redone from the input\n";
    else
      std::cerr << "gsa: notice: with the Gauss sphere's skeleton kept, --max-error refused no collapse: its "
                   "vertices were released to the quadric collapses\n";
  }
  // Where the collapses went on until faces crossed or pointed against the
  // input, the vertices that the repairs kept are in the output: the library
  // tried other targets and gives the count nearest to the target that it
  // found, which is not the nearest the surface allows (elephant-with-holes
  // to 400 keeps 419, to 500 500; with --max-error 0.2, fandisk keeps 6
  // vertices, with 0.3: 44): said so. The boundaries may hold vertices too:
  // what held which is not known.
  const bool repaired_collapses = error_driven && !reports.empty() && reports.back().repair_rounds > 0;
  if(error_driven && !reports.empty() && !reports.back().target_reached)
    std::cerr << "gsa: notice: " << reports.back().vertices << " vertices, not the " << target << " asked for: "
              << (repaired_collapses
                    ? "the collapses toward it made faces cross or point against the input, and the vertices kept to "
                      "repair them (with those that a skeleton kept or the boundaries hold) are in the output: the count nearest to "
                      "it that passes toward it and toward other targets left, another target may come nearer"
                    : given_level ? "the Gauss sphere's skeleton at this level allows no fewer (try a coarser --level, or none)"
                    : args.has("--max-error") ? "--max-error, the boundaries and the validity of the surface allow no fewer"
                                              : "the boundaries and the validity of the surface allow no fewer")
              << "\n";
  else if(repaired_collapses && target == 0 && reports.back().skeleton_released)
    std::cerr << "gsa: notice: the collapses, which --max-error did not stop, went on until faces crossed or pointed "
                 "against the input, and the vertices kept to repair them are in the output (a lower --max-error "
                 "may leave fewer)\n";
  // (The error-driven mode says why it stopped above its target, above.)
  if(!error_driven && num_vertices(out) == num_vertices(mesh))
    std::cerr << "gsa: notice: no vertex was removed: the validity checks refused every collapse (as on faces "
                 "thinner than the sliver bound, a sine of 1e-6, or on a mesh that has no vertex to spare)\n";
  if(!error_driven && !reports.empty() && !converged) {
    const std::size_t before = reports.size() > 1 ? reports[reports.size() - 2].vertices : num_vertices(mesh);
    std::cerr << "gsa: notice: stopped at the iteration cap (" << reports.size()
              << ") before the vertex set converged: the last iteration removed " << before - reports.back().vertices
              << " of " << before << " vertices; raise --iterations or --min-removed\n";
  }

  CGAL::Real_timer writing;
  writing.start();
  Outputs outputs;
  outputs.mesh(output, out);
  if(!patches_path.empty()) {
    Mesh patches = out;
    auto is_feature = patches.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
    GSS::detect_feature_edges(patches, is_feature, CGAL::parameters::gauss_sphere_level(run_level).random_seed(seed));
    color_partitions(patches, is_feature);
    patches.remove_property_map(is_feature);
    outputs.mesh(patches_path, patches);
  }
  writing.stop();

  Distances d{0, 0, 0};
  CGAL::Real_timer measuring;
  if(measure) {
    if(!quiet)
      std::cerr << "measuring the Hausdorff and mean distances ...\n";
    measuring.start();
    try {
      d = distances(mesh, out, input, "the output");
    } catch(const Input_error& e) {
      throw Input_error(std::string(e.what()) + "; nothing is written: run without --measure");
    }
    measuring.stop();
  }

  const double epsilon = GSS::Gauss_sphere<K>::epsilon(run_level);
  if(!stats_path.empty()) {
    std::ostringstream json;
    double classification = 0, cleanup = 0, triangulation = 0, repair = 0;
    json << "{\n  \"input\": {\"vertices\": " << num_vertices(mesh) << ", \"faces\": " << num_faces(mesh) << "},\n"
         << "  \"output\": {\"vertices\": " << num_vertices(out) << ", \"faces\": " << num_faces(out) << "},\n"
         << "  \"level\": " << run_level << ",\n  \"epsilon_degrees\": " << std::setprecision(17) << epsilon << ",\n"
         << "  \"seed\": " << seed << ",\n  \"converged\": " << (converged ? "true" : "false") << ",\n";
    if(error_driven && !reports.empty())
      json << "  \"target_reached\": " << (reports.back().target_reached ? "true" : "false")
           << ",\n  \"skeleton_released\": " << (reports.back().skeleton_released ? "true" : "false")
           << ",\n  \"skeleton_iterations\": " << reports.back().skeleton_iterations << ",\n";
    json << "  \"iterations\": [";
    for(std::size_t i = 0; i < reports.size(); ++i) {
      const auto& r = reports[i];
      classification += r.seconds_classification;
      cleanup += r.seconds_cleanup;
      triangulation += r.seconds_triangulation;
      repair += r.seconds_repair;
      json << (i ? ", " : "") << "{\"vertices\": " << r.vertices << ", \"faces\": " << r.faces
           << ", \"seconds\": " << r.seconds << "}";
    }
    // The stats file itself is written after these times are taken.
    json << "],\n  \"seconds\": {\"classification\": " << classification << ", \"cleanup\": " << cleanup
         << ", \"triangulation\": " << triangulation << ", \"repair\": " << repair << "},\n"
         << "  \"read_seconds\": " << read_seconds << ",\n  \"algorithm_seconds\": " << algorithm.time()
         << ",\n  \"write_seconds\": " << writing.time() << ",\n";
    if(measure)
      json << "  \"measure_seconds\": " << measuring.time() << ",\n";
    json << "  \"total_seconds\": " << total.time();
    if(measure)
      json << ",\n  \"hausdorff_percent_of_diagonal\": " << d.hausdorff_percent
           << ",\n  \"hausdorff_precision_percent_of_diagonal\": " << d.precision_percent
           << ",\n  \"mean_distance_percent_of_diagonal\": " << d.mean_percent;
    json << "\n}\n";
    writing.start();
    outputs.text(stats_path, json.str());
    writing.stop();
  }
  writing.start();
  outputs.commit();
  writing.stop();
  total.stop();

  std::cout << "input:      " << input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n"
            << "output:     " << output << ": " << num_vertices(out) << " vertices, " << num_faces(out) << " faces\n"
            << "level:      " << run_level << " (epsilon " << std::setprecision(4) << epsilon << " degrees), seed "
            << seed << (!error_driven ? "" : skeleton_iterations > 0 ? ", of the skeleton" : ", no skeleton (no crease)")
            << "\n";
  // The skeleton's iterations add up over the levels tried, at most 8 each
  // (fandisk to 8 vertices: 22, over levels 2, 1 and 0).
  if(error_driven && skeleton_iterations == 0)
    std::cout << "iterations: 0 (the input has no crease: no skeleton), then the quadric collapses\n";
  else if(error_driven)
    std::cout << "iterations: " << skeleton_iterations << " (of the paper's mode, for the skeleton, "
              << (given_level || run_level == GSS::internal::default_gauss_sphere_level
                    ? "at level " + std::to_string(run_level)
                    : "over levels " + std::to_string(GSS::internal::default_gauss_sphere_level) + " to " +
                        std::to_string(run_level) + ", at most 8 each")
              << "), then the quadric collapses\n";
  else
    std::cout << "iterations: " << reports.size() << "\n";
  if(measure)
    std::cout << "Hausdorff:  " << d.hausdorff_percent << " % of the diagonal (mean " << d.mean_percent << " %)"
              << within(d) << "\n";
  std::cout << "time:       " << total.time() << " s (read " << read_seconds << ", algorithm " << algorithm.time()
            << ", write " << writing.time();
  if(measure)
    std::cout << ", measure " << measuring.time();
  std::cout << ")\n";
  return success;
}

// The PLY output of features and persistence (their vertices and faces carry
// colours and values).
void check_ply_output(const std::string& command, const std::string& output)
{
  if(extension_of(output) == ".ply")
    return;
  if(extension_of("x" + fs::path(output).filename().string()) == ".ply")  // ".ply" alone: no name
    throw Usage_error(command + " writes a .ply file: '" + output + "' has no name before .ply");
  throw Usage_error(command + " writes a .ply file");
}

int features(const Arguments& args)
{
  require_positional(args, 2, features_help);
  const std::string input = args.positional[0], output = args.positional[1];
  check_ply_output("features", output);
  check_output_path("output", output, {{input, "the input file"}});
  // The options and the second output checked before the input is read.
  const std::size_t level = level_option(args);
  const unsigned seed = seed_option(args);
  const std::string polylines = (fs::path(output).parent_path() / fs::path(output).stem()).string() + ".polylines.txt";
  check_distinct_output("the polylines file", polylines, {{input, "the input file"}, {output, "the same file as OUTPUT"}});
  Mesh mesh = read_input(input, args.has("--quiet"));
  auto is_feature = mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  const std::size_t n =
    GSS::detect_feature_edges(mesh, is_feature, CGAL::parameters::gauss_sphere_level(level).random_seed(seed));
  const std::size_t partitions = color_partitions(mesh, is_feature);

  std::ostringstream lines;
  lines << std::setprecision(17);
  for(auto e : edges(mesh))
    if(get(is_feature, e))
      lines << "2 " << mesh.point(source(halfedge(e, mesh), mesh)) << ' ' << mesh.point(target(halfedge(e, mesh), mesh))
            << '\n';
  mesh.remove_property_map(is_feature);
  Outputs outputs;
  outputs.mesh(output, mesh);
  outputs.text(polylines, lines.str());
  outputs.commit();
  std::cout << input << ": " << n << " feature edges, " << partitions << " partitions\n"
            << "wrote " << output << " and " << polylines << "\n";
  return success;
}

int persistence(const Arguments& args)
{
  require_positional(args, 2, persistence_help);
  const std::string input = args.positional[0], output = args.positional[1];
  check_ply_output("persistence", output);
  check_output_path("output", output, {{input, "the input file"}});
  const std::size_t rotations = std::size_t(args.integer("--rotations", 100, 1, 100000));
  const std::size_t level = level_option(args);
  const unsigned seed = seed_option(args);
  const bool quiet = args.has("--quiet");
  Mesh mesh = read_input(input, quiet);
  auto edge_persistence = mesh.add_property_map<Mesh::Edge_index, double>("e:persistence", 0).first;
  auto vertex_persistence = mesh.add_property_map<Mesh::Vertex_index, double>("v:persistence", 0).first;
  // A progress line at most once a second, and after the last orientation:
  // a thousand orientations of a million faces take half a minute, silent
  // before.
  CGAL::Real_timer clock;
  clock.start();
  double said = 0;
  auto progress = [&](std::size_t done, std::size_t total) {
    if(quiet || (done < total && clock.time() < said + 1))
      return;
    said = clock.time();
    std::cerr << "orientation " << done << " of " << total << ", " << fixed_3(said) << " s\n";
  };
  GSS::compute_feature_persistence(mesh, edge_persistence, vertex_persistence,
                                   CGAL::parameters::gauss_sphere_level(level).random_seed(seed)
                                     .number_of_iterations(rotations).visitor(progress));
  mesh.remove_property_map(edge_persistence);
  auto color = mesh.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  std::size_t persistent = 0;
  for(auto v : vertices(mesh)) {
    put(color, v, perceptual_color(get(vertex_persistence, v)));
    persistent += get(vertex_persistence, v) >= 0.9;
  }
  Outputs outputs;
  outputs.mesh(output, mesh);
  outputs.commit();
  std::cout << input << ": " << persistent << " of " << num_vertices(mesh)
            << " vertices are feature vertices "
            << (rotations == 1 ? std::string("in the one orientation") : "in at least 90% of " + std::to_string(rotations) + " orientations")
            << "\n"
            << "wrote " << output << "\n";
  return success;
}

int distance(const Arguments& args)
{
  require_positional(args, 2, distance_help);
  const Mesh a = read_input(args.positional[0], args.has("--quiet"));
  const Mesh b = read_input(args.positional[1], args.has("--quiet"));
  // Meshes of sizes far apart: the distance is about the larger's size, and
  // the bounds of its measure, in units of the smaller's diagonal, overflow
  // (a ratio of 2^300 crashed the measure) or take minutes to tighten (2^70:
  // 64 s for two spheres of 1520 faces).
  const CGAL::Bbox_3 ba = PMP::bbox(a), bb = PMP::bbox(b);
  const double ea = largest_extent(ba), eb = largest_extent(bb);
  const int apart = ea > 0 && eb > 0 ? std::abs(std::ilogb(ea) - std::ilogb(eb)) : 0;
  if(apart > 30)
    throw Input_error(args.positional[0] + " and " + args.positional[1] + " differ in size by a factor of about 2^" +
                      std::to_string(apart) + ", more than 2^30: their distance is not measured");
  // Likewise meshes much farther apart than their sizes: the distances from
  // one to the other differ in digits that doubles do not hold, and CGAL's
  // tree compares them in exact arithmetic (spheres of diameter 2, 1e16
  // apart: 77 s).
  double gap = 0;
  for(int k = 0; k < 3; ++k)
    gap = (std::max)({gap, bb.min(k) - ba.max(k), ba.min(k) - bb.max(k)});
  if(gap > std::ldexp((std::max)(ea, eb), 30))
    throw Input_error(args.positional[0] + " and " + args.positional[1] +
                      " are farther apart than 2^30 times their size: their distance is not measured");
  const Distances d = distances(a, b, args.positional[0], args.positional[1]);
  std::cout << "Hausdorff: " << d.hausdorff_percent << " % of the diagonal of " << args.positional[0] << within(d) << "\n"
            << "mean:      " << d.mean_percent << " %\n";
  // The distances are this command's output (it said nothing, exit 0, into
  // a full disk or a closed standard output).
  errno = 0;
  if(!std::cout.flush())
    throw Output_error(std::string("cannot write the distances to the standard output") +
                       (errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : std::string()));
  return success;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << usage_text;
    return usage_error;
  }
  const std::string command = argv[1];
  if(command == "--help" || command == "-h") {
    std::cout << usage_text;
    return success;
  }
  if(command == "--version") {
    if(argc > 2) {
      std::cerr << "gsa: error: --version takes no argument, not '" << argv[2] << "'\n";
      return usage_error;
    }
    std::cout << "gsa " << GSS_VERSION << "\n";
    return success;
  }
  try {
    if(command == "approximate") {
      const Arguments args(argc, argv, 2, {"--quiet", "--measure", "--merge-single-faces", "--no-flip"},
                           {"--level", "--max-angle", "--iterations", "--min-removed", "--seed", "--threads", "--stats",
                            "--patches", "--vertices", "--max-error"});
      if(args.help) { std::cout << approximate_help; return success; }
      return approximate(args);
    }
    if(command == "features") {
      const Arguments args(argc, argv, 2, {"--quiet"}, {"--level", "--seed"});
      if(args.help) { std::cout << features_help; return success; }
      return features(args);
    }
    if(command == "persistence") {
      const Arguments args(argc, argv, 2, {"--quiet"}, {"--level", "--seed", "--rotations"});
      if(args.help) { std::cout << persistence_help; return success; }
      return persistence(args);
    }
    if(command == "distance") {
      const Arguments args(argc, argv, 2, {"--quiet"}, {});
      if(args.help) { std::cout << distance_help; return success; }
      return distance(args);
    }
    throw Usage_error("unknown command '" + command + "'\n" + usage_text);
  } catch(const Usage_error& e) {
    std::cerr << "gsa: error: " << e.what() << "\n";
    return usage_error;
  } catch(const Input_error& e) {
    std::cerr << "gsa: error: " << e.what() << "\n";
    return input_error;
  } catch(const Output_error& e) {
    std::cerr << "gsa: error: " << e.what() << "\n";
    return output_error;
  } catch(const std::invalid_argument& e) {
    std::cerr << "gsa: error: " << e.what() << "\n";
    return input_error;
  } catch(const std::bad_alloc&) {
    std::cerr << "gsa: error: out of memory\n";
    return memory_error;
  } catch(const std::exception& e) {
    std::cerr << "gsa: error: " << e.what() << "\n";
    return algorithm_error;
  }
}
