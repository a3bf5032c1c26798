// Mesh input and output of gsa: every format CGAL reads by extension, checked
// and repaired with CGAL's polygon-soup functions before any algorithm runs
// (a soup that needs no repair is built directly, gsa_clean_surface.h), and
// written through temporary files so that no partial output is left.

#ifndef GSA_IO_H
#define GSA_IO_H

#include "gsa_clean_surface.h"
#include "gsa_options.h"
#include "gsa_ply.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF/File_header_OFF.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/property_map.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/task_scheduler_observer.h>
#endif

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <csignal>
#include <signal.h>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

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

// Text of an input file as a message shows it: bytes that are not printable
// ASCII as \xNN, and no more than `longest` characters (a keyword of an OBJ
// file of random bytes was a line of 2 kB, its terminal escapes obeyed).
inline std::string shown(const std::string& text, std::size_t longest = 24)
{
  static const char* const digits = "0123456789abcdef";
  std::string s;
  for(std::size_t i = 0; i < text.size(); ++i) {
    if(i == longest)
      return s + "...";
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if(c >= 0x20 && c < 0x7f)
      s += char(c);
    else
      s += std::string("\\x") + digits[c >> 4] + digits[c & 15];
  }
  return s;
}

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

inline Input_error coordinate_too_large(const std::string& path, std::size_t v)
{
  return Input_error(path + ": vertex " + std::to_string(v) + " has a coordinate exceeding 1e150 in magnitude, " +
                     "too large for double precision geometry");
}

// Whether a number of the text [first, last) is beyond the range of double
// precision (strtod says so of one too small for it too: that one reads as
// 0, or as a denormal, as CGAL's readers read it).
inline bool first_number_out_of_range(const char* first, const char* last)
{
  const std::string text(first, last);  // (strtod needs its end)
  for(const char* p = text.c_str();;) {
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(p, &end);
    if(end == p)
      return false;
    if(errno == ERANGE && std::isinf(x))
      return true;
    p = end;
  }
}

// An input stream's buffer over text in memory: an OFF or OBJ file is read
// once, and its checks and CGAL's readers read that text.
class Text_buffer : public std::streambuf
{
public:
  explicit Text_buffer(const std::string& text)
  {
    char* first = const_cast<char*>(text.data());  // (only read: no put area)
    setg(first, first, first + text.size());
  }

protected:
  pos_type seekoff(off_type offset, std::ios_base::seekdir from, std::ios_base::openmode which) override
  {
    char* const origin = from == std::ios_base::beg ? eback() : from == std::ios_base::cur ? gptr() : egptr();
    if(!(which & std::ios_base::in) || offset < eback() - origin || offset > egptr() - origin)
      return pos_type(off_type(-1));
    setg(eback(), origin + offset, egptr());
    return pos_type(gptr() - eback());
  }
  pos_type seekpos(pos_type position, std::ios_base::openmode which) override
  {
    return seekoff(off_type(position), std::ios_base::beg, which);
  }
};

// The text of the file at `path` (of `file_size` bytes), less the UTF-8 byte
// order mark that some editors put at its start (CGAL's readers, finding no
// "OFF" or "v" there, said they could not parse the file).
inline std::string read_text(const std::string& path, std::uintmax_t file_size)
{
  std::string text(std::size_t(file_size), '\0');
  std::ifstream in(path, std::ios::binary);
  if(!in.read(&text[0], std::streamsize(file_size)))
    throw Input_error(path + ": cannot read the file (" + std::strerror(errno) + ")");
  if(text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    text.erase(0, 3);
  // Lines ended by a carriage return alone (as old Mac OS wrote them) were one
  // line, which no reader could parse: they end with a newline instead (a
  // binary OFF file's first line ends with a newline: its data stay as they
  // are).
  if(text.find('\n') == std::string::npos)
    std::replace(text.begin(), text.end(), '\r', '\n');
  return text;
}

// CGAL's OFF reader allocates every vertex and face that the header declares
// before it reads one: a 50-byte file declaring 10^9 of each would take 23 GB.
// A vertex takes at least 6 bytes in ASCII ("0 0 0" and a separator) and 12
// in binary, a face at least 2 and 4, so a header declaring more than the
// file can hold is refused before anything is allocated.
inline Input_error header_too_large(const std::string& path, std::uintmax_t vertices, std::uintmax_t faces,
                                     std::uintmax_t file_size)
{
  return Input_error(path + ": the header declares " + std::to_string(vertices) + " vertices and " +
                     std::to_string(faces) + " faces, more than the file's " + std::to_string(file_size) +
                     " bytes can hold");
}

inline void check_off_header(const std::string& path, const std::string& text, std::uintmax_t file_size)
{
  Text_buffer buffer(text);
  std::istream in(&buffer);
  CGAL::File_header_OFF header(false);
  in >> header;
  const std::streamoff end_of_header = in ? std::streamoff(in.tellg()) : -1;
  if(end_of_header < 0)
    return;  // not an OFF header: CGAL's reader says so
  // The header holds the counts as ints: larger values are negative ones.
  const auto count = [](std::size_t n) { return std::to_string(static_cast<long long>(static_cast<int>(n))); };
  const std::size_t v = header.size_of_vertices(), f = header.size_of_facets();
  if(v > std::size_t(INT_MAX) || f > std::size_t(INT_MAX))
    throw Input_error(path + ": the header declares " + count(v) + " vertices and " + count(f) +
                      " faces: a count cannot be negative");
  const std::uintmax_t coordinates = std::uintmax_t((std::max)(header.dimension(), 1));
  const std::uintmax_t vertex_bytes = header.binary() ? 4 * coordinates : 2 * coordinates;
  const std::uintmax_t face_bytes = header.binary() ? 4 : 2;
  const std::uintmax_t body = text.size() - std::uintmax_t(end_of_header);
  if(v * vertex_bytes + f * face_bytes > body)
    throw header_too_large(path, v, f, file_size);
}

// The error of a coordinate that is not a finite number: vertex v (in the
// file's own numbering), axis "x", "y" or "z".
inline Input_error non_finite_coordinate(const std::string& path, std::size_t v, const char* axis, double x)
{
  if(std::isnan(x))
    return Input_error(path + ": vertex " + std::to_string(v) + " has " + axis +
                       " = NaN (not a number); coordinates must be finite numbers");
  return Input_error(path + ": vertex " + std::to_string(v) + " has " + axis + " = " + (x < 0 ? "-" : "") +
                     "infinity; coordinates must be finite numbers");
}

// Whether the text [first, last) may hold "nan" or "inf" (one test a byte;
// strtod on every coordinate made the reading of the 1.2M bunny 8 % slower
// as OBJ).
inline bool may_name_non_finite(const char* first, const char* last)
{
  return std::any_of(first, last, is_nan_or_inf_letter);
}

// The first of the three coordinates that text p begins with that is no
// finite number (its axis, 0 to 2, and its value), or -1 if none is, or if
// the text is no number there (the reader says so).
inline int first_non_finite(const char* p, double& x)
{
  for(int c = 0; c < 3; ++c) {
    char* end = nullptr;
    x = std::strtod(p, &end);
    if(end == p)
      return -1;
    if(!std::isfinite(x))
      return c;
    p = end;
  }
  return -1;
}

// The same of a vertex of an STL facet: STL numbers no vertices.
inline Input_error non_finite_facet_coordinate(const std::string& path, std::size_t facet, const char* axis, double x)
{
  return Input_error(path + ": facet " + std::to_string(facet) + " has a vertex with " + axis + " = " +
                     (std::isnan(x) ? std::string("NaN (not a number)") : std::string(x < 0 ? "-" : "") + "infinity") +
                     "; coordinates must be finite numbers");
}

// Coordinates that are no finite numbers in an STL file, said as in the
// other formats: CGAL's reader said it could not parse "nan" or "inf" in an
// ASCII file, and in a binary one merged a NaN corner with another vertex (a
// NaN compares equal to every point), so that its facet went as degenerate
// without a word. A binary file is one whose size is that of the facet count
// after its 80-byte header (50 bytes a facet), as readers tell them apart, or
// one not beginning with "solid" whose size holds whole facets beyond that
// count, which CGAL's reader leaves unread: their number is returned (0 for
// any other file), that the reading may say so.
inline std::uintmax_t check_stl_coordinates(const std::string& path, std::uintmax_t file_size)
{
  static const char* const axis[] = {"x", "y", "z"};
  std::ifstream in(path, std::ios::binary);
  auto little_endian_32 = [](const char* p) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(p);
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
  };
  char head[84];
  if(file_size >= 84 && in.read(head, 84)) {
    const std::uintmax_t facets = little_endian_32(head + 80);
    const std::uintmax_t held = (file_size - 84) / 50;
    const bool longer = std::memcmp(head, "solid", 5) != 0 && (file_size - 84) % 50 == 0 && held > facets;
    if(file_size == 84 + 50 * facets || longer) {
      std::vector<char> record(50 * 4096);
      for(std::uintmax_t f = 0; f < facets;) {
        const std::uintmax_t batch = (std::min)(facets - f, std::uintmax_t(4096));
        if(!in.read(record.data(), std::streamsize(50 * batch)))
          return 0;  // CGAL's reader says what is wrong
        for(std::uintmax_t i = 0; i < batch; ++i)
          for(int k = 0; k < 9; ++k) {  // the three corners, after the normal
            const std::uint32_t bits = little_endian_32(record.data() + 50 * i + 12 + 4 * k);
            float x;
            std::memcpy(&x, &bits, 4);
            if(!std::isfinite(x))
              throw non_finite_facet_coordinate(path, std::size_t(f + i), axis[k % 3], x);
          }
        f += batch;
      }
      return held - facets;
    }
  }
  // ASCII: the lines that begin with "vertex", read in blocks (getline()
  // made reading the 1.2M bunny as ASCII STL 12 % slower).
  in.clear();
  in.seekg(0);
  std::vector<char> block(std::size_t(1) << 20);
  std::string rest, line;  // a line cut by the block's end; the line tested
  std::size_t corner = 0;
  auto test_line = [&](const char* first, const char* last) {
    while(first != last && (*first == ' ' || *first == '\t'))
      ++first;
    if(last - first < 6 || std::memcmp(first, "vertex", 6) != 0)
      return;
    const std::size_t facet = corner++ / 3;
    if(!may_name_non_finite(first + 6, last))  // ("vertex" has neither letter)
      return;
    line.assign(first + 6, last);
    double x;
    const int c = first_non_finite(line.c_str(), x);
    if(c >= 0)
      throw non_finite_facet_coordinate(path, facet, axis[c], x);
  };
  while(in.read(block.data(), std::streamsize(block.size())) || in.gcount() > 0) {
    const char* first = block.data();
    const char* const last = first + in.gcount();
    for(;;) {
      const char* end = static_cast<const char*>(std::memchr(first, '\n', std::size_t(last - first)));
      if(end == nullptr) {
        rest.append(first, last);
        break;
      }
      if(!rest.empty()) {
        rest.append(first, end);
        test_line(rest.data(), rest.data() + rest.size());
        rest.clear();
      } else {
        test_line(first, end);
      }
      first = end + 1;
    }
  }
  test_line(rest.data(), rest.data() + rest.size());
  return 0;
}

// A PLY file that declares more than it holds, refused before CGAL's reader
// allocates it (gsa_ply.h).
inline void check_ply_counts(const std::string& path, std::uintmax_t file_size)
{
  const Ply_check c = check_ply_structure(path, file_size);
  if(c.what == Ply_check::too_many_records) {
    if(c.element == "vertex" || c.element == "face")
      throw header_too_large(path, c.vertices, c.faces, file_size);
    throw Input_error(path + ": the header declares " + std::to_string(c.count) + " elements '" + shown(c.element) +
                      "', more than the file's " + std::to_string(file_size) + " bytes can hold");
  }
  if(c.what == Ply_check::non_finite)
    throw non_finite_coordinate(path, std::size_t(c.record), c.axis.c_str(), c.value);
  if(c.what == Ply_check::list_too_long)
    throw Input_error(path + ": " + shown(c.element) + " " + std::to_string(c.record) + " declares " +
                      std::to_string(c.count) + (c.element == "face" ? " vertices" : " values") +
                      ", more than the rest of the file can hold");
  if(c.what == Ply_check::missing_coordinate)
    throw Input_error(path + ": its vertices have no property " + c.axis + " (a vertex needs x, y and z)");
  if(c.what == Ply_check::integer_coordinate)
    throw Input_error(path + ": its vertices' " + c.axis + " is of type " + shown(c.type) +
                      ": gsa reads PLY coordinates of type float or double only");
  if(c.what == Ply_check::narrow_indices)
    throw Input_error(path + ": its faces' vertex indices are of type " + shown(c.type) +
                      ": gsa reads PLY vertex indices of 32 bits only (int or uint)");
  if(c.what == Ply_check::long_line)
    throw Input_error(path + ": the line of " + shown(c.element) + " " + std::to_string(c.record) +
                      " holds more values than the header's properties of " + shown(c.element) + " (the header declares " +
                      std::to_string(c.vertices) + " vertices and " + std::to_string(c.faces) + " faces)");
  if(c.what == Ply_check::ends_early)
    throw Input_error(path + ": the file ends within " + shown(c.element) + " " + std::to_string(c.record) + " of the " +
                      std::to_string(c.count) + " that the header declares (the header declares " +
                      std::to_string(c.vertices) + " vertices and " + std::to_string(c.faces) +
                      " faces, more than the file holds)");
}

// OBJ numbers its vertices from 1 (and from -1 back from the last one): an
// index 0 names none, and an index is a whole number (see below) within the
// vertices. CGAL's reader takes 0 for the vertex after the last,
// so that the face was said to use a vertex beyond the file's; the faces are
// scanned for it before reading, and the vertices for coordinates that are
// no finite numbers ("nan", "inf"), of which CGAL's reader said only that it
// could not parse the file.
//
// The lines of other elements (points 'p', lines 'l', curves, surfaces) and
// of keywords that OBJ does not have are blanked in `text`, the file's text:
// CGAL's reader refused some of them (a valid OBJ with a line element, or
// with a keyword of another program, could not be parsed, as most readers
// skip them). What was blanked, other than the lines of attributes a surface
// can go without (texture coordinates, normals, groups, materials), is
// returned: each keyword with its number of lines, in the order they come.
inline std::vector<std::pair<std::string, std::size_t>> check_obj_lines(const std::string& path, std::string& text)
{
  static const char* const axis[] = {"x", "y", "z"};
  static const char* const attributes[] = {"vt", "vn", "vp", "o", "g", "s", "mg", "usemtl", "mtllib", "usemap",
                                           "maplib", "bevel", "c_interp", "d_interp", "lod", "shadow_obj",
                                           "trace_obj", "ctech", "stech"};
  std::vector<std::pair<std::string, std::size_t>> ignored;
  std::unordered_map<std::string, std::size_t> position;  // of each keyword in `ignored`
  // A line that ends with a backslash goes on in the next one, as OBJ has
  // it: both are made one line, in place (the face was refused, its
  // backslash read as a vertex index).
  for(std::size_t i = text.find('\\'); i != std::string::npos; i = text.find('\\', i + 1)) {
    std::size_t end = i + 1;
    while(end < text.size() && (text[end] == ' ' || text[end] == '\t' || text[end] == '\r'))
      ++end;
    if(end == text.size() || text[end] == '\n')
      std::fill(text.begin() + std::ptrdiff_t(i), text.begin() + std::ptrdiff_t((std::min)(end + 1, text.size())), ' ');
  }
  Text_buffer buffer(text);
  std::istream in(&buffer);
  std::string line, keyword;
  std::size_t face = 0, vertex = 0, largest_face = 0, line_start = 0, next_start = 0;
  unsigned long long largest_index = 0;
  for(; std::getline(in, line); line_start = next_start) {
    next_start = line_start + line.size() + 1;
    const std::size_t start = line.find_first_not_of(" \t\r");
    if(start == std::string::npos || line[start] == '#')
      continue;
    const std::size_t keyword_end = (std::min)(line.size(), line.find_first_of(" \t\r", start));
    const bool vertex_or_face =
      keyword_end == start + 1 && (line[start] == 'v' || line[start] == 'f');
    if(!vertex_or_face) {
      keyword.assign(line, start, keyword_end - start);
      std::fill(text.begin() + std::ptrdiff_t(line_start), text.begin() + std::ptrdiff_t(line_start + line.size()), ' ');
      if(std::find(std::begin(attributes), std::end(attributes), keyword) != std::end(attributes))
        continue;
      // (by a hash of the keywords: a file of random bytes has as many as lines)
      const auto known = position.emplace(keyword, ignored.size());
      if(known.second)
        ignored.emplace_back(keyword, 0);
      ++ignored[known.first->second].second;
      continue;
    }
    line.erase(0, start);
    if(line.size() < 2)
      continue;
    if(line[0] == 'v') {
      ++vertex;
      if(!may_name_non_finite(line.data() + 1, line.data() + line.size()))
        continue;
      double x;
      const int c = first_non_finite(line.c_str() + 1, x);
      if(c >= 0)
        throw non_finite_coordinate(path, vertex, axis[c], x);
      continue;
    }
    if(line[0] != 'f')
      continue;
    ++face;
    // Each token's vertex index is what comes before its first '/': a whole
    // number, which CGAL's reader read as far as it could ("3.5" and "3abc"
    // as 3) or, beyond its integers, dropped with its face.
    for(std::size_t k = 1; k < line.size();) {
      while(k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r'))
        ++k;
      std::size_t end = k;
      while(end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r')
        ++end;
      if(k == end || line[k] == '#')
        break;  // the end of the line, or a comment (CGAL's reader stops there too)
      const std::size_t index_end = (std::min)(end, line.find('/', k));
      // (the token is made only for an error: an OBJ of a million faces has
      // three million of them)
      auto refused = [&](const std::string& why) {
        return Input_error(path + ": face " + std::to_string(face) + " uses vertex " +
                           shown(line.substr(k, index_end - k)) + why);
      };
      const bool negative = line[k] == '-';
      const std::size_t first_digit = negative || line[k] == '+' ? k + 1 : k;
      std::size_t digit = first_digit;
      while(digit < index_end && std::isdigit(static_cast<unsigned char>(line[digit])))
        ++digit;
      if(digit == first_digit || digit != index_end)
        throw refused(", not an integer");
      unsigned long long value = 0;
      const auto r = std::from_chars(line.data() + first_digit, line.data() + index_end, value);
      if(r.ec == std::errc::result_out_of_range)
        throw refused(", beyond any vertex");
      if(value == 0)
        throw Input_error(path + ": face " + std::to_string(face) +
                          " uses vertex 0, but OBJ numbers its vertices from 1 (and from -1 back from the last)");
      // a negative index counts back from the last vertex read so far; the
      // largest positive one is checked once every vertex is counted
      if(negative && value > vertex)
        throw refused(", but only " + std::to_string(vertex) + " vertices come before it");
      if(!negative && value > largest_index) {
        largest_index = value;
        largest_face = face;
      }
      k = end;
    }
  }
  if(largest_index > vertex)
    throw Input_error(path + ": face " + std::to_string(largest_face) + " uses vertex " +
                      std::to_string(largest_index) + ", but the vertices are numbered 1 to " + std::to_string(vertex));
  return ignored;
}

// The lines of a text that are neither blank nor comments, in order: after
// next(), [begin, finish) is the line from its first character that is no
// blank, without its end, and `rest` the text after it.
struct Content_lines
{
  explicit Content_lines(const std::string& text) : rest(text.data()), end(text.data() + text.size()) {}

  bool next()
  {
    while(rest < end) {
      begin = rest;
      const void* newline = std::memchr(rest, '\n', std::size_t(end - rest));
      rest = newline == nullptr ? end : static_cast<const char*>(newline);
      finish = rest;
      if(rest < end)
        ++rest;
      while(begin < finish && (*begin == ' ' || *begin == '\t' || *begin == '\r'))
        ++begin;
      if(begin < finish && *begin != '#')
        return true;
    }
    return false;
  }

  const char* rest;
  const char* const end;
  const char *begin = nullptr, *finish = nullptr;
};

// The faces of a mesh as they are read: triangles until a face is not one,
// from there on polygons (most meshes are all triangles: no allocation a
// face).
struct Faces_read
{
  explicit Faces_read(std::size_t expected) { triangles.reserve(expected); }

  void add(const std::size_t* first, const std::size_t* last)
  {
    if(last - first == 3 && polygons.empty()) {
      triangles.push_back({{first[0], first[1], first[2]}});
      return;
    }
    if(polygons.empty()) {
      polygons.reserve(triangles.capacity());
      for(const Triangle& t : triangles)
        polygons.emplace_back(t.begin(), t.end());
      triangles = std::vector<Triangle>();
    }
    polygons.emplace_back(first, last);
  }

  std::vector<Triangle> triangles;
  std::vector<std::vector<std::size_t>> polygons;
};

// Reads `text`, an OFF file's, if it is in its plain form: the line "OFF", the
// counts, one line of three numbers per vertex, one line per face with its
// size and exactly that many indices, and otherwise only blank lines and
// lines of comments; any other form (a keyword such as COFF, colours, binary,
// a sign or a word where a number is expected, a number out of range) returns
// false, and CGAL's reader reads the file instead, with its messages. The
// same numbers either way (std::from_chars rounds as the stream does), in
// a sixth of the time: 0.42 s instead of 2.5 s for a 1.2 million face mesh.
// The faces are given as `triangles` when all of them are triangles (as most
// meshes' are: no allocation a face; with one vector a face, the reading took
// 0.56 s), as `polygons` otherwise.
inline bool read_plain_off(const std::string& path, const std::string& text, std::uintmax_t file_size,
                           std::vector<Point_3>& points, std::vector<Triangle>& triangles,
                           std::vector<std::vector<std::size_t>>& polygons, std::size_t& faces_past_header,
                           std::size_t& text_after_faces)
{
  faces_past_header = 0;
  text_after_faces = 0;
  Content_lines lines(text);
  const char *&begin = lines.begin, *&finish = lines.finish;
  const char* const end = lines.end;
  auto next_line = [&]() { return lines.next(); };
  // The numbers of the current line, all of them or nothing.
  auto numbers = [&](auto* out, std::size_t count) {
    const char* q = begin;
    for(std::size_t i = 0; i < count; ++i) {
      while(q < finish && (*q == ' ' || *q == '\t'))
        ++q;
      const auto r = std::from_chars(q, finish, out[i]);
      if(r.ec != std::errc() || r.ptr == q)
        return false;
      q = r.ptr;
    }
    while(q < finish && (*q == ' ' || *q == '\t' || *q == '\r'))
      ++q;
    return q == finish;
  };
  if(!next_line())
    return false;
  const std::string keyword(begin, finish);
  if(keyword.compare(0, 3, "OFF") != 0 || keyword.find_first_not_of(" \t\r", 3) != std::string::npos)
    return false;
  // The counts of vertices, faces and edges; the edges' is often left out
  // (files that CGAL's reader could not parse), and is read as none.
  std::size_t counts[3] = {0, 0, 0};
  if(!next_line() || !(numbers(counts, 3) || numbers(counts, 2)))
    return false;
  // As check_off_header(), on the counts as this reader reads them (CGAL's
  // header keeps 32 bits of them: 2^32 + 1 vertices passed as one, and the
  // reservation below then failed for want of memory).
  const std::uintmax_t body = std::uintmax_t(end - lines.rest);
  if(counts[0] > body / 6 || counts[1] > body / 2 || 6 * counts[0] + 2 * counts[1] > body)
    throw header_too_large(path, counts[0], counts[1], file_size);
  // The file ends within what its header declares: said so (CGAL's reader,
  // which cannot read it either, said only that it could not parse it).
  auto ends_within = [&](const char* what, std::size_t i, std::size_t count) {
    return Input_error(path + ": the file ends within " + what + " " + std::to_string(i) + " of the " +
                       std::to_string(count) + " that the header declares (the header declares " +
                       std::to_string(counts[0]) + " vertices and " + std::to_string(counts[1]) +
                       " faces, more than the file holds)");
  };
  std::vector<Point_3> read_points;
  read_points.reserve(counts[0]);
  for(std::size_t v = 0; v < counts[0]; ++v) {
    double x[3];
    if(!next_line())
      throw ends_within("vertex", v, counts[0]);
    if(!numbers(x, 3)) {
      // A number beyond double precision's range (1e400), which CGAL's
      // reader could not parse either.
      if(first_number_out_of_range(begin, finish))
        throw coordinate_too_large(path, v);
      return false;
    }
    read_points.emplace_back(x[0], x[1], x[2]);
  }
  Faces_read read_faces(counts[1]);
  std::vector<std::size_t> face;
  for(std::size_t f = 0; f < counts[1]; ++f) {
    std::size_t size = 0;
    if(!next_line())
      throw ends_within("face", f, counts[1]);
    const auto r = std::from_chars(begin, finish, size);
    // A face whose size the rest of the file cannot hold is refused here:
    // CGAL's reader, which reads faces over several lines, would first
    // allocate its indices (16 GB for a face of 2 * 10^9 vertices).
    if(r.ec == std::errc() && r.ptr != begin && size > std::size_t(end - begin) / 2)
      throw Input_error(path + ": face " + std::to_string(f) + " declares " + std::to_string(size) +
                        " vertices, more than the rest of the file can hold");
    if(r.ec != std::errc() || size == 0 || size > std::size_t(finish - begin))
      return false;
    face.resize(size + 1);
    if(!numbers(face.data(), size + 1)) {
      // CGAL's reader reads an index of 1.5 as 1, and one beyond 2^64 as
      // its remainder: both are refused here, the rest left to it.
      const char* q = r.ptr;
      for(std::size_t k = 0; k < size; ++k) {
        while(q < finish && (*q == ' ' || *q == '\t'))
          ++q;
        std::size_t index = 0;
        const auto x = std::from_chars(q, finish, index);
        const std::string token(q, std::find_if(q, finish, [](char c) { return c == ' ' || c == '\t' || c == '\r'; }));
        if(x.ec == std::errc::result_out_of_range)
          throw Input_error(path + ": face " + std::to_string(f) + " uses vertex " + shown(token) + ", beyond any vertex");
        if(q < finish && *q == '-')
          throw Input_error(path + ": face " + std::to_string(f) + " uses vertex " + shown(token) +
                            ", a negative index (OFF numbers its vertices from 0)");
        if(x.ec != std::errc() || x.ptr == q)
          break;
        // (0x2 was read as 0)
        if(x.ptr < finish && *x.ptr != ' ' && *x.ptr != '\t' && *x.ptr != '\r' && *x.ptr != '\n' && *x.ptr != '#')
          throw Input_error(path + ": face " + std::to_string(f) + " uses vertex " + shown(token) + ", not an integer");
        q = x.ptr;
      }
      return false;
    }
    read_faces.add(face.data() + 1, face.data() + face.size());
  }
  if(next_line()) {
    // Faces past those the header declares: CGAL's reader, which reads the
    // file then, drops them as every reader of OFF does, and the caller says
    // so (a closed surface read as an open one without a word, before;
    // CGAL's prim.off has one such face).
    // What follows that is no face, CGAL's reader ignores too: its line,
    // from 1, is said (trailing text was dropped without a word).
    auto no_face = [&]() {
      text_after_faces = 1 + std::size_t(std::count(static_cast<const char*>(text.data()), begin, '\n'));
    };
    do {
      std::size_t size = 0;
      const auto r = std::from_chars(begin, finish, size);
      if(r.ec != std::errc() || r.ptr == begin || size < 3 || size > std::size_t(finish - begin)) {
        no_face();
        break;
      }
      face.resize(size + 1);
      if(!numbers(face.data(), size + 1)) {
        no_face();
        break;
      }
      ++faces_past_header;
    } while(next_line());
    return false;
  }
  points = std::move(read_points);
  triangles = std::move(read_faces.triangles);
  polygons = std::move(read_faces.polygons);
  return true;
}

// Reads `text`, an OFF file's, if its first line holds "OFF" and the counts
// after it (as one writes a whole small file on one line): its numbers are
// read as a sequence, whatever the lines, as OFF's specification allows,
// and must be exactly the counts, the vertices and the faces (a face's
// colour, which a sequence cannot tell from the next face, makes it false).
// CGAL's reader, which reads the counts from the line after "OFF", could not
// parse such a file. Returns false where the file is not so.
inline bool read_off_on_one_line(const std::string& text, std::vector<Point_3>& points,
                                 std::vector<Triangle>& triangles, std::vector<std::vector<std::size_t>>& polygons)
{
  Content_lines lines(text);
  if(!lines.next() || std::size_t(lines.finish - lines.begin) < 5 || std::string(lines.begin, 3) != "OFF" ||
     (lines.begin[3] != ' ' && lines.begin[3] != '\t'))
    return false;
  const char* q = lines.begin + 3;
  while(q < lines.finish && (*q == ' ' || *q == '\t'))
    ++q;
  if(q == lines.finish || !std::isdigit(static_cast<unsigned char>(*q)))
    return false;  // the counts on the line after: no such file
  const char* const end = text.data() + text.size();
  // The next number, past blanks, line ends and comments.
  auto next = [&](auto& x) {
    for(;;) {
      while(q < end && (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n'))
        ++q;
      if(q < end && *q == '#') {
        while(q < end && *q != '\n')
          ++q;
        continue;
      }
      break;
    }
    const auto r = std::from_chars(q, end, x);
    if(r.ec != std::errc() || r.ptr == q || (r.ptr < end && !std::isspace(static_cast<unsigned char>(*r.ptr))))
      return false;
    q = r.ptr;
    return true;
  };
  std::size_t nv = 0, nf = 0, ne = 0;
  if(!next(nv) || !next(nf) || !next(ne) || nv > text.size() / 6 || nf > text.size() / 2)
    return false;
  std::vector<Point_3> read_points;
  read_points.reserve(nv);
  for(std::size_t v = 0; v < nv; ++v) {
    double x[3];
    if(!next(x[0]) || !next(x[1]) || !next(x[2]))
      return false;
    read_points.emplace_back(x[0], x[1], x[2]);
  }
  Faces_read faces(nf);
  std::vector<std::size_t> face;
  for(std::size_t f = 0; f < nf; ++f) {
    std::size_t size = 0;
    if(!next(size) || size == 0 || size > nv)
      return false;
    face.resize(size);
    for(std::size_t& i : face)
      if(!next(i) || i >= nv)
        return false;
    faces.add(face.data(), face.data() + face.size());
  }
  double more = 0;
  if(next(more))
    return false;  // numbers past the faces: colours, or counts that are wrong
  points = std::move(read_points);
  triangles = std::move(faces.triangles);
  polygons = std::move(faces.polygons);
  return true;
}

// Reads `text`, an OFF file's, if it is binary OFF of three coordinates a
// vertex: big-endian 32-bit counts; each vertex its float coordinates, then
// the normal (NOFF), the colour (COFF) and the texture coordinates (STOFF)
// that the keyword announces, which are skipped; each face its size, its
// indices and the number of its colour components (0 to 4, by Geomview's
// specification, as CGAL's writer writes it) followed by them. A vertex's
// colour is four floats by the specification, three as CGAL's writer writes
// it. CGAL's reader of soups reads no colour count, so that a tetrahedron came
// out as two faces and garbage, without a word (a binary NOFF too, and it
// could not parse a binary COFF); a file without the counts, as that reader
// reads, is read so when the faces fit it. Of the layouts that fit, the first
// that fits the whole file, or else the first: the specification's before
// CGAL's. Returns false where the file is no such binary OFF (CGAL's reader
// reads it then); throws where its faces fit no layout.
inline bool read_binary_off(const std::string& path, const std::string& text, std::vector<Point_3>& points,
                            std::vector<Triangle>& triangles, std::vector<std::vector<std::size_t>>& polygons)
{
  Text_buffer buffer(text);
  std::istream in(&buffer);
  CGAL::File_header_OFF header(false);
  in >> header;
  if(!in || !header.binary() || header.is_homogeneous() || header.n_dimensional())
    return false;
  const std::streamoff start = in.tellg();
  if(start < 0)
    return false;
  const unsigned char* const first = reinterpret_cast<const unsigned char*>(text.data());
  const unsigned char* const end = first + text.size();
  const std::size_t nv = header.size_of_vertices(), nf = header.size_of_facets();
  auto big_endian_32 = [](const unsigned char* q) {
    return std::uint32_t(q[0]) << 24 | std::uint32_t(q[1]) << 16 | std::uint32_t(q[2]) << 8 | std::uint32_t(q[3]);
  };
  const unsigned char* const vertices_start = first + start;
  if(std::size_t(end - vertices_start) / 12 < nv)
    return false;  // check_off_header() said so already
  // The floats a vertex has after its coordinates: its normal and texture
  // coordinates, and its colour of `colour` floats.
  auto floats_after = [&](std::size_t colour) {
    return (header.has_normals() ? 3 : 0) + (header.has_colors() ? colour : 0) + (header.has_textures() ? 2 : 0);
  };
  // The faces from r on in one layout, or false where they do not fit it.
  auto read_faces = [&](const unsigned char* r, bool colour_counts, Faces_read& faces, bool& whole_file) {
    std::vector<std::size_t> face;
    for(std::size_t f = 0; f < nf; ++f) {
      if(end - r < 4)
        return false;
      const std::uint32_t size = big_endian_32(r);
      r += 4;
      if(size == 0 || size > nv || std::size_t(end - r) / 4 < size)
        return false;
      face.resize(size);
      for(std::uint32_t i = 0; i < size; ++i, r += 4) {
        face[i] = big_endian_32(r);
        if(face[i] >= nv)
          return false;
      }
      if(colour_counts) {
        if(end - r < 4)
          return false;
        const std::uint32_t colours = big_endian_32(r);
        r += 4;
        if(colours > 4 || std::size_t(end - r) / 4 < colours)
          return false;
        r += 4 * colours;
      }
      faces.add(face.data(), face.data() + face.size());
    }
    whole_file = r == end;
    return true;
  };
  // The layouts: a vertex's colour of four floats or three (only with a
  // colour), faces with their colour counts or without.
  struct Layout
  {
    std::size_t colour;
    bool colour_counts;
  };
  std::vector<Layout> layouts;
  for(std::size_t colour : {std::size_t(4), std::size_t(3)})
    if(colour == 4 || header.has_colors())
      for(bool counts : {true, false})
        layouts.push_back({colour, counts});
  std::size_t chosen = layouts.size();
  Faces_read faces(nf);
  for(std::size_t l = 0; l < layouts.size(); ++l) {
    const std::size_t stride = 4 * (3 + floats_after(layouts[l].colour));
    if(std::size_t(end - vertices_start) / stride < nv)
      continue;
    Faces_read read(nf);
    bool whole = false;
    if(!read_faces(vertices_start + nv * stride, layouts[l].colour_counts, read, whole))
      continue;
    if(chosen == layouts.size() || whole) {
      chosen = l;
      faces = std::move(read);
    }
    if(whole)
      break;
  }
  if(chosen == layouts.size())
    throw Input_error(path + ": its binary faces fit neither the layout of OFF's specification (each face's size, "
                      "its indices, its number of colour components and these) nor that without colours");
  const std::size_t stride = 4 * (3 + floats_after(layouts[chosen].colour));
  std::vector<Point_3> read_points;
  read_points.reserve(nv);
  for(const unsigned char* q = vertices_start; q != vertices_start + nv * stride; q += stride) {
    float x[3];
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t bits = big_endian_32(q + 4 * k);
      std::memcpy(&x[k], &bits, 4);
    }
    read_points.emplace_back(x[0], x[1], x[2]);
  }
  points = std::move(read_points);
  triangles = std::move(faces.triangles);
  polygons = std::move(faces.polygons);
  return true;
}

// Reads `text`, an OBJ file's (after check_obj_lines(), which checked its
// indices and blanked its other lines), if it is in its plain form: lines
// of a vertex ("v" and three or four numbers) or of a face ("f" and three
// indices or more, each with what follows its '/'), and otherwise only blank
// lines and comments; any other form returns false, and CGAL's reader reads
// the text instead, with its rules. The same points and faces (a negative
// index counts back from the vertex before it), sooner: gsa read the 1.2
// million faces of the subdivided bunny as OBJ (with the checks and repairs)
// in 1.2 s instead of 2.0 s.
inline bool read_plain_obj(const std::string& text, std::vector<Point_3>& points, std::vector<Triangle>& triangles,
                           std::vector<std::vector<std::size_t>>& polygons)
{
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  Content_lines lines(text);
  std::vector<Point_3> read_points;
  Faces_read read_faces(0);
  std::vector<std::size_t> face;
  while(lines.next()) {
    const char* q = lines.begin + 1;
    const char* const finish = lines.finish;
    const char kind = *lines.begin;
    if(q == finish || !blank(*q) || (kind != 'v' && kind != 'f'))
      return false;
    // The next token, from q on: false at the line's end or its comment.
    auto token = [&]() {
      while(q < finish && blank(*q))
        ++q;
      return q < finish && *q != '#';
    };
    if(kind == 'v') {
      double x[4];
      int count = 0;
      for(; token(); ++count) {
        if(count == 4)
          return false;
        const auto r = std::from_chars(q, finish, x[count]);
        if(r.ptr == q || r.ec != std::errc() || (r.ptr < finish && !blank(*r.ptr) && *r.ptr != '#'))
          return false;
        q = r.ptr;
      }
      if(count < 3)
        return false;
      read_points.emplace_back(x[0], x[1], x[2]);
      continue;
    }
    face.clear();
    while(token()) {
      long long index = 0;
      const auto r = std::from_chars(q, finish, index);
      if(r.ptr == q || r.ec != std::errc() || index == 0 ||
         (index < 0 && static_cast<unsigned long long>(-index) > read_points.size()))
        return false;
      face.push_back(index > 0 ? std::size_t(index - 1) : read_points.size() - std::size_t(-index));
      q = r.ptr;
      if(q < finish && *q == '/')
        q = std::find_if(q, finish, blank);
      else if(q < finish && !blank(*q) && *q != '#')
        return false;
    }
    if(face.size() < 3)
      return false;
    read_faces.add(face.data(), face.data() + face.size());
  }
  points = std::move(read_points);
  triangles = std::move(read_faces.triangles);
  polygons = std::move(read_faces.polygons);
  return true;
}

// Reads `path` as a polygon soup, checked: every index names a vertex, every
// coordinate is a finite number of a magnitude double precision can square.
// The faces are `triangles` if all of them are triangles, `polygons`
// otherwise.
inline void read_checked_soup(const std::string& path, std::vector<Point_3>& points, std::vector<Triangle>& triangles,
                              std::vector<std::vector<std::size_t>>& polygons,
                              const std::function<void(const std::string&)>& note = nullptr)
{
  check_mesh_extension(path, "input");
  std::error_code ec;
  if(!fs::exists(path, ec))
    throw Input_error(path + ": no such file");
  if(!fs::is_regular_file(path, ec))
    throw Input_error(path + ": not a regular file");
  const std::uintmax_t file_size = fs::file_size(path, ec);
  if(ec)
    throw Input_error(path + ": cannot read the file's size");
  if(file_size == 0)
    throw Input_error(path + ": empty file");
  {
    // The readers below say "cannot parse" of a file they cannot open.
    std::ifstream probe(path, std::ios::binary);
    if(!probe)
      throw Input_error(path + ": cannot open the file (" + std::strerror(errno) + ")");
  }
  const std::string extension = extension_of(path);
  // OFF and OBJ are read from their text, the other formats from the file.
  std::string text;
  if(extension == ".off" || extension == ".obj")
    text = read_text(path, file_size);
  if(extension == ".off")
    check_off_header(path, text, file_size);
  if(extension == ".ply")
    check_ply_counts(path, file_size);
  if(extension == ".obj") {
    const std::vector<std::pair<std::string, std::size_t>> ignored = check_obj_lines(path, text);
    if(!ignored.empty() && note) {
      // The first four keywords by name (a file of random bytes has
      // thousands), the others by their count of lines.
      const std::size_t named = ignored.size() <= 5 ? ignored.size() : 4;
      std::size_t others = 0;
      for(std::size_t i = named; i < ignored.size(); ++i)
        others += ignored[i].second;
      std::string what;
      for(std::size_t i = 0; i < named; ++i)
        what += (i == 0 ? "" : i + 1 == named && others == 0 ? " and " : ", ") + std::to_string(ignored[i].second) +
                " '" + shown(ignored[i].first) + (ignored[i].second == 1 ? "' line" : "' lines");
      if(others > 0)
        what += " and " + std::to_string(others) + " lines of " + std::to_string(ignored.size() - named) +
                " other keywords";
      note("ignored " + what + ": gsa reads the vertices and faces of an OBJ file, no other element or keyword");
    }
  }
  if(extension == ".stl") {
    const std::uintmax_t unread = check_stl_coordinates(path, file_size);
    if(unread > 0 && note)
      note("ignored " + std::to_string(unread) + (unread == 1 ? " facet" : " facets") +
           " after the ones the header declares, as STL readers do: the header's count is wrong");
  }

  std::size_t faces_past_header = 0, text_after_faces = 0;
  bool read = extension == ".off" ? read_plain_off(path, text, file_size, points, triangles, polygons,
                                                   faces_past_header, text_after_faces)
                                  : extension == ".obj" && read_plain_obj(text, points, triangles, polygons);
  if(!read && extension == ".off")
    read = read_binary_off(path, text, points, triangles, polygons) ||
           read_off_on_one_line(text, points, triangles, polygons);
  if(faces_past_header > 0 && note)
    note("ignored " + std::to_string(faces_past_header) + (faces_past_header == 1 ? " face" : " faces") +
         " after the ones the header declares, as OFF readers do: the header's counts are wrong");
  if(text_after_faces > 0 && note)
    note("ignored the text from line " + std::to_string(text_after_faces) +
         " on, after the faces, as OFF readers do: it is no face");
  if(!read) {
    points.clear();
    triangles.clear();
    polygons.clear();
    try {
      Text_buffer buffer(text);
      std::istream in(&buffer);
      if(extension == ".off")
        read = CGAL::IO::read_OFF(in, points, polygons, CGAL::parameters::verbose(false));
      else if(extension == ".obj")
        read = CGAL::IO::read_OBJ(in, points, polygons, CGAL::parameters::verbose(false));
      else
        read = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
    } catch(const std::exception&) {
      read = false;
    }
    if(read && std::all_of(polygons.begin(), polygons.end(), [](const auto& p) { return p.size() == 3; })) {
      triangles.resize(polygons.size());
      for(std::size_t f = 0; f < polygons.size(); ++f)
        triangles[f] = {{polygons[f][0], polygons[f][1], polygons[f][2]}};
      polygons = std::vector<std::vector<std::size_t>>();
    }
  }
  if(!read && extension == ".obj") {
    // A coordinate beyond double precision's range (1e400)
    Content_lines lines(text);
    for(std::size_t vertex = 0; lines.next();) {
      if(lines.finish - lines.begin < 2 || lines.begin[0] != 'v' || (lines.begin[1] != ' ' && lines.begin[1] != '\t'))
        continue;
      ++vertex;
      if(first_number_out_of_range(lines.begin + 1, lines.finish))
        throw coordinate_too_large(path, vertex);
    }
  }
  if(!read)
    throw Input_error(path + ": not a valid " + extension.substr(1) + " mesh (cannot parse it)");
  if(polygons.empty() && triangles.empty())
    throw Input_error(path + ": has " + std::to_string(points.size()) + " points and no faces");
  // In the file's own numbering: from 1 in OBJ, from 0 in the others.
  const long long first = extension == ".obj" ? 1 : 0;
  auto check_index = [&](std::size_t f, std::size_t i) {
    if(i >= points.size())
      // A negative index in the file arrives here converted to a huge one.
      throw Input_error(path + ": face " + std::to_string(f + first) + " uses vertex " +
                        std::to_string(static_cast<long long>(i) + first) + ", but the vertices are numbered " +
                        std::to_string(first) + " to " +
                        std::to_string(static_cast<long long>(points.size()) - 1 + first));
  };
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(std::size_t i : triangles[f])
      check_index(f, i);
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t i : polygons[f])
      check_index(f, i);
  static const char* const axis[] = {"x", "y", "z"};
  for(std::size_t v = 0; v < points.size(); ++v)
    for(int c = 0; c < 3; ++c) {
      const double x = points[v][c];
      if(!std::isfinite(x))
        throw non_finite_coordinate(path, v + std::size_t(first), axis[c], x);
      if(std::abs(x) > largest_coordinate)
        throw coordinate_too_large(path, v + std::size_t(first));
    }
}

// Runs orient_to_bound_a_volume() on the closed mesh `m` and returns the
// faces it reversed. A face keeps its index when reversed: one directed edge
// of each face, taken before, tells whether it was.
inline std::vector<Mesh::Face_index> orient_closed_mesh(Mesh& m)
{
  std::vector<std::pair<Mesh::Vertex_index, Mesh::Vertex_index>> edge_before;
  for(auto f : faces(m))
    edge_before.emplace_back(source(halfedge(f, m), m), target(halfedge(f, m), m));
  PMP::orient_to_bound_a_volume(m);
  std::vector<Mesh::Face_index> reversed;
  for(auto f : faces(m))
    if(face(CGAL::halfedge(edge_before[f].first, edge_before[f].second, m).first, m) != f)
      reversed.push_back(f);
  return reversed;
}

// What orient_to_bound_a_volume() does with a closed mesh of one component
// (the same test at the same vertex), without its search of nested
// components (0.5 s of the reading of a 1.2 million face mesh). Returns
// whether it reversed every face.
inline bool orient_one_closed_component(Mesh& m)
{
  if(PMP::is_outward_oriented(m))
    return false;
  PMP::reverse_face_orientations(m);
  return true;
}

// Reverses the connected components of `mesh` that are oriented against the
// input: a closed component is oriented outward (a cavity inward, as
// orient_to_bound_a_volume() does), an open one like the majority of its
// input faces. The orientation of a soup follows its first face, so that one
// reversed face would otherwise turn a whole component inside out.
// `reversed` tells for each face whether it is reversed against the input; it
// is kept up to date.
template <typename ReversedMap>
void orient_components(Mesh& mesh, ReversedMap reversed)
{
  std::vector<std::size_t> component(num_faces(mesh));
  auto component_map = CGAL::make_property_map(component);
  const std::size_t n = PMP::connected_components(mesh, component_map);
  std::vector<char> closed(n, 1);
  std::vector<std::size_t> size(n, 0), reversed_faces(n, 0);
  for(auto h : halfedges(mesh))
    if(is_border(h, mesh))
      closed[component[face(opposite(h, mesh), mesh)]] = 0;
  for(auto f : faces(mesh)) {
    ++size[component[f]];
    reversed_faces[component[f]] += get(reversed, f);
  }
  std::vector<char> reverse(n, 0);
  for(std::size_t c = 0; c < n; ++c)
    reverse[c] = !closed[c] && 2 * reversed_faces[c] > size[c];

  const std::size_t closed_components = std::size_t(std::count(closed.begin(), closed.end(), 1));
  if(n == 1 && closed_components == 1) {
    if(orient_one_closed_component(mesh))
      for(auto f : faces(mesh))
        put(reversed, f, !get(reversed, f));
  } else if(closed_components == n) {
    for(auto f : orient_closed_mesh(mesh))
      put(reversed, f, !get(reversed, f));
  } else if(closed_components > 0) {
    // orient_to_bound_a_volume() needs a closed mesh: it runs on a copy of
    // the closed components.
    std::vector<std::size_t> closed_ids;
    for(std::size_t c = 0; c < n; ++c)
      if(closed[c])
        closed_ids.push_back(c);
    CGAL::Face_filtered_graph<Mesh> filtered(mesh, closed_ids, component_map);
    Mesh closed_part;
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> face_pairs;
    CGAL::copy_face_graph(filtered, closed_part,
                          CGAL::parameters::face_to_face_output_iterator(std::back_inserter(face_pairs)));
    std::vector<Mesh::Face_index> original(num_faces(closed_part));
    for(const auto& p : face_pairs)
      original[p.second] = p.first;
    for(auto f : orient_closed_mesh(closed_part))
      reverse[component[original[f]]] = 1;
  }

  std::vector<Mesh::Face_index> to_reverse;
  for(auto f : faces(mesh))
    if(reverse[component[f]]) {
      to_reverse.push_back(f);
      put(reversed, f, !get(reversed, f));
    }
  if(!to_reverse.empty())
    PMP::reverse_face_orientations(to_reverse, mesh);
}

inline std::string reoriented_note(std::size_t reoriented, std::size_t faces)
{
  return "reoriented " + std::to_string(reoriented) + " of " + std::to_string(faces) +
         " faces to orient the surface consistently, closed components outward";
}

// Zero area everywhere leaves no normal to sample and nothing to sample the
// distance on. Decided exactly (a face whose corners are not collinear), not
// by the area in double, which underflows to zero on a mesh of coordinates
// below 1e-77 that the library approximates as it does any other.
inline void check_area(const std::string& path, const Mesh& mesh)
{
  const bool some_area = std::any_of(faces(mesh).begin(), faces(mesh).end(), [&](Mesh::Face_index f) {
    const Mesh::Halfedge_index h = mesh.halfedge(f);
    return !CGAL::collinear(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                            mesh.point(mesh.target(mesh.next(h))));
  });
  if(!some_area)
    throw Input_error(path + ": every face has zero area (collinear or coincident vertices): " +
                      "the mesh has no surface");
}

// orient_components(), then the number of faces reversed against the input;
// the map is removed.
inline std::size_t orient_and_count(Mesh& mesh, Mesh::Property_map<Mesh::Face_index, bool> is_reversed)
{
  orient_components(mesh, is_reversed);
  std::size_t reoriented = 0;
  for(auto f : faces(mesh))
    reoriented += get(is_reversed, f);
  mesh.remove_property_map(is_reversed);
  return reoriented;
}

// The mesh of a clean triangle soup (Clean_triangle_surface::check()):
// nothing to repair; only closed components may need reorienting.
// `reversed`, if not empty, tells which triangles are reversed against the
// input (Clean_triangle_surface::orient()).
inline Mesh clean_mesh(const std::string& path, const std::vector<Point_3>& points,
                       const std::vector<Triangle>& triangles, const Clean_triangle_surface& surface,
                       const std::vector<char>& reversed, const std::function<void(const std::string&)>& note)
{
  Mesh mesh;
  surface.build(points, triangles, mesh);
  CGAL_assertion(CGAL::is_valid_polygon_mesh(mesh));
  check_area(path, mesh);
  const std::pair<std::size_t, std::size_t> components = surface.components();
  const std::size_t reversed_before = std::size_t(std::count(reversed.begin(), reversed.end(), 1));
  std::size_t reoriented = reversed_before;
  // (Without a closed component or a face reversed against the input,
  // orient_components() would reverse nothing.)
  if(components.first == 1 && components.second == 1) {
    if(orient_one_closed_component(mesh))
      reoriented = num_faces(mesh) - reversed_before;
  } else if(components.second > 0 || reversed_before > 0) {
    auto is_reversed = mesh.add_property_map<Mesh::Face_index, bool>("f:gsa_reversed", false).first;
    for(std::size_t t = 0; t < reversed.size(); ++t)
      put(is_reversed, Mesh::Face_index(Mesh::size_type(t)), reversed[t] != 0);
    reoriented = orient_and_count(mesh, is_reversed);
  }
  if(reoriented > 0)
    note(reoriented_note(reoriented, num_faces(mesh)));
  return mesh;
}

// Whether the faces of a soup in which no edge has more than two faces
// cannot be oriented consistently (a Moebius strip): the two faces of an
// edge that both run it the same way must have opposite flips, union-find
// with parity over the faces, and one edge contradicts the others. False
// where an edge has more faces (the soup is not manifold: that is the repair).
inline bool is_non_orientable_manifold(const std::vector<std::vector<std::size_t>>& polygons)
{
  struct Side
  {
    std::size_t low, high, face;
    bool forward;  // the face runs the edge from low to high
  };
  std::vector<Side> sides;
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t i = 0; i < polygons[f].size(); ++i) {
      const std::size_t a = polygons[f][i], b = polygons[f][(i + 1) % polygons[f].size()];
      sides.push_back({(std::min)(a, b), (std::max)(a, b), f, a < b});
    }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return std::tie(x.low, x.high) < std::tie(y.low, y.high); });
  // parent[f] and the parity of f against it: whether f is flipped against
  // its root; the smaller tree goes under the larger, so that a root is at
  // most log2 of the faces steps away (attached one way only, a chain could
  // grow with the faces)
  std::vector<std::size_t> parent(polygons.size()), size(polygons.size(), 1);
  std::vector<char> parity(polygons.size(), 0);
  for(std::size_t f = 0; f < parent.size(); ++f)
    parent[f] = f;
  auto root = [&](std::size_t f, char& flipped) {
    flipped = 0;
    while(parent[f] != f) {
      flipped ^= parity[f];
      f = parent[f];
    }
    return f;
  };
  bool contradiction = false;
  for(std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while(j < sides.size() && sides[j].low == sides[i].low && sides[j].high == sides[i].high)
      ++j;
    if(j - i > 2)
      return false;
    if(j - i == 2) {
      char fa, fb;
      const std::size_t ra = root(sides[i].face, fa), rb = root(sides[i + 1].face, fb);
      // the same way: one of the two faces is flipped against the other
      const char opposite = sides[i].forward == sides[i + 1].forward;
      if(ra != rb) {
        const std::size_t under = size[ra] < size[rb] ? ra : rb, over = under == ra ? rb : ra;
        parent[under] = over;
        parity[under] = char(fa ^ fb ^ opposite);  // the same either way
        size[over] += size[under];
      } else if(char(fa ^ fb) != opposite) {
        contradiction = true;
      }
    }
    i = j;
  }
  return contradiction;
}

// The mesh of the soup read from `path` through CGAL's repair, orientation
// and conversion of a soup, with a note for each repair made: the path of a
// soup that is not clean, whose faces may be polygons.
inline Mesh repaired_mesh(const std::string& path, std::vector<Point_3>& points,
                          std::vector<std::vector<std::size_t>>& polygons,
                          const std::function<void(const std::string&)>& note)
{
  const std::size_t points_before = points.size(), polygons_before = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  if(points.size() != points_before || polygons.size() != polygons_before)
    note("repaired: " + std::to_string(points_before - points.size()) +
         " duplicated or isolated vertices merged or removed, " + std::to_string(polygons_before - polygons.size()) +
         " degenerate or duplicated faces removed");
  if(polygons.empty())
    throw Input_error(path + ": no face is left after removing degenerate faces");

  struct Reversal_visitor : PMP::Default_orientation_visitor
  {
    std::vector<char>* reversed;
    void polygon_orientation_reversed(std::size_t p) { (*reversed)[p] = !(*reversed)[p]; }
  };
  std::vector<char> reversed(polygons.size(), 0);
  Reversal_visitor visitor;
  visitor.reversed = &reversed;
  const bool non_orientable = is_non_orientable_manifold(polygons);
  if(!PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor)))
    note(non_orientable ? "repaired: the surface is not orientable (as a Moebius strip): vertices duplicated to cut "
                          "it open where the orientations of its faces cannot agree, which changes its topology"
                        : "repaired: vertices duplicated to make the surface manifold");
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw Input_error(path + ": the faces do not form an orientable 2-manifold surface, even after repair");

  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  // Face i of a new Surface_mesh is polygon i.
  auto is_reversed = mesh.add_property_map<Mesh::Face_index, bool>("f:gsa_reversed", false).first;
  for(auto f : faces(mesh))
    put(is_reversed, f, reversed[std::size_t(f)] != 0);
  if(!CGAL::is_triangle_mesh(mesh)) {
    std::size_t non_triangles = 0;
    for(auto f : faces(mesh))
      non_triangles += (degree(f, mesh) != 3);
    // The triangles of a face inherit its orientation against the input.
    struct Inheriting_visitor : PMP::Triangulate_faces::Default_visitor<Mesh>
    {
      decltype(is_reversed) map;
      bool parent = false;
      void before_subface_creations(Mesh::Face_index f) { parent = get(map, f); }
      void after_subface_created(Mesh::Face_index f) { put(map, f, parent); }
    };
    Inheriting_visitor inherit;
    inherit.map = is_reversed;
    if(!PMP::triangulate_faces(mesh, CGAL::parameters::visitor(inherit))) {
      // The faces left are those of no normal (their corners collinear),
      // which PMP leaves as they are (one such quadrilateral added to
      // fandisk made the whole file refused): split by a fan from a corner
      // into triangles of zero area, which are kept as such triangles are.
      std::vector<Mesh::Face_index> flat;
      for(auto f : faces(mesh))
        if(degree(f, mesh) != 3)
          flat.push_back(f);
      for(auto f : flat) {
        const bool parent = get(is_reversed, f);
        const auto h = halfedge(f, mesh);
        while(next(next(next(h, mesh), mesh), mesh) != h) {
          const auto cut = CGAL::Euler::split_face(h, next(next(h, mesh), mesh), mesh);
          put(is_reversed, face(opposite(cut, mesh), mesh), parent);
        }
      }
      note("split " + std::to_string(flat.size()) + " faces of zero area and more than three corners into "
           "triangles");
    }
    note("triangulated " + std::to_string(non_triangles) + " faces that were not triangles");
  }
  if(!CGAL::is_valid_polygon_mesh(mesh))
    throw Input_error(path + ": not a valid polygon mesh after repair");
  check_area(path, mesh);
  const std::size_t reoriented = orient_and_count(mesh, is_reversed);
  if(reoriented > 0)
    note(reoriented_note(reoriented, num_faces(mesh)));
  return mesh;
}

// Reads `path` as a triangle mesh; `note` receives one line per repair made.
inline Mesh read_mesh(const std::string& path, const std::function<void(const std::string&)>& note)
{
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
  std::vector<std::vector<std::size_t>> polygons;
  read_checked_soup(path, points, triangles, polygons, note);
  if(!triangles.empty()) {
    Clean_triangle_surface surface;
    if(surface.check(points, triangles))
      return clean_mesh(path, points, triangles, surface, {}, note);
    // Faces reversed against their neighbours, turned as CGAL's orientation
    // of the soup turns them: if that is all the soup needs, CGAL's path
    // would build the same mesh, and say the same (no repair, the faces
    // reoriented), in a tenth of the time or less.
    std::vector<char> reversed;
    if(Clean_triangle_surface::orient(points.size(), triangles, reversed)) {
      if(surface.check(points, triangles))
        return clean_mesh(path, points, triangles, surface, reversed, note);
      Clean_triangle_surface::reverse_marked(triangles, reversed);  // CGAL's path starts from the soup as read
    }
  }
  for(const Triangle& t : triangles)
    polygons.emplace_back(t.begin(), t.end());
  triangles = std::vector<Triangle>();
  return repaired_mesh(path, points, polygons, note);
}

inline Output_error output_is_folder(const std::string& path)
{
  return Output_error(path + ": cannot write the output file (it is a folder)");
}

inline void check_output_folder(const std::string& path)
{
  std::error_code ec;
  fs::path folder = fs::path(path).parent_path();
  if(folder.empty())
    folder = ".";
  if(!fs::is_directory(folder, ec))
    throw Output_error(path + ": folder '" + folder.string() + "' " +
                       (fs::exists(folder, ec) ? "is not a folder" : "does not exist"));
  if(fs::is_directory(path, ec))
    throw output_is_folder(path);
  // An output that is a symbolic link is written where it leads (Outputs,
  // below); one that leads to no file, or round in a loop, is refused, as cp
  // refuses it (the rename replaced the link by a file).
  if(fs::is_symlink(fs::symlink_status(path, ec)) && !fs::exists(fs::status(path, ec)))
    throw Output_error(path + ": cannot write the output file (it is a symbolic link to a missing file, or a loop)");
}

// Refuses an output that would overwrite another file of the command (the
// input, or another output), directly or through a link, or land in a
// missing folder, before any work is done. `others` pairs each such file
// with the words that name it.
inline void check_distinct_output(const std::string& role, const std::string& output,
                                  const std::vector<std::pair<std::string, std::string>>& others)
{
  std::error_code ec;
  // Absolute first: weakly_canonical() leaves a relative path relative when
  // nothing of it exists yet ("o.ply" and "./o.ply" would differ).
  const auto resolved = [&ec](const std::string& p) { return fs::weakly_canonical(fs::absolute(p, ec), ec); };
  for(const auto& other : others) {
    if(resolved(output) == resolved(other.first) ||
       (fs::exists(output, ec) && fs::equivalent(output, other.first, ec)))
      throw Usage_error(role + " '" + output + "' is " + other.second + ": refusing to overwrite it");
  }
  check_output_folder(output);
}

// The same for an output mesh, whose extension says its format.
inline void check_output_path(const std::string& role, const std::string& output,
                              const std::vector<std::pair<std::string, std::string>>& others)
{
  check_mesh_extension(output, role.c_str());
  check_distinct_output(role, output, others);
}

// The temporary files of the outputs (class Outputs, below) that exist, for
// a signal handler to remove: an interrupted run (SIGINT, SIGTERM, SIGHUP),
// as a long --measure invites, one that reached a limit of the file size
// (SIGXFSZ), or any other that a signal ends, leaves no file behind, then
// ends as the signal would have ended it. Fixed buffers, filled before the count says they are there, since the
// handler may run at any point.
namespace partial_files {
constexpr std::size_t capacity = 8, length = 4096;
inline char paths[capacity][length];
inline volatile std::sig_atomic_t count = 0;

// The signals that come from outside the process and end it: those a user
// sends (INT, TERM, HUP, QUIT, USR1, USR2), the limits (XFSZ: a file size
// limit, ulimit -f, reached while writing; XCPU), the timers and a closed
// pipe.
constexpr int outside_signals[] = {SIGINT,  SIGTERM, SIGHUP,  SIGQUIT,   SIGUSR1, SIGUSR2,
                                   SIGXFSZ, SIGXCPU, SIGALRM, SIGVTALRM, SIGPROF, SIGPIPE};

inline sigset_t outside_signal_set()
{
  sigset_t set;
  sigemptyset(&set);
  for(int signal : outside_signals)
    sigaddset(&set, signal);
  return set;
}

// The thread that installed the handlers, which makes and renames the files.
inline pthread_t main_thread;

inline void remove_and_reraise(int signal)
{
  // A signal from outside that the kernel gave another thread (a worker of
  // TBB's that has not held it back: Workers_hold_signals) goes on to the
  // main thread, which holds it while it makes and renames its files: the
  // files removed here meanwhile, one made but not yet registered was left.
  // (pthread_self(), pthread_equal() and pthread_kill() may be called in a
  // handler. The faults of a defect are the faulting thread's own.)
  const bool outside = std::find(std::begin(outside_signals), std::end(outside_signals), signal) != std::end(outside_signals);
  if(outside && !pthread_equal(pthread_self(), main_thread)) {
    pthread_kill(main_thread, signal);
    return;
  }
  for(std::sig_atomic_t i = 0; i < count; ++i)
    std::remove(paths[i]);  // unlink(), in the C libraries gsa is built with
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// Not where the signal is ignored (a background job of a shell, nohup).
inline void install_handlers()
{
  static bool installed = false;
  if(installed)
    return;
  installed = true;
  main_thread = pthread_self();
  // Every signal whose default action ends the process, but SIGKILL and
  // SIGSTOP, which no handler sees: those from outside, and the faults of a
  // defect (SEGV, FPE, BUS, ILL, ABRT), which left the finished output as a
  // temporary file.
  auto install = [](int signal) {
    if(std::signal(signal, remove_and_reraise) == SIG_IGN)
      std::signal(signal, SIG_IGN);
  };
  for(int signal : outside_signals)
    install(signal);
  for(int signal : {SIGSEGV, SIGFPE, SIGBUS, SIGILL, SIGABRT, SIGSYS, SIGTRAP})
    install(signal);
}

// The signals from outside the process, held back (blocked in
// the thread that makes the temporary files and renames them) while a file
// is made and registered, and while the outputs are renamed: a signal in
// between left the file made but not registered (in 5 of 1300 runs killed
// by SIGTERM at random times, a .gsa-partial file was left), or the outputs
// renamed before it without those after (once: the mesh without --stats and
// --patches). Held, a signal comes once the step is done: all outputs or
// none. (SIGXFSZ and SIGPIPE, held, make write() fail instead, which gsa
// says. The faults of a defect, SEGV and the like, are not held.)
class Held_signals
{
public:
  Held_signals()
  {
    const sigset_t held = outside_signal_set();
    pthread_sigmask(SIG_BLOCK, &held, &before_);
  }
  Held_signals(const Held_signals&) = delete;
  Held_signals& operator=(const Held_signals&) = delete;
  ~Held_signals() { pthread_sigmask(SIG_SETMASK, &before_, nullptr); }

private:
  sigset_t before_;
};

#ifdef CGAL_LINKED_WITH_TBB
// While it lives, each of TBB's workers that joins the calling thread's
// arena holds the signals from outside the process back for the rest of its
// life (its threads outlive the parallel calls), so that those signals go to
// the main thread alone, which holds them only while it makes and renames
// its files. A signal that the kernel gave a worker while the main thread
// held it (with --threads 2, the worker's mask was empty) ran the handler
// there, at the same time as the main thread made a file.
class Workers_hold_signals : public tbb::task_scheduler_observer
{
public:
  Workers_hold_signals() { observe(true); }
  ~Workers_hold_signals() { observe(false); }
  void on_scheduler_entry(bool is_worker) override
  {
    if(!is_worker)
      return;
    const sigset_t held = outside_signal_set();
    pthread_sigmask(SIG_BLOCK, &held, nullptr);
  }
};
#endif

// Registers `path`; false if it does not fit (it is then not removed on a
// signal, only by Outputs).
inline bool add(const std::string& path)
{
  if(count >= std::sig_atomic_t(capacity) || path.size() >= length)
    return false;
  install_handlers();
  std::memcpy(paths[count], path.c_str(), path.size() + 1);
  count = count + 1;
  return true;
}
} // namespace partial_files

// Writes the n bytes from p to the file of descriptor fd: 0, or the error
// that stopped it (EIO where write() wrote nothing and said no error).
inline int write_all(int fd, const char* p, std::size_t n)
{
  for(const char* const end = p + n; p < end;) {
    const ssize_t written = ::write(fd, p, std::size_t(end - p));
    if(written < 0 && errno == EINTR)
      continue;
    if(written <= 0)
      return written < 0 ? errno : EIO;
    p += written;
  }
  return 0;
}

// A file that this run made, and a stream buffer that writes to it. It is
// created with O_EXCL under a random name, so that it is never a file that
// was there, nor one behind a symbolic link planted at a name known in
// advance (with a fixed temporary name, a link to the input made gsa write
// its output over the input); every write() is checked and its error kept,
// so that a full disk or a file size limit fails the command instead of
// leaving a short file (std::ofstream's last flush, in its destructor, went
// unchecked: a PLY output on a full disk stopped at 8192 bytes of 15112 and
// gsa reported success).
class Fresh_file : public std::streambuf
{
public:
  // Creates the file in `folder` (the current folder if empty); throws
  // Output_error, naming `target`, if it cannot.
  Fresh_file(const fs::path& folder, const std::string& target)
  {
    std::random_device entropy;
    for(int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
      char name[32];
      std::snprintf(name, sizeof name, ".gsa-partial-%08x%08x", unsigned(entropy()), unsigned(entropy()));
      path_ = (folder.empty() ? fs::path(".") : folder) / name;
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if(fd_ < 0 && errno != EEXIST)
        break;
    }
    if(fd_ < 0)
      throw Output_error(target + ": cannot write the output file (cannot create a file in folder '" +
                         (folder.empty() ? std::string(".") : folder.string()) + "': " + std::strerror(errno) + ")");
    setp(buffer_, buffer_ + sizeof buffer_);
  }
  Fresh_file(const Fresh_file&) = delete;
  Fresh_file& operator=(const Fresh_file&) = delete;
  ~Fresh_file() override
  {
    if(fd_ >= 0)
      ::close(fd_);
  }

  const fs::path& path() const { return path_; }
  int descriptor() const { return fd_; }

  // Writes what is buffered and closes the file: whether every byte went
  // out. error() then tells why not (0 if no system call failed).
  bool close()
  {
    const bool written = flush_buffer();
    const int closed = ::close(fd_);
    if(closed != 0 && error_ == 0)
      error_ = errno;
    fd_ = -1;
    return written && closed == 0;
  }
  int error() const { return error_; }

protected:
  int_type overflow(int_type c) override
  {
    if(!flush_buffer())
      return traits_type::eof();
    if(!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush_buffer() ? 0 : -1; }

private:
  bool flush_buffer()
  {
    const int error = write_all(fd_, pbase(), std::size_t(pptr() - pbase()));
    if(error != 0)
      error_ = error;
    setp(buffer_, buffer_ + sizeof buffer_);
    return error_ == 0;
  }

  fs::path path_;
  int fd_ = -1;
  int error_ = 0;
  char buffer_[1 << 16];
};

// The output files of one command. Each is first written to a file of its
// own in the target's folder (same folder so that the rename is atomic);
// commit() renames them all. Either every output appears or none: a failing
// --stats must not leave a mesh that looks like a finished run. An output
// that exists and is no regular file (a device, as /dev/null, or a FIFO,
// directly or through a symbolic link) is written into, as a shell's >
// writes it, first in commit(): the rename replaced it by a file (as root,
// a link to /dev/full replaced the system's /dev/full), in a temporary
// file created in its folder, /dev.
class Outputs
{
public:
  Outputs() = default;
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;
  ~Outputs()
  {
    std::error_code ec;
    for(const Staged& s : staged)
      fs::remove(s.temporary, ec);
    partial_files::count = 0;
  }

  // Writes a file for `path` by write(os), which returns whether it wrote all.
  template <typename Write>
  void stage(const std::string& path, const Write& write)
  {
    // An output that is a symbolic link is written where the link leads, as
    // cp and a shell's > write it (the rename replaced the link by a file);
    // one that exists keeps its mode (a 600 file came back 644), and one that
    // is not writable is not written, as cp does not.
    fs::path target(path);
    std::error_code ec;
    if(fs::is_symlink(fs::symlink_status(target, ec))) {
      const fs::path resolved = fs::weakly_canonical(fs::absolute(target, ec), ec);
      if(!ec)
        target = resolved;
    }
    struct stat existing;
    const bool found = ::stat(target.c_str(), &existing) == 0;
    const bool exists = found && S_ISREG(existing.st_mode);
    if(found && ::access(target.c_str(), W_OK) != 0)
      throw Output_error(path + ": cannot write the output file (" + std::strerror(errno) + ")");
    // Whether write(os) wrote all, flushed (an exception is a failure).
    auto written = [&](std::ostream& os) {
      try {
        return write(os) && bool(os.flush());
      } catch(const std::exception&) {
        return false;
      }
    };
    if(found && !exists && !S_ISDIR(existing.st_mode)) {
      // (written in memory, then into the file by commit())
      std::ostringstream os;
      if(!written(os))
        throw Output_error(path + ": cannot write the output file");
      special.push_back({path, target, os.str()});
      return;
    }
    std::unique_ptr<Fresh_file> file;
    {
      const partial_files::Held_signals held;
      file = std::make_unique<Fresh_file>(target.parent_path(), path);
      partial_files::add(file->path().string());
    }
    if(exists)
      ::fchmod(file->descriptor(), existing.st_mode & 07777);
    staged.push_back({file->path(), target});
    std::ostream os(file.get());
    bool ok = written(os);
    ok = file->close() && ok;
    if(!ok)
      throw Output_error(path + ": cannot write the output file" +
                         (file->error() != 0 ? std::string(" (") + std::strerror(file->error()) + ")" : std::string()));
  }

  void text(const std::string& path, const std::string& text)
  {
    stage(path, [&](std::ostream& os) { return bool(os << text); });
  }

  // Exact coordinates: 17 significant digits in text formats, binary PLY and STL.
  void mesh(const std::string& path, const Mesh& mesh)
  {
    const std::string e = extension_of(path);
    const bool binary = (e == ".ply" || e == ".stl");
    // STL holds floats: a coordinate beyond their range would be written as
    // an infinity, or as zero, which no reader takes back.
    if(e == ".stl")
      for(auto v : vertices(mesh))
        for(int k = 0; k < 3; ++k) {
          const double x = std::abs(mesh.point(v)[k]);
          if(x > double((std::numeric_limits<float>::max)()) || (x > 0 && x < double((std::numeric_limits<float>::min)()))) {
            std::ostringstream what;
            what << path << ": cannot write the output file (a coordinate, " << mesh.point(v)[k]
                 << ", is beyond the floats of STL: write .ply, .off or .obj)";
            throw Output_error(what.str());
          }
        }
    // As CGAL::IO::write_polygon_mesh() writes a file of that extension, on
    // the stream of the staged file.
    stage(path, [&](std::ostream& os) {
      const auto np = CGAL::parameters::stream_precision(17).use_binary_mode(binary);
      CGAL::IO::set_mode(os, binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
      if(e == ".off")
        return CGAL::IO::write_OFF(os, mesh, np);
      if(e == ".obj")
        return CGAL::IO::write_OBJ(os, mesh, np);
      if(e == ".ply")
        return CGAL::IO::write_PLY(os, mesh, np);
      if(e == ".stl")
        return CGAL::IO::write_STL(os, mesh, np);
      return false;
    });
  }

  // Renames every staged file to its target, or none: a target that became
  // a folder since the checks is found before any rename, and a rename that
  // fails takes back those made before it (their targets are removed).
  void commit()
  {
    std::error_code ec;
    for(const Staged& s : staged)
      if(fs::is_directory(s.target, ec))
        throw output_is_folder(s.target.string());
    for(const Special& s : special)
      write_into(s);
    special.clear();
    const partial_files::Held_signals held;
    for(std::size_t i = 0; i < staged.size(); ++i) {
      fs::rename(staged[i].temporary, staged[i].target, ec);
      if(ec) {
        const std::string reason = ec.message();
        for(std::size_t j = 0; j < i; ++j)
          fs::remove(staged[j].target, ec);
        throw Output_error(staged[i].target.string() + ": cannot write the output file (" + reason + ")");
      }
    }
    staged.clear();
    partial_files::count = 0;
  }

private:
  struct Staged
  {
    fs::path temporary, target;
  };
  struct Special
  {
    std::string path;  // as the user named it
    fs::path target;   // where it leads
    std::string content;
  };

  // Writes s.content into s.target, an existing file that is no regular file.
  static void write_into(const Special& s)
  {
    const int fd = ::open(s.target.c_str(), O_WRONLY | O_CLOEXEC);
    if(fd < 0)
      throw Output_error(s.path + ": cannot write the output file (" + std::strerror(errno) + ")");
    int error = write_all(fd, s.content.data(), s.content.size());
    if(::close(fd) != 0 && error == 0)
      error = errno;
    if(error != 0)
      throw Output_error(s.path + ": cannot write the output file (" + std::strerror(error) + ")");
  }

  std::vector<Staged> staged;
  std::vector<Special> special;
};

} // namespace gsa

#endif // GSA_IO_H
