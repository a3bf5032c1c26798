// gsa's check of a PLY file's structure before CGAL's reader reads it. That
// reader allocates what the file declares: a face whose list declares two
// billion vertices, in a file of 200 bytes, took 60 s and 7.8 GB before the
// reader said it could not parse the file. Here every element count and
// every list length is checked against the bytes left in the file, in one
// pass that allocates nothing; what this pass does not understand (an
// unknown type, a malformed header, a value that is not a number) is left
// to CGAL's reader to refuse.

#ifndef GSA_PLY_H
#define GSA_PLY_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace gsa {

// Whether c is a letter of "nan" or "inf" that a finite number has none of:
// an n or an i, in either case (the scans for coordinates that are no finite
// numbers parse only the text that holds one).
inline bool is_nan_or_inf_letter(char c) { return (c | 32) == 'n' || (c | 32) == 'i'; }

struct Ply_property
{
  std::string name;
  std::size_t size = 0;        // bytes of a scalar, or of a list's items
  std::size_t count_size = 0;  // bytes of a list's length; 0 for a scalar
  bool coordinate = false;     // x, y or z of a vertex
  std::string type;            // of a scalar, or of a list's items
};

struct Ply_element
{
  std::string name;
  std::uintmax_t count = 0;
  std::vector<Ply_property> properties;
};

// The bytes of a PLY scalar type; 0 if unknown.
inline std::size_t ply_type_size(const std::string& type)
{
  if(type == "char" || type == "uchar" || type == "int8" || type == "uint8")
    return 1;
  if(type == "short" || type == "ushort" || type == "int16" || type == "uint16")
    return 2;
  if(type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
    return 4;
  if(type == "double" || type == "float64")
    return 8;
  return 0;
}

// Reads the data after the header of a PLY file, token by token (ASCII) or
// value by value (binary), through a buffer.
class Ply_data
{
public:
  Ply_data(std::ifstream& in, std::uintmax_t left) : in_(in), left_(left) {}

  // The next whitespace-separated token as an unsigned integer; false at
  // the end of the file or on a token that is not one (a negative count,
  // or garbage, which CGAL's reader refuses).
  bool integer(std::uintmax_t& value)
  {
    int c = get();
    while(c == ' ' || c == '\t' || c == '\n' || c == '\r')
      c = get();
    if(c < '0' || c > '9')
      return false;
    value = 0;
    for(; c >= '0' && c <= '9'; c = get()) {
      if(value > (UINTMAX_MAX - 9) / 10)
        return false;
      value = 10 * value + std::uintmax_t(c - '0');
    }
    last_ = c;
    return true;
  }
  // Skips a token; false at the end of the file. With `keep`, its first 64
  // characters are kept, and text() gives them if they hold a letter of
  // "nan" or "inf" (a finite number has none), null otherwise.
  bool token(bool keep = false)
  {
    int c = get();
    while(c == ' ' || c == '\t' || c == '\n' || c == '\r')
      c = get();
    if(c < 0)
      return false;
    std::size_t size = 0;
    letters_ = false;
    while(c >= 0 && c != ' ' && c != '\t' && c != '\n' && c != '\r') {
      if(keep && size < 64) {
        text_[size++] = char(c);
        letters_ = letters_ || is_nan_or_inf_letter(char(c));
      }
      c = get();
    }
    text_[size] = 0;
    last_ = c;
    return true;
  }
  // In ASCII, whether the record just read ends its line: nothing but
  // spaces after its last value, up to the line's end or the file's.
  bool line_ends()
  {
    int c = last_;
    while(c == ' ' || c == '\t')
      c = get();
    if(c == '\n' || c == '\r' || c < 0) {
      last_ = '\n';
      return true;
    }
    --next_;  // the character read is the next token's
    return false;
  }
  const char* text() const { return letters_ ? text_ : nullptr; }
  // An unsigned binary value of `size` bytes; false at the end of the file.
  bool value(std::size_t size, bool big_endian, std::uintmax_t& v)
  {
    unsigned char bytes[8];
    for(std::size_t i = 0; i < size; ++i) {
      const int c = get();
      if(c < 0)
        return false;
      bytes[i] = static_cast<unsigned char>(c);
    }
    v = 0;
    for(std::size_t i = 0; i < size; ++i)
      v |= std::uintmax_t(bytes[big_endian ? size - 1 - i : i]) << (8 * i);
    return true;
  }
  // Skips n bytes; false past the end of the file.
  bool skip(std::uintmax_t n)
  {
    if(n > remaining())
      return false;
    const std::uintmax_t buffered = std::uintmax_t(end_ - next_);
    if(n <= buffered) {
      next_ += n;
      return true;
    }
    n -= buffered;
    next_ = end_;
    in_.seekg(std::streamoff(n), std::ios::cur);
    left_ -= n;
    return bool(in_);
  }
  // The bytes not read yet, those in the buffer included.
  std::uintmax_t remaining() const { return left_ + std::uintmax_t(end_ - next_); }

private:
  int get()
  {
    if(next_ == end_) {
      if(left_ == 0)
        return -1;
      const std::size_t n = std::size_t(std::min<std::uintmax_t>(left_, sizeof(buffer_)));
      in_.read(buffer_, std::streamsize(n));
      const std::size_t got = std::size_t(in_.gcount());
      if(got == 0)
        return -1;
      left_ -= got;
      next_ = buffer_;
      end_ = buffer_ + got;
    }
    return static_cast<unsigned char>(*next_++);
  }

  std::ifstream& in_;
  std::uintmax_t left_;
  int last_ = '\n';  // the character that ended the last token or integer read
  char text_[65] = {0};
  bool letters_ = false;
  char buffer_[1 << 16];
  const char* next_ = buffer_;
  const char* end_ = buffer_;
};

// What check_ply_structure() found.
struct Ply_check
{
  enum What {
    fine, too_many_records, list_too_long, non_finite, missing_coordinate, ends_early, long_line,
    integer_coordinate,  // a coordinate of an integer type, on which CGAL's reader crashes
    narrow_indices       // faces' indices of a type other than 32 bits, which CGAL's reader cannot parse
  } what = fine;
  std::string type;               // the coordinate's type, or the indices'

  std::string element;            // the element declared too large, or the list's
  std::uintmax_t count = 0;       // its count, or the list's length
  std::uintmax_t record = 0;      // the record of the list, or of the coordinate
  std::string axis;               // the coordinate that is no finite number, or missing ("x", "y" or "z")
  double value = 0;               // its value
  std::uintmax_t vertices = 0, faces = 0;  // the header's counts of "vertex" and "face"
};

// Whether a PLY file declares more than it holds: an element count whose
// records need more bytes than the file has after the header, or a list
// longer than the rest of the file can hold (each item at least two
// characters in ASCII, its type's bytes in binary); and, in ASCII, the
// first vertex coordinate that is no finite number ("nan", "inf": CGAL's
// reader said only that it could not parse the file).
inline Ply_check check_ply_structure(const std::string& path, std::uintmax_t file_size)
{
  Ply_check check;
  std::ifstream in(path, std::ios::binary);
  std::string line, format;
  std::vector<Ply_element> elements;
  // A header line, of at most 4096 characters: a file without line ends is
  // not read whole into one (CGAL's reader refuses it).
  auto next_line = [&]() {
    line.clear();
    for(int c = in.get(); c != '\n'; c = in.get()) {
      if(c == std::char_traits<char>::eof() || line.size() == 4096)
        return false;
      line.push_back(char(c));
    }
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    return true;
  };
  if(!next_line() || line != "ply")
    return check;  // CGAL's reader says what is wrong
  for(;;) {
    if(!next_line())
      return check;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if(keyword == "end_header")
      break;
    if(keyword == "format") {
      words >> format;
    } else if(keyword == "element") {
      Ply_element e;
      if(!(words >> e.name >> e.count))
        return check;
      elements.push_back(e);
    } else if(keyword == "property") {
      if(elements.empty())
        return check;
      std::string type;
      words >> type;
      Ply_property p;
      if(type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        p.count_size = ply_type_size(count_type);
        p.size = ply_type_size(item_type);
        p.type = item_type;
        if(p.count_size == 0)
          return check;
        words >> p.name;
      } else {
        p.size = ply_type_size(type);
        p.type = type;
        words >> p.name;
        p.coordinate = elements.back().name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z");
      }
      if(p.size == 0)
        return check;
      elements.back().properties.push_back(p);
    }
  }
  const bool ascii = format == "ascii";
  const bool big_endian = format == "binary_big_endian";
  if(!ascii && !big_endian && format != "binary_little_endian")
    return check;
  const std::streamoff end_of_header = in.tellg();
  if(end_of_header < 0 || std::uintmax_t(end_of_header) > file_size)
    return check;
  Ply_data data(in, file_size - std::uintmax_t(end_of_header));

  for(const Ply_element& e : elements) {
    if(e.name == "vertex")
      check.vertices = e.count;
    if(e.name == "face")
      check.faces = e.count;
    // CGAL's reader of soups reads coordinates of floats or doubles (of
    // another type, it dereferenced a null pointer: SIGSEGV), and faces'
    // indices of 32 bits
    for(const Ply_property& p : e.properties) {
      const bool real = p.type == "float" || p.type == "float32" || p.type == "double" || p.type == "float64";
      if(p.coordinate && !real) {
        check.what = Ply_check::integer_coordinate;
        check.axis = p.name;
        check.type = p.type;
        return check;
      }
      if(e.name == "face" && p.count_size > 0 && (p.name == "vertex_indices" || p.name == "vertex_index") &&
         p.size != 4) {
        check.what = Ply_check::narrow_indices;
        check.type = p.type;
        return check;
      }
    }
    // CGAL's reader took a vertex without z for one at z = 0
    if(e.name == "vertex" && e.count > 0)
      for(const char* axis : {"x", "y", "z"})
        if(std::none_of(e.properties.begin(), e.properties.end(),
                        [&](const Ply_property& p) { return p.name == axis && p.count_size == 0; })) {
          check.what = Ply_check::missing_coordinate;
          check.axis = axis;
          return check;
        }
  }
  // The data ends within the records of `e`, at record r: the header
  // declares more than the file holds (in ASCII, CGAL's reader read the
  // faces' numbers as the vertices missing, and went on misaligned).
  auto ends_early = [&](const Ply_element& e, std::uintmax_t r) {
    check.what = Ply_check::ends_early;
    check.element = e.name;
    check.count = e.count;
    check.record = r;
    return check;
  };
  for(const Ply_element& e : elements) {
    // The least bytes of a record: two characters a value in ASCII, or the
    // scalars' and the lists' lengths in binary.
    std::uintmax_t least = 0;
    bool lists = false;
    for(const Ply_property& p : e.properties) {
      least += ascii ? 2 : (p.count_size > 0 ? p.count_size : p.size);
      lists = lists || p.count_size > 0;
    }
    if(least > 0 && e.count > data.remaining() / least) {
      check.what = Ply_check::too_many_records;
      check.element = e.name;
      check.count = e.count;
      return check;
    }
    if(e.properties.empty())
      continue;  // records of nothing: no byte to read, however many
    if(!ascii && !lists) {
      if(!data.skip(e.count * least))
        return check;
      continue;
    }
    for(std::uintmax_t r = 0; r < e.count; ++r) {
      for(const Ply_property& p : e.properties) {
        if(p.count_size == 0) {
          std::uintmax_t ignored = 0;
          if(!(ascii ? data.token(p.coordinate) : data.value(p.size, big_endian, ignored)))
            return data.remaining() == 0 ? ends_early(e, r) : check;
          if(ascii && p.coordinate && data.text() != nullptr) {
            const char* text = data.text();
            char* end = nullptr;
            const double x = std::strtod(text, &end);
            if(end != text && *end == 0 && !std::isfinite(x)) {
              check.what = Ply_check::non_finite;
              check.element = e.name;
              check.record = r;
              check.axis = p.name;
              check.value = x;
              return check;
            }
          }
          continue;
        }
        std::uintmax_t n = 0;
        if(!(ascii ? data.integer(n) : data.value(p.count_size, big_endian, n)))
          return data.remaining() == 0 ? ends_early(e, r) : check;
        const std::uintmax_t item = ascii ? 2 : p.size;
        if(n > data.remaining() / item + (ascii ? 1 : 0)) {
          check.what = Ply_check::list_too_long;
          check.element = e.name;
          check.count = n;
          check.record = r;
          return check;
        }
        if(ascii) {
          for(std::uintmax_t i = 0; i < n; ++i)
            if(!data.token())
              return data.remaining() == 0 ? ends_early(e, r) : check;
        } else if(!data.skip(n * p.size)) {
          return check;
        }
      }
      // One record a line, as CGAL's reader reads them: a line with more
      // values is a record misread (a header that declares more vertices
      // than the file has reads the faces' numbers as vertices).
      if(ascii && !data.line_ends()) {
        check.what = Ply_check::long_line;
        check.element = e.name;
        check.record = r;
        return check;
      }
    }
  }
  return check;
}

} // namespace gsa

#endif // GSA_PLY_H
