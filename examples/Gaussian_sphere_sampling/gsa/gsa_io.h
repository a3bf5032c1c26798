// Mesh input and output of gsa: every format CGAL reads by extension, checked
// and repaired with CGAL's polygon-soup functions before any algorithm runs,
// and written through a temporary file so that no partial output is left.

#ifndef GSA_IO_H
#define GSA_IO_H

#include "gsa_options.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

namespace gsa {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
namespace fs = std::filesystem;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Input_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Output_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

inline std::string extension_of(const std::string& path)
{
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

inline void check_mesh_extension(const std::string& path, const char* role)
{
  const std::string e = extension_of(path);
  if(e != ".off" && e != ".obj" && e != ".ply" && e != ".stl")
    throw Usage_error(std::string(role) + " '" + path + "' has extension '" + e +
                      "': use .off, .obj, .ply or .stl");
}

// Coordinates beyond this magnitude would overflow the squared lengths and
// cross products that the algorithms compute in double precision.
constexpr double largest_coordinate = 1e150;

// Reads `path` as a triangle mesh; `note` receives one line per repair made.
inline Mesh read_mesh(const std::string& path, const std::function<void(const std::string&)>& note)
{
  check_mesh_extension(path, "input");
  std::error_code ec;
  if(!fs::exists(path, ec))
    throw Input_error(path + ": no such file");
  if(!fs::is_regular_file(path, ec))
    throw Input_error(path + ": not a regular file");
  if(fs::file_size(path, ec) == 0)
    throw Input_error(path + ": empty file");

  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool read = false;
  try {
    read = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch(const std::exception&) {
    read = false;
  }
  if(!read)
    throw Input_error(path + ": not a valid " + extension_of(path).substr(1) + " mesh (cannot parse it)");
  if(polygons.empty())
    throw Input_error(path + ": has " + std::to_string(points.size()) + " points and no faces");
  for(const auto& polygon : polygons)
    for(std::size_t i : polygon)
      if(i >= points.size())
        throw Input_error(path + ": a face uses vertex " + std::to_string(i) + " of only " +
                          std::to_string(points.size()));
  for(const Point_3& p : points)
    for(int c = 0; c < 3; ++c) {
      if(!std::isfinite(p[c]))
        throw Input_error(path + ": a vertex has a coordinate that is not a finite number");
      if(std::abs(p[c]) > largest_coordinate)
        throw Input_error(path + ": a coordinate exceeds 1e150 in magnitude, too large for double precision geometry");
    }

  const std::size_t points_before = points.size(), polygons_before = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  if(points.size() != points_before || polygons.size() != polygons_before)
    note("repaired: " + std::to_string(points_before - points.size()) +
         " duplicated or isolated vertices merged or removed, " + std::to_string(polygons_before - polygons.size()) +
         " degenerate or duplicated faces removed");
  if(polygons.empty())
    throw Input_error(path + ": no face is left after removing degenerate faces");
  if(!PMP::orient_polygon_soup(points, polygons))
    note("repaired: vertices duplicated to make the surface manifold");
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw Input_error(path + ": the faces do not form an orientable 2-manifold surface, even after repair");

  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if(!CGAL::is_triangle_mesh(mesh)) {
    std::size_t non_triangles = 0;
    for(auto f : faces(mesh))
      non_triangles += (degree(f, mesh) != 3);
    if(!PMP::triangulate_faces(mesh))
      throw Input_error(path + ": some faces could not be triangulated");
    note("triangulated " + std::to_string(non_triangles) + " faces that were not triangles");
  }
  if(!CGAL::is_valid_polygon_mesh(mesh))
    throw Input_error(path + ": not a valid polygon mesh after repair");
  return mesh;
}

// Refuses an output that would overwrite the input, or land in a missing or
// unwritable folder, before any work is done.
inline void check_output_path(const std::string& output, const std::vector<std::string>& inputs)
{
  check_mesh_extension(output, "output");
  std::error_code ec;
  for(const std::string& input : inputs) {
    if(fs::weakly_canonical(output, ec) == fs::weakly_canonical(input, ec) ||
       (fs::exists(output, ec) && fs::equivalent(output, input, ec)))
      throw Usage_error("output '" + output + "' is the input file: refusing to overwrite it");
  }
  fs::path folder = fs::path(output).parent_path();
  if(folder.empty())
    folder = ".";
  if(!fs::is_directory(folder, ec))
    throw Output_error(output + ": folder '" + folder.string() + "' does not exist");
}

// Writes through a temporary file in the same folder, renamed at the end:
// either the whole output appears, or none.
template <typename Write>
void write_atomically(const std::string& path, const Write& write)
{
  const fs::path target(path);
  // Same folder (so that the rename is atomic), same extension (CGAL picks the
  // format by it).
  const fs::path temporary = target.parent_path() /
    ("." + target.stem().string() + ".gsa-partial" + target.extension().string());
  std::error_code ec;
  bool ok = false;
  try {
    ok = write(temporary.string());
  } catch(const std::exception&) {
    ok = false;
  }
  if(ok) {
    fs::rename(temporary, target, ec);
    ok = !ec;
  }
  if(!ok) {
    fs::remove(temporary, ec);
    throw Output_error(path + ": cannot write the output file");
  }
}

inline void write_text(const std::string& path, const std::string& text)
{
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream f(temporary);
    f << text;
    return bool(f.flush());
  });
}

// Exact coordinates: 17 significant digits in text formats, binary PLY and STL.
inline void write_mesh(const std::string& path, const Mesh& mesh)
{
  const std::string e = extension_of(path);
  const bool binary = (e == ".ply" || e == ".stl");
  write_atomically(path, [&](const std::string& temporary) {
    return CGAL::IO::write_polygon_mesh(temporary, mesh,
                                        CGAL::parameters::stream_precision(17).use_binary_mode(binary));
  });
}

} // namespace gsa

#endif // GSA_IO_H
