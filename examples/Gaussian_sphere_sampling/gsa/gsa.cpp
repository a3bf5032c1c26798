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

#include <climits>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace GSS = CGAL::Gaussian_sphere_sampling;
using namespace gsa;

namespace {

const char* usage_text =
  "gsa: surface approximation by Gaussian sphere sampling\n"
  "\n"
  "usage:\n"
  "  gsa approximate INPUT OUTPUT [--level L | --max-angle DEG] [--iterations N] [--seed S]\n"
  "                  [--threads T] [--stats FILE.json] [--patches FILE.ply] [--quiet]\n"
  "  gsa features INPUT OUTPUT.ply [--level L] [--seed S]\n"
  "  gsa persistence INPUT OUTPUT.ply [--level L] [--rotations N] [--seed S]\n"
  "  gsa distance A B\n"
  "  gsa COMMAND --help\n"
  "\n"
  "Meshes: .off .obj .ply .stl, read and written by extension; coordinates are\n"
  "written exactly (17 digits, binary PLY and STL).\n"
  "Exit codes: 0 success, 1 bad arguments, 2 unreadable or unsuitable input,\n"
  "3 output not written, 4 the approximation is not a valid surface.\n";

const char* approximate_help =
  "gsa approximate INPUT OUTPUT [options]\n"
  "  Approximates INPUT (paper, Algorithm 1); the output's vertices are input vertices.\n"
  "  --level L        Gauss sphere subdivision level, 0..8 (default 2)\n"
  "  --max-angle DEG  instead of --level: the coarsest level whose epsilon is at most DEG (0 < DEG <= 90)\n"
  "  --iterations N   at most N iterations, 1..1000 (default 32; stops when the vertex set converges)\n"
  "  --seed S         seed of the random orientations (default 0)\n"
  "  --threads T      threads for the classification (default 1)\n"
  "  --stats F.json   writes counts, level, epsilon, seed, per-iteration vertices and seconds per stage\n"
  "  --patches F.ply  writes the output with faces coloured by partition\n"
  "  --quiet          no progress lines on stderr\n";

const char* features_help =
  "gsa features INPUT OUTPUT.ply [--level L] [--seed S]\n"
  "  Writes INPUT with faces coloured by partition, and OUTPUT.polylines.txt with one line\n"
  "  '2 x0 y0 z0 x1 y1 z1' per feature edge.\n";

const char* persistence_help =
  "gsa persistence INPUT OUTPUT.ply [--level L] [--rotations N] [--seed S]\n"
  "  Writes INPUT with the persistence of each vertex (the fraction of N random orientations,\n"
  "  default 100, in which it is a feature vertex) as the vertex property 'persistence' and\n"
  "  as colours (viridis: dark blue 0, yellow 1).\n";

const char* distance_help =
  "gsa distance A B\n"
  "  Prints the symmetric Hausdorff distance and the mean distance between A and B, in\n"
  "  percent of the diagonal of A's bounding box.\n";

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

int approximate(const Arguments& args)
{
  require_positional(args, 2, approximate_help);
  const std::string input = args.positional[0], output = args.positional[1];
  if(args.has("--level") && args.has("--max-angle"))
    throw Usage_error("give --level or --max-angle, not both");
  const std::size_t level = args.has("--max-angle") ? 0 : level_option(args);
  const double max_angle = args.has("--max-angle") ? args.number("--max-angle", 0, 90) : 0;
  const std::size_t iterations = std::size_t(args.integer("--iterations", 32, 1, 1000));
  const unsigned seed = seed_option(args);
  const long threads = args.integer("--threads", 1, 1, 256);
  const bool quiet = args.has("--quiet");
  const std::string stats_path = args.text("--stats"), patches_path = args.text("--patches");
  check_output_path(output, {input});
  if(!patches_path.empty())
    check_output_path(patches_path, {input, output});
  if(!stats_path.empty() && extension_of(stats_path) != ".json")
    throw Usage_error("--stats needs a .json file");

  CGAL::Real_timer timer;
  timer.start();
  const Mesh mesh = read_mesh(input, note);

  std::vector<GSS::Approximation_iteration> reports;
  auto visitor = [&](const GSS::Approximation_iteration& it) {
    reports.push_back(it);
    if(!quiet)
      std::cerr << "iteration " << it.iteration << ": " << it.vertices << " vertices, " << std::fixed
                << std::setprecision(3) << it.seconds << " s\n" << std::defaultfloat;
  };
  auto np = CGAL::parameters::number_of_iterations(iterations).random_seed(seed)
              .visitor(visitor);
  const std::size_t used_level = max_angle > 0 ? GSS::internal::approximation_level<K>(
                                                   CGAL::parameters::max_normal_deviation(max_angle))
                                               : level;
  Mesh out;
  bool valid = false;
#ifdef CGAL_LINKED_WITH_TBB
  if(threads > 1) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    valid = GSS::approximate_triangle_mesh_into<CGAL::Parallel_tag>(mesh, out, np.gauss_sphere_level(used_level));
  } else
#endif
    valid = GSS::approximate_triangle_mesh_into(mesh, out, np.gauss_sphere_level(used_level));
  const double seconds = timer.time();
  if(!valid)
    throw std::runtime_error("the approximation is not a valid 2-manifold surface");

  write_mesh(output, out);
  const Distances d = distances(mesh, out);

  const double epsilon = GSS::Gauss_sphere<K>::epsilon(used_level);
  std::cout << "input:      " << input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n"
            << "output:     " << output << ": " << num_vertices(out) << " vertices, " << num_faces(out) << " faces\n"
            << "level:      " << used_level << " (epsilon " << std::setprecision(4) << epsilon << " degrees), seed "
            << seed << "\n"
            << "iterations: " << reports.size() << "\n"
            << "Hausdorff:  " << d.hausdorff_percent << " % of the diagonal (mean " << d.mean_percent << " %)\n"
            << "time:       " << seconds << " s\n";

  if(!patches_path.empty()) {
    Mesh patches = out;
    auto is_feature = patches.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
    GSS::detect_feature_edges(patches, is_feature, CGAL::parameters::gauss_sphere_level(used_level).random_seed(seed));
    color_partitions(patches, is_feature);
    patches.remove_property_map(is_feature);
    write_mesh(patches_path, patches);
  }
  if(!stats_path.empty()) {
    std::ostringstream json;
    double classification = 0, cleanup = 0, triangulation = 0;
    json << "{\n  \"input\": {\"vertices\": " << num_vertices(mesh) << ", \"faces\": " << num_faces(mesh) << "},\n"
         << "  \"output\": {\"vertices\": " << num_vertices(out) << ", \"faces\": " << num_faces(out) << "},\n"
         << "  \"level\": " << used_level << ",\n  \"epsilon_degrees\": " << std::setprecision(17) << epsilon << ",\n"
         << "  \"seed\": " << seed << ",\n  \"iterations\": [";
    for(std::size_t i = 0; i < reports.size(); ++i) {
      const auto& r = reports[i];
      classification += r.seconds_classification;
      cleanup += r.seconds_cleanup;
      triangulation += r.seconds_triangulation;
      json << (i ? ", " : "") << "{\"vertices\": " << r.vertices << ", \"faces\": " << r.faces
           << ", \"seconds\": " << r.seconds << "}";
    }
    json << "],\n  \"seconds\": {\"total\": " << seconds << ", \"classification\": " << classification
         << ", \"cleanup\": " << cleanup << ", \"triangulation\": " << triangulation << "},\n"
         << "  \"hausdorff_percent_of_diagonal\": " << d.hausdorff_percent
         << ",\n  \"mean_distance_percent_of_diagonal\": " << d.mean_percent << "\n}\n";
    write_text(stats_path, json.str());
  }
  return success;
}

int features(const Arguments& args)
{
  require_positional(args, 2, features_help);
  const std::string input = args.positional[0], output = args.positional[1];
  if(extension_of(output) != ".ply")
    throw Usage_error("features writes a .ply file");
  check_output_path(output, {input});
  Mesh mesh = read_mesh(input, note);
  auto is_feature = mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  const std::size_t n = GSS::detect_feature_edges(
    mesh, is_feature, CGAL::parameters::gauss_sphere_level(level_option(args)).random_seed(seed_option(args)));
  const std::size_t partitions = color_partitions(mesh, is_feature);

  const std::string polylines = (fs::path(output).parent_path() / fs::path(output).stem()).string() + ".polylines.txt";
  std::ostringstream lines;
  lines << std::setprecision(17);
  for(auto e : edges(mesh))
    if(get(is_feature, e))
      lines << "2 " << mesh.point(source(halfedge(e, mesh), mesh)) << ' ' << mesh.point(target(halfedge(e, mesh), mesh))
            << '\n';
  mesh.remove_property_map(is_feature);
  write_mesh(output, mesh);
  write_text(polylines, lines.str());
  std::cout << input << ": " << n << " feature edges, " << partitions << " partitions\n"
            << "wrote " << output << " and " << polylines << "\n";
  return success;
}

int persistence(const Arguments& args)
{
  require_positional(args, 2, persistence_help);
  const std::string input = args.positional[0], output = args.positional[1];
  if(extension_of(output) != ".ply")
    throw Usage_error("persistence writes a .ply file");
  check_output_path(output, {input});
  const std::size_t rotations = std::size_t(args.integer("--rotations", 100, 1, 100000));
  Mesh mesh = read_mesh(input, note);
  auto edge_persistence = mesh.add_property_map<Mesh::Edge_index, double>("e:persistence", 0).first;
  auto vertex_persistence = mesh.add_property_map<Mesh::Vertex_index, double>("v:persistence", 0).first;
  GSS::compute_feature_persistence(mesh, edge_persistence, vertex_persistence,
                                   CGAL::parameters::gauss_sphere_level(level_option(args))
                                     .random_seed(seed_option(args)).number_of_iterations(rotations));
  mesh.remove_property_map(edge_persistence);
  auto color = mesh.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
  std::size_t persistent = 0;
  for(auto v : vertices(mesh)) {
    put(color, v, perceptual_color(get(vertex_persistence, v)));
    persistent += get(vertex_persistence, v) >= 0.9;
  }
  write_mesh(output, mesh);
  std::cout << input << ": " << persistent << " of " << num_vertices(mesh)
            << " vertices are feature vertices in at least 90% of " << rotations << " orientations\n"
            << "wrote " << output << "\n";
  return success;
}

int distance(const Arguments& args)
{
  require_positional(args, 2, distance_help);
  const Mesh a = read_mesh(args.positional[0], note);
  const Mesh b = read_mesh(args.positional[1], note);
  const Distances d = distances(a, b);
  std::cout << "Hausdorff: " << d.hausdorff_percent << " % of the diagonal of " << args.positional[0] << "\n"
            << "mean:      " << d.mean_percent << " %\n";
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
  try {
    if(command == "approximate") {
      const Arguments args(argc, argv, 2, {"--quiet"},
                           {"--level", "--max-angle", "--iterations", "--seed", "--threads", "--stats", "--patches"});
      if(args.help) { std::cout << approximate_help; return success; }
      return approximate(args);
    }
    if(command == "features") {
      const Arguments args(argc, argv, 2, {}, {"--level", "--seed"});
      if(args.help) { std::cout << features_help; return success; }
      return features(args);
    }
    if(command == "persistence") {
      const Arguments args(argc, argv, 2, {}, {"--level", "--seed", "--rotations"});
      if(args.help) { std::cout << persistence_help; return success; }
      return persistence(args);
    }
    if(command == "distance") {
      const Arguments args(argc, argv, 2, {}, {});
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
  } catch(const std::exception& e) {
    std::cerr << "gsa: error: " << e.what() << "\n";
    return algorithm_error;
  }
}
