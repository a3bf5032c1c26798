// How the examples read their input: CGAL's reader, after the check of a PLY
// file's structure that gsa makes too (gsa/gsa_ply.h). CGAL 5.5's reader of
// PLY files crashes (SIGSEGV) on vertex coordinates of an integer type, and
// allocates whatever the header declares, however little the file holds.

#ifndef GSS_EXAMPLES_READ_EXAMPLE_MESH_H
#define GSS_EXAMPLES_READ_EXAMPLE_MESH_H

#include "gsa/gsa_ply.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

// What CGAL's reader cannot read in a PLY file, or nothing (and nothing for
// a file that is no PLY file: check_ply_structure() looks at its first line).
// Whatever the name: CGAL's reader takes the text after the last dot of the
// path for the format, where a file named ".ply" has no extension.
inline std::string unreadable_ply_structure(const std::string& path)
{
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if(error)
    return std::string();  // CGAL's reader says it cannot open it
  const gsa::Ply_check c = gsa::check_ply_structure(path, size);
  switch(c.what) {
  case gsa::Ply_check::fine:
    return std::string();
  case gsa::Ply_check::integer_coordinate:
    return "its vertices' " + c.axis + " is of type " + c.type + " (CGAL's reader reads float or double only)";
  case gsa::Ply_check::narrow_indices:
    return "its faces' vertex indices are of type " + c.type + " (CGAL's reader reads 32-bit ones only)";
  case gsa::Ply_check::non_finite:
    return "a vertex coordinate is no finite number";
  case gsa::Ply_check::missing_coordinate:
    return "its vertices have no property " + c.axis;
  case gsa::Ply_check::long_line:
    return "a line of " + c.element + " holds more values than the header's properties";
  case gsa::Ply_check::ends_early:
    return "it ends before the " + c.element + " elements that its header declares";
  case gsa::Ply_check::too_many_records:
  case gsa::Ply_check::list_too_long:
    return "its header or a list declares more than the file holds";
  }
  return std::string();
}

// Reads a non-empty triangle mesh from `path`, or says on stderr why not.
template <typename Mesh>
bool read_example_mesh(const std::string& path, Mesh& mesh)
{
  const std::string why = unreadable_ply_structure(path);
  if(!why.empty()) {
    std::cerr << "error: " << path << " is not read: " << why << "\n";
    return false;
  }
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || is_empty(mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "error: " << path << " is not a readable, non-empty triangle mesh\n";
    return false;
  }
  return true;
}

#endif // GSS_EXAMPLES_READ_EXAMPLE_MESH_H
