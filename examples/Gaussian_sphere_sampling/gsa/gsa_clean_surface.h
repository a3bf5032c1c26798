// The reading's fast path: a triangle soup that is already a clean surface
// (distinct points, consistently oriented, manifold) needs none of CGAL's
// soup repairs, and its Surface_mesh is built in one pass from the pairs of
// opposite directed edges. On a 1.2 million face mesh, the check, the
// conversion to a Surface_mesh and its validity check took 1.3 s through
// CGAL's functions (Euler::add_face() searches each edge around its vertices
// and relinks the border as it goes).

#ifndef GSA_CLEAN_SURFACE_H
#define GSA_CLEAN_SURFACE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace gsa {

typedef std::array<std::size_t, 3> Triangle;

// The directed edges of a triangle soup: corner c = 3 t + k of triangle t is
// the edge from t[k] to t[(k + 1) % 3], and its twin the corner of the
// opposite edge, if a triangle has it.
class Clean_triangle_surface
{
public:
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Mesh;

  // Whether the soup is already what CGAL's repair and orientation of a
  // soup would leave unchanged, or should: its points all distinct and used
  // (or, on a closed surface, points that coincide kept as the distinct
  // vertices that the file makes them: merging two such points pinched the
  // surface there, and the repair then split it into a surface with
  // boundaries, as on diplodocus, whose genus-0 surface came out with
  // Euler characteristic 0), no
  // repeated index in a triangle, each directed edge in one triangle only
  // (consistent orientation, at most two triangles on an edge), no two
  // triangles on the same three points, and the triangles around each point
  // in one fan. Every index must name a point. Linear but for the sort of
  // the edges around points of more than 16 triangles: the points are
  // compared through a hash table.
  bool check(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles)
  {
    const std::size_t n = points.size(), corners = 3 * triangles.size();
    if(n >= none || corners >= none)
      return false;  // the 32-bit numbers below; CGAL's path reads the soup
    for(const Triangle& t : triangles)
      if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
        return false;
    const bool all_distinct = distinct(points);
    // The directed edges leaving each point, as corners.
    // Each with its target, so that the search of the twins reads the lists
    // only (through the triangles, it missed the cache at every step).
    std::vector<Out_edge> out;
    const std::vector<std::uint32_t> first = list_corners(
      n, corners, [&](std::size_t c) { return source(triangles, c); },
      [&](std::size_t c) { return target(triangles, c); }, out);
    for(std::size_t v = 0; v < n; ++v)
      if(first[v + 1] == first[v])
        return false;  // an isolated point
    // A long list is sorted by target, and searched by halves: a point with
    // a fan of a million triangles (a disk's centre) would otherwise take a
    // million squared steps. The short ones, most, are scanned.
    constexpr std::uint32_t short_list = 16;
    auto by_target = [](const Out_edge& x, const Out_edge& y) { return x.target < y.target; };
    for(std::uint32_t v = 0; v < n; ++v)
      if(first[v + 1] - first[v] > short_list) {
        std::sort(out.begin() + first[v], out.begin() + first[v + 1], by_target);
        if(std::adjacent_find(out.begin() + first[v], out.begin() + first[v + 1],
                              [](const Out_edge& x, const Out_edge& y) { return x.target == y.target; }) !=
           out.begin() + first[v + 1])
          return false;  // a directed edge twice
      } else {
        for(std::uint32_t i = first[v]; i < first[v + 1]; ++i)
          for(std::uint32_t j = first[v]; j < i; ++j)
            if(out[j].target == out[i].target)
              return false;  // a directed edge twice
      }
    twin_.assign(corners, none);
    for(std::uint32_t v = 0; v < n; ++v)
      for(std::uint32_t i = first[v]; i < first[v + 1]; ++i) {
        const std::uint32_t b = out[i].target;
        if(first[b + 1] - first[b] > short_list) {
          const auto j =
            std::lower_bound(out.begin() + first[b], out.begin() + first[b + 1], Out_edge{v, 0}, by_target);
          if(j != out.begin() + first[b + 1] && j->target == v)
            twin_[out[i].corner] = j->corner;
        } else {
          for(std::uint32_t j = first[b]; j < first[b + 1]; ++j)
            if(out[j].target == v)
              twin_[out[i].corner] = out[j].corner;
        }
      }
    for(std::size_t v = 0; v < n; ++v) {
      // One fan: at most one edge leaving v has no twin (where the fan
      // starts), and the walk from it around v, each triangle to the one
      // across its edge into v, reaches every triangle of v.
      std::uint32_t start = out[first[v]].corner, starts = 0;
      for(std::uint32_t i = first[v]; i < first[v + 1]; ++i)
        if(twin_[out[i].corner] == none) {
          start = out[i].corner;
          ++starts;
        }
      if(starts > 1)
        return false;
      const std::uint32_t degree = first[v + 1] - first[v];
      std::uint32_t c = start, steps = 1;
      for(;;) {
        const std::uint32_t next = twin_[previous(c)];
        if(next == none || next == start)
          break;
        if(++steps > degree)
          return false;
        c = next;
      }
      if(steps != degree)
        return false;
    }
    if(!all_distinct && std::find(twin_.begin(), twin_.end(), none) != twin_.end())
      return false;  // points that coincide on a boundary: a seam, which the repair closes
    // Two triangles on the same three points, oppositely oriented, are glued
    // along their three edges.
    for(std::uint32_t c = 0; c < corners; c += 3)
      if(twin_[c] != none && twin_[c + 1] != none && twin_[c + 2] != none && twin_[c] / 3 == twin_[c + 1] / 3 &&
         twin_[c] / 3 == twin_[c + 2] / 3)
        return false;
    return true;
  }

  // Reverses the triangles that PMP::orient_polygon_soup() reverses, where
  // it needs none of its repairs: every edge in at most two triangles, and
  // each part of the soup (triangles joined by an edge) orientable. That
  // walk orients each part like its lowest numbered triangle, and reverses a
  // triangle with std::reverse(); so does this. `reversed[t]` tells whether
  // triangle t was reversed. Returns whether any was; false, and the soup
  // unchanged, where none needs to be or the soup needs a repair (an index
  // repeated in a triangle or naming no point, an edge of three triangles, a
  // Moebius band).
  // Why: a face reversed against its neighbours is the commonest defect of a
  // mesh, and CGAL's repair and orientation of a 1.2 million face soup with
  // one such face took 13 s, against 1.1 s for the whole reading of a clean
  // one. Linear but for the sort of the edges around each point.
  static bool orient(std::size_t n, std::vector<Triangle>& triangles, std::vector<char>& reversed)
  {
    const std::size_t corners = 3 * triangles.size();
    if(n >= none || corners >= none)
      return false;
    for(const Triangle& t : triangles)
      if(t[0] >= n || t[1] >= n || t[2] >= n || t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
        return false;
    // Each edge listed once, at its lower point, with its higher one.
    auto low = [&](std::uint32_t c) { return std::uint32_t((std::min)(source(triangles, c), target(triangles, c))); };
    auto high = [&](std::uint32_t c) { return std::uint32_t((std::max)(source(triangles, c), target(triangles, c))); };
    std::vector<Out_edge> edges;
    const std::vector<std::uint32_t> first = list_corners(n, corners, low, high, edges);
    // The other triangle's corner on each corner's edge, none on a border:
    // each point's list sorted by its other point, so that an edge's
    // entries are together (most lists have a few entries).
    std::vector<std::uint32_t> mate(corners, none);
    for(std::uint32_t v = 0; v < n; ++v) {
      const auto begin = edges.begin() + first[v], end = edges.begin() + first[v + 1];
      std::sort(begin, end, [](const Out_edge& x, const Out_edge& y) { return x.target < y.target; });
      for(auto i = begin; i != end;) {
        auto j = i + 1;
        while(j != end && j->target == i->target)
          ++j;
        if(j - i > 2)
          return false;  // an edge of three triangles or more
        if(j - i == 2) {
          mate[i->corner] = (i + 1)->corner;
          mate[(i + 1)->corner] = i->corner;
        }
        i = j;
      }
    }
    // The walk: a triangle across an edge that runs its way is reversed
    // against its neighbour.
    constexpr char unseen = 2;
    std::vector<char> flip(triangles.size(), unseen);
    std::vector<std::uint32_t> stack;
    for(std::uint32_t seed = 0; seed < triangles.size(); ++seed) {
      if(flip[seed] != unseen)
        continue;
      flip[seed] = 0;
      stack.assign(1, seed);
      while(!stack.empty()) {
        const std::uint32_t t = stack.back();
        stack.pop_back();
        for(std::uint32_t c = 3 * t; c < 3 * t + 3; ++c) {
          const std::uint32_t m = mate[c];
          if(m == none)
            continue;
          const char wanted = char(flip[t] ^ (source(triangles, c) == source(triangles, m)));
          if(flip[m / 3] == unseen) {
            flip[m / 3] = wanted;
            stack.push_back(m / 3);
          } else if(flip[m / 3] != wanted) {
            return false;  // not orientable
          }
        }
      }
    }
    if(std::find(flip.begin(), flip.end(), 1) == flip.end())
      return false;
    reverse_marked(triangles, flip);
    reversed.assign(flip.begin(), flip.end());
    return true;
  }

  // Reverses, as orient() does, the triangles t for which marked[t] is set
  // (so that a second call undoes the first).
  static void reverse_marked(std::vector<Triangle>& triangles, const std::vector<char>& marked)
  {
    for(std::size_t t = 0; t < triangles.size(); ++t)
      if(marked[t])
        std::reverse(triangles[t].begin(), triangles[t].end());
  }

  // The Surface_mesh of a soup that check() accepted, as
  // PMP::polygon_soup_to_polygon_mesh() makes it: vertex i is point i, face
  // t is triangle t, its halfedge the one into t[0], and the edges numbered
  // in the order the triangles first use them, the first halfedge of each
  // in the direction of that triangle.
  void build(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles, Mesh& mesh) const
  {
    typedef Mesh::Halfedge_index Halfedge;
    const std::size_t n = points.size(), corners = 3 * triangles.size();
    std::size_t border = 0;
    for(std::uint32_t t : twin_)
      border += (t == none);
    // All elements at once (one by one, each added to every property array
    // of its kind, the build took twice as long).
    mesh.clear();
    mesh.resize(Mesh::size_type(n), Mesh::size_type((corners + border) / 2), Mesh::size_type(triangles.size()));
    for(std::size_t v = 0; v < n; ++v)
      mesh.point(Mesh::Vertex_index(Mesh::size_type(v))) = points[v];
    std::vector<Halfedge> halfedge_of(corners);
    Mesh::size_type edges = 0;
    for(std::size_t c = 0; c < corners; ++c) {
      const std::uint32_t t = twin_[c];
      if(t != none && t < c) {
        halfedge_of[c] = mesh.opposite(halfedge_of[t]);
      } else {
        const Halfedge h(2 * edges++);
        mesh.set_target(h, vertex(triangles, next(std::uint32_t(c))));
        mesh.set_target(mesh.opposite(h), vertex(triangles, c));
        mesh.set_face(mesh.opposite(h), Mesh::null_face());
        halfedge_of[c] = h;
      }
    }
    for(std::size_t t = 0; t < triangles.size(); ++t) {
      const Mesh::Face_index f{Mesh::size_type(t)};
      mesh.set_halfedge(f, halfedge_of[3 * t + 2]);
      for(std::size_t k = 0; k < 3; ++k) {
        const Halfedge h = halfedge_of[3 * t + k];
        mesh.set_face(h, f);
        mesh.set_next(h, halfedge_of[3 * t + (k + 1) % 3]);
        mesh.set_halfedge(mesh.target(h), h);
      }
    }
    // The border: the halfedge opposite an edge without twin, from b to a,
    // is followed by the one leaving a along the border, opposite the edge
    // into a without twin (one of each at a point of the border, whose
    // triangles are one fan). Each point of the border has a border halfedge
    // as its own, as CGAL's conventions ask.
    std::vector<Halfedge> border_from(border == 0 ? 0 : n);
    for(std::uint32_t c = 0; c < corners; ++c)
      if(twin_[c] == none)
        border_from[std::size_t(vertex(triangles, next(c)))] = mesh.opposite(halfedge_of[c]);
    for(std::uint32_t c = 0; c < corners; ++c)
      if(twin_[c] == none) {
        const Halfedge o = mesh.opposite(halfedge_of[c]);
        mesh.set_next(o, border_from[std::size_t(vertex(triangles, c))]);
        mesh.set_halfedge(vertex(triangles, c), o);
      }
  }

  // The number of connected components of the soup that check() accepted
  // (triangles joined by a shared edge), and of those that are closed.
  std::pair<std::size_t, std::size_t> components() const
  {
    std::vector<std::uint32_t> component(twin_.size() / 3, none), stack;
    std::vector<char> open;
    std::size_t closed = 0;
    for(std::uint32_t t = 0; t < component.size(); ++t) {
      if(component[t] != none)
        continue;
      const std::uint32_t id = std::uint32_t(open.size());
      open.push_back(0);
      component[t] = id;
      stack.assign(1, t);
      while(!stack.empty()) {
        const std::uint32_t u = stack.back();
        stack.pop_back();
        for(std::uint32_t c = 3 * u; c < 3 * u + 3; ++c) {
          if(twin_[c] == none) {
            open[id] = 1;
            continue;
          }
          if(component[twin_[c] / 3] == none) {
            component[twin_[c] / 3] = id;
            stack.push_back(twin_[c] / 3);
          }
        }
      }
      closed += !open[id];
    }
    return {open.size(), closed};
  }

private:
  static constexpr std::uint32_t none = (std::numeric_limits<std::uint32_t>::max)();

  static std::uint32_t next(std::uint32_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
  static std::uint32_t previous(std::uint32_t c) { return c % 3 == 0 ? c + 2 : c - 1; }
  static std::size_t source(const std::vector<Triangle>& triangles, std::size_t c) { return triangles[c / 3][c % 3]; }
  static std::size_t target(const std::vector<Triangle>& triangles, std::size_t c)
  {
    return triangles[c / 3][(c + 1) % 3];
  }
  static Mesh::Vertex_index vertex(const std::vector<Triangle>& triangles, std::size_t c)
  {
    return Mesh::Vertex_index(Mesh::size_type(source(triangles, c)));
  }

  // Whether no two points are equal, as CGAL's repair compares them (-0
  // equals 0): an open-addressing table of the points' numbers, hashed by
  // their coordinates' bits (+0.0 turns -0 into 0; the coordinates are
  // finite).
  static bool distinct(const std::vector<Point_3>& points)
  {
    int shift = 63;
    std::size_t slots = 2;
    for(; slots < 2 * points.size(); slots *= 2)
      --shift;
    std::vector<std::uint32_t> table(slots, none);
    for(std::uint32_t i = 0; i < points.size(); ++i) {
      // The slot from the product's high bits: the low bits of coordinates
      // such as 0.5 are all zero, and so would be those of the slot.
      std::uint64_t h = 0;
      for(int k = 0; k < 3; ++k) {
        const double x = points[i][k] + 0.0;
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        h = (h ^ bits ^ (bits >> 32)) * 0x9e3779b97f4a7c15ULL;
      }
      for(std::size_t s = std::size_t(h >> shift);; s = (s + 1) & (slots - 1)) {
        if(table[s] == none) {
          table[s] = i;
          break;
        }
        if(points[table[s]] == points[i])
          return false;
      }
    }
    return true;
  }

  struct Out_edge
  {
    std::uint32_t target, corner;
  };
  // The corners listed by a point of theirs, at(c), each with another point,
  // other(c), in compressed rows: the list of point v is lists[first[v]] to
  // lists[first[v + 1] - 1], in the corners' order. Returns first.
  template <typename At, typename Other>
  static std::vector<std::uint32_t> list_corners(std::size_t n, std::size_t corners, const At& at, const Other& other,
                                                 std::vector<Out_edge>& lists)
  {
    std::vector<std::uint32_t> first(n + 1, 0);
    for(std::size_t c = 0; c < corners; ++c)
      ++first[at(c) + 1];
    for(std::size_t v = 0; v < n; ++v)
      first[v + 1] += first[v];
    lists.resize(corners);
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for(std::size_t c = 0; c < corners; ++c)
      lists[fill[at(c)]++] = {std::uint32_t(other(c)), std::uint32_t(c)};
    return first;
  }
  std::vector<std::uint32_t> twin_;
};

} // namespace gsa

#endif // GSA_CLEAN_SURFACE_H
