// Distances between meshes, colours and partitions for gsa's outputs.

#ifndef GSA_MEASURES_H
#define GSA_MEASURES_H

#include "gsa_io.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Random.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace gsa {

inline double diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// Distances from points to the surface b: exact ones by an AABB tree, and
// the distance to one given face of b, which bounds them from above.
class Surface_distance
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;

public:
  typedef Mesh::Face_index Face;

  explicit Surface_distance(const Mesh& b) : b_(b), tree_(faces(b).first, faces(b).second, b)
  {
    tree_.accelerate_distance_queries();
  }

  // The distance from p to b, and the face of b where it is attained.
  std::pair<double, Face> nearest(const Point_3& p) const
  {
    const auto q = tree_.closest_point_and_primitive(p);
    return {std::sqrt(CGAL::squared_distance(p, q.first)), q.second};
  }

  double to_face(const Point_3& p, Face f) const
  {
    const Mesh::Halfedge_index h = b_.halfedge(f);
    const K::Triangle_3 t(b_.point(b_.target(h)), b_.point(b_.target(b_.next(h))),
                          b_.point(b_.source(h)));
    return std::sqrt(CGAL::squared_distance(p, t));
  }

  // The plane through the edge that f and g share and along their mean
  // normal, oriented towards f: it separates the two faces. Nothing where f and
  // g share no edge.
  std::optional<K::Plane_3> separating_plane(Face f, Face g) const
  {
    for(auto h : halfedges_around_face(b_.halfedge(f), b_)) {
      if(b_.face(b_.opposite(h)) != g)
        continue;
      const Point_3 &p = b_.point(b_.source(h)), &q = b_.point(b_.target(h));
      const K::Vector_3 normals = unit_normal(f) + unit_normal(g);
      const K::Vector_3 towards_f = CGAL::cross_product(normals, q - p);
      if(!(towards_f.squared_length() > 0))
        return std::nullopt;
      return K::Plane_3(p, towards_f);
    }
    return std::nullopt;
  }

  // Where f and g share a vertex and no edge: the face next to f across one
  // of its edges at that vertex, on the shorter way around it to g (at most
  // `most` faces). Nothing otherwise.
  std::optional<Face> toward(Face f, Face g, int most = 32) const
  {
    for(auto h : halfedges_around_face(b_.halfedge(f), b_)) {
      const Mesh::Vertex_index v = b_.target(h);
      // around v both ways from f: first across f's edge h, then across the other one
      const Mesh::Halfedge_index ways[2] = {b_.opposite(h), b_.opposite(b_.next(h))};
      // g's corners, not the faces around v: at the centre of a fan of 5000
      // faces, that rotation took every split 5000 steps (17 s for one
      // distance, 4.4 s now).
      bool shares = false;
      for(auto k : halfedges_around_face(b_.halfedge(g), b_))
        shares = shares || b_.target(k) == v;
      if(!shares)
        continue;
      std::optional<Face> best;
      int fewest = most + 1;
      for(int way = 0; way < 2; ++way) {
        Mesh::Halfedge_index k = ways[way];
        for(int steps = 1; steps <= most && !b_.is_border(k); ++steps) {
          if(b_.face(k) == g) {
            if(steps < fewest) {
              fewest = steps;
              best = b_.face(ways[way]);
            }
            break;
          }
          // the next face around v: across the other edge of k's face at v
          k = way == 0 ? b_.opposite(b_.prev(k)) : b_.opposite(b_.next(k));
        }
      }
      return best;
    }
    return std::nullopt;
  }

private:
  K::Vector_3 unit_normal(Face f) const
  {
    const Mesh::Halfedge_index h = b_.halfedge(f);
    const K::Vector_3 n = CGAL::normal(b_.point(b_.source(h)), b_.point(b_.target(h)),
                                       b_.point(b_.target(b_.next(h))));
    const double l = std::sqrt(n.squared_length());
    return l > 0 ? n / l : n;
  }

  const Mesh& b_;
  Tree tree_;
};

struct Sampled_distances
{
  double mean;
  double max;  // a lower bound of the Hausdorff distance from a to b
};

// Points uniformly distributed on m's area, n of them, the same at every run:
// CGAL 5.5's sample_triangle_mesh() draws the point in each triangle from its
// default generator, seeded by the time, whatever seed it is given, and the
// samples' largest distance is a lower bound of the Hausdorff distance, so
// that the same meshes measured twice differed in the fourth digit. Where the
// area is zero, the vertices stand for it.
inline std::vector<Point_3> uniform_samples(const Mesh& m, std::size_t n)
{
  std::vector<Mesh::Face_index> ids;
  std::vector<double> cumulated;  // areas
  double total = 0;
  for(auto f : faces(m)) {
    total += PMP::face_area(f, m);
    ids.push_back(f);
    cumulated.push_back(total);
  }
  std::vector<Point_3> samples;
  if(!(total > 0)) {
    for(auto v : vertices(m))
      samples.push_back(m.point(v));
    return samples;
  }
  CGAL::Random random(0);
  samples.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const auto k = std::upper_bound(cumulated.begin(), cumulated.end(), random.get_double(0, total)) -
                   cumulated.begin();
    const Mesh::Halfedge_index h = m.halfedge(ids[std::min<std::size_t>(k, ids.size() - 1)]);
    const Point_3 &p = m.point(m.source(h)), &q = m.point(m.target(h)), &r = m.point(m.target(m.next(h)));
    double u = random.get_double(), v = random.get_double();
    if(u + v > 1) {  // the other half of the parallelogram, folded back
      u = 1 - u;
      v = 1 - v;
    }
    samples.push_back(p + (q - p) * u + (r - p) * v);
  }
  return samples;
}

// Distances from points sampled uniformly on a to b. At most 100,000 points:
// the mean's standard error is then 0.3 % of the distances' spread, and on
// coplanar meshes a query can read hundreds of boxes of long faces that
// contain the point (67 microseconds each, a flat grid of 1M faces against
// its output).
inline Sampled_distances sampled_distances(const Mesh& a, const Surface_distance& b)
{
  const std::vector<Point_3> samples =
    uniform_samples(a, std::clamp(std::size_t(num_faces(a)), std::size_t(20000), std::size_t(100000)));
  double sum = 0, max = 0;
  for(const Point_3& p : samples) {
    const double d = b.nearest(p).first;
    sum += d;
    max = (std::max)(max, d);
  }
  return {samples.empty() ? 0 : sum / samples.size(), max};
}

struct Distance_bracket
{
  double lower, upper;
};

// The one-sided Hausdorff distance from a to b, max over p in a of d(p, b),
// bracketed within `error`, or nothing where more than `budget` pieces had
// to be split. A branch and bound over a's triangles, with three upper bounds
// of d over a piece of corners c_i:
// - max_i d(c_i) + longest edge / sqrt(3): d is 1-Lipschitz, and every point
//   of a triangle is that close to a corner;
// - max_i d(c_i, f) for one face f of b nearest a corner: the distance to a
//   triangle is convex, so its maximum over the piece is at a corner;
// - the same on each side of the plane between two faces f and g of b that
//   share an edge, where the corners are nearest f or g.
// The lower bound is the largest distance found, at sampled points, corners
// and the points the splits make. CGAL's bounded-error Hausdorff distance has
// the first two: there, a flat output over a flat input splits every piece
// that crosses an edge of the input down to the error bound, which ran for 50
// minutes and grew to 12.9 GB on a flat grid of 1M faces. The corners' d are
// upper bounds of d(c_i, b), exact only where they could raise the lower
// bound: on coplanar meshes the tree's queries are slow, and the distance to
// the face nearest a neighbour is then most often zero.
class One_sided_hausdorff
{
  typedef Surface_distance::Face Face;
  struct Corner
  {
    Point_3 p;
    double d;  // at least d(p, b)
    Face f;    // d(p, f) = d
  };
  typedef std::array<Corner, 3> Piece;

  // The squared length of t's longest edge, which runs from corner *from.
  static double longest_edge(const Piece& t, int* from = nullptr)
  {
    double longest = -1;
    for(int i = 0; i < 3; ++i) {
      const double l = CGAL::squared_distance(t[i].p, t[(i + 1) % 3].p);
      if(l > longest) {
        longest = l;
        if(from)
          *from = i;
      }
    }
    return longest;
  }

  // The signed distances of t's corners to the plane, positive on f's side.
  static std::array<double, 3> sides(const Piece& t, const K::Plane_3& plane)
  {
    const K::Vector_3 n = plane.orthogonal_vector();
    const double length = std::sqrt(n.squared_length());
    std::array<double, 3> side;
    for(int i = 0; i < 3; ++i)
      side[i] = (n * (t[i].p - plane.point())) / length;
    return side;
  }

  // Where the edge from corner i to corner j crosses the plane, or nothing.
  static std::optional<Point_3> crossing(const Piece& t, const std::array<double, 3>& side, int i, int j)
  {
    if(!((side[i] < 0 && side[j] > 0) || (side[i] > 0 && side[j] < 0)))
      return std::nullopt;
    return t[i].p + (t[j].p - t[i].p) * (side[i] / (side[i] - side[j]));
  }

public:
  One_sided_hausdorff(const Mesh& a, const Surface_distance& b, double lower) : a_(a), b_(b), lower_(lower) {}

  std::optional<Distance_bracket> operator()(double error, std::size_t budget)
  {
    error_ = error;
    if(corners_.empty())
      bound_corners();
    double upper = lower_;
    splits_ = 0;
    std::vector<Piece> stack;
    for(auto f : faces(a_)) {
      const Mesh::Halfedge_index h = a_.halfedge(f);
      stack.push_back({corners_[std::size_t(a_.source(h))], corners_[std::size_t(a_.target(h))],
                       corners_[std::size_t(a_.target(a_.next(h)))]});
      while(!stack.empty()) {
        const Piece piece = stack.back();
        stack.pop_back();
        const double bound = upper_bound(piece);
        if(bound <= lower_ + error_) {
          upper = (std::max)(upper, bound);
          continue;
        }
        if(++splits_ > budget)
          return std::nullopt;
        split(piece, stack);
      }
    }
    return Distance_bracket{lower_, (std::max)(upper, lower_)};
  }

  // The pieces split by the last call.
  std::size_t splits() const { return splits_; }

private:
  // Each vertex bounded by the faces nearest its neighbours already bounded,
  // where that cannot raise the lower bound; by the tree otherwise.
  void bound_corners()
  {
    corners_.resize(a_.num_vertices());
    std::vector<bool> done(a_.num_vertices(), false);
    for(auto v : vertices(a_)) {
      Corner c{a_.point(v), std::numeric_limits<double>::infinity(), Face()};
      if(a_.halfedge(v) != Mesh::null_halfedge())
        for(auto h : halfedges_around_target(a_.halfedge(v), a_))
          if(done[std::size_t(a_.source(h))])
            settle_on(c, corners_[std::size_t(a_.source(h))].f);
      exact_if_needed(c);
      corners_[std::size_t(v)] = c;
      done[std::size_t(v)] = true;
    }
  }

  void settle_on(Corner& c, Face f) const
  {
    const double d = b_.to_face(c.p, f);
    if(d < c.d) {
      c.d = d;
      c.f = f;
    }
  }

  // A quarter of the error is left to the corners' bounds.
  void exact_if_needed(Corner& c)
  {
    if(c.d <= lower_ + error_ / 4)
      return;
    std::tie(c.d, c.f) = b_.nearest(c.p);
    lower_ = (std::max)(lower_, c.d);
  }

  double upper_bound(const Piece& t) const
  {
    const double corner_max = (std::max)({t[0].d, t[1].d, t[2].d});
    double bound = corner_max + std::sqrt(longest_edge(t) / 3);
    for(int i = 0; i < 3; ++i) {
      double over_face = t[i].d;
      for(int j = 1; j < 3 && over_face < bound; ++j) {
        const Corner& c = t[(i + j) % 3];
        over_face = (std::max)(over_face, c.f == t[i].f ? c.d : b_.to_face(c.p, t[i].f));
      }
      bound = (std::min)(bound, over_face);
    }
    if(bound > lower_ + error_)
      bound = (std::min)(bound, over_two_faces(t));
    return bound;
  }

  // Where the corners are nearest two faces f and g of b that share an edge:
  // the piece cut by the plane between them, the part on f's side bounded by
  // its distance to f at its corners, the other by g. A piece of a flat output
  // across an edge of a flat input is then bounded by zero.
  double over_two_faces(const Piece& t) const
  {
    const Face f = t[0].f;
    const Face g = t[1].f != f ? t[1].f : t[2].f;
    if(g == f || (t[2].f != f && t[2].f != g))
      return std::numeric_limits<double>::infinity();
    const std::optional<K::Plane_3> plane = b_.separating_plane(f, g);
    if(!plane)
      return std::numeric_limits<double>::infinity();
    const std::array<double, 3> side = sides(t, *plane);
    double bound = 0;
    for(int i = 0; i < 3; ++i) {
      if(side[i] >= 0)
        bound = (std::max)(bound, b_.to_face(t[i].p, f));
      if(side[i] <= 0)
        bound = (std::max)(bound, b_.to_face(t[i].p, g));
      if(const std::optional<Point_3> x = crossing(t, side, i, (i + 1) % 3))
        bound = (std::max)({bound, b_.to_face(*x, f), b_.to_face(*x, g)});
    }
    return bound;
  }

  // Where two corners are nearest faces f and g of b that share an edge, the
  // piece is cut by the plane between them, each point of the cut bounded by f
  // on f's side and by g on the other: around a vertex of a flat b, the pieces
  // then tend to the overlay of a with b's edges and end by convexity, where
  // halving them goes on down to the error. Elsewhere the longest edge is
  // halved.
  void split(const Piece& t, std::vector<Piece>& stack)
  {
    // Only where the corners' faces are around one edge or one vertex of b:
    // cut far from b's edge, the piece would leave slivers along the plane.
    std::array<std::optional<K::Plane_3>, 3> planes;  // between corners i and i + 1
    int adjacent = 0, distinct = 0;
    for(int i = 0; i < 3; ++i) {
      const Face f = t[i].f, g = t[(i + 1) % 3].f;
      if(f != g) {
        ++distinct;
        planes[i] = b_.separating_plane(f, g);
        adjacent += planes[i] ? 1 : 0;
      }
    }
    if(distinct > 0 && adjacent + 1 >= distinct)
      for(int i = 0; i < 3; ++i)
        if(planes[i] && cut(t, t[i].f, t[(i + 1) % 3].f, *planes[i], stack))
          return;
    // Corners nearest two faces that share only a vertex: the cut along the
    // edge of the first towards the other, one face nearer the overlay (on a
    // flat grid of 1M faces, the halving around b's vertices split about 30
    // pieces each and needed a coarser bound).
    for(int i = 0; i < 3; ++i) {
      const Face f = t[i].f, g = t[(i + 1) % 3].f;
      if(f == g || planes[i])
        continue;
      if(const std::optional<Face> h = b_.toward(f, g))
        if(const std::optional<K::Plane_3> plane = b_.separating_plane(f, *h))
          if(cut(t, f, *h, *plane, stack))
            return;
    }
    halve(t, stack);
  }

  // Cuts t by the plane between f and g, oriented towards f.
  bool cut(const Piece& t, Face f, Face g, const K::Plane_3& plane, std::vector<Piece>& stack)
  {
    const std::array<double, 3> side = sides(t, plane);
    // Only a cut that leaves corners well on both sides: a corner on the plane
    // would cut again and again.
    const double tolerance = 1e-9 * std::sqrt(longest_edge(t));
    const bool both = (std::max)({side[0], side[1], side[2]}) > tolerance &&
                      (std::min)({side[0], side[1], side[2]}) < -tolerance;
    if(!both)
      return false;
    std::vector<Corner> on_f, on_g;
    for(int i = 0; i < 3; ++i) {
      if(side[i] >= 0)
        on_f.push_back(t[i]);
      if(side[i] <= 0)
        on_g.push_back(t[i]);
      if(const std::optional<Point_3> x = crossing(t, side, i, (i + 1) % 3)) {
        Corner to_f{*x, b_.to_face(*x, f), f}, to_g{*x, b_.to_face(*x, g), g};
        exact_if_needed(to_f);
        exact_if_needed(to_g);
        on_f.push_back(to_f);
        on_g.push_back(to_g);
      }
    }
    for(const std::vector<Corner>* polygon : {&on_f, &on_g})
      for(std::size_t k = 1; k + 1 < polygon->size(); ++k)
        stack.push_back({(*polygon)[0], (*polygon)[k], (*polygon)[k + 1]});
    return true;
  }

  void halve(const Piece& t, std::vector<Piece>& stack)
  {
    int i = 0;
    longest_edge(t, &i);
    const Corner& a = t[i];
    const Corner& b = t[(i + 1) % 3];
    const Corner& c = t[(i + 2) % 3];
    Corner m{CGAL::midpoint(a.p, b.p), std::numeric_limits<double>::infinity(), Face()};
    for(const Corner& n : t)
      settle_on(m, n.f);
    exact_if_needed(m);
    stack.push_back({a, m, c});
    stack.push_back({m, b, c});
  }

  const Mesh& a_;
  const Surface_distance& b_;
  double lower_, error_ = 0;
  std::size_t splits_ = 0;
  std::vector<Corner> corners_;
};

struct Distances
{
  double hausdorff_percent;  // symmetric, percent of a's diagonal: a distance attained, as CGAL's
  double mean_percent;       // mean of the two directions, same unit
  double precision_percent;  // the true Hausdorff distance is at most this much more
};

// The symmetric Hausdorff distance to 1e-4 of a's diagonal, the accuracy the
// benchmarks ask of CGAL's bounded-error Hausdorff distance, coarser by
// factors of 4 where that would split more than 32 pieces a face (a flat
// output over a flat input of 1M faces: 4e-4); the mean distance both ways.
// Whether a face of m is so thin that the square of its normal's length
// (twice its area, squared) is no normal double, on the mesh at the size that
// it is measured at, although its corners are not collinear: the nearest
// points on it are then projections divided by nothing (a triangle of height
// 1e-165 and width 1 crashed the measures, an exact comparison of points not
// finite). A face of exactly collinear corners is measured as the segments it
// is.
inline bool has_face_too_thin_to_measure(const Mesh& m)
{
  for(auto f : faces(m)) {
    const auto h = m.halfedge(f);
    const Point_3 &p = m.point(m.source(h)), &q = m.point(m.target(h)), &r = m.point(m.target(m.next(h)));
    if(!(CGAL::cross_product(q - p, r - p).squared_length() >= (std::numeric_limits<double>::min)()) &&
       !CGAL::collinear(p, q, r))
      return true;
  }
  return false;
}

inline Distances distances_as_they_are(const Mesh& a, const Mesh& b, const std::string& name_a,
                                       const std::string& name_b)
{
  for(const auto& [m, name] : {std::pair<const Mesh*, const std::string*>(&a, &name_a), {&b, &name_b}})
    if(has_face_too_thin_to_measure(*m))
      throw Input_error(*name + " has a face too thin for distances to be measured in double precision (twice "
                        "its area, over the mesh's size squared, is below 1e-154): they are not measured");
  const double d = diagonal(a);
  const Surface_distance to_a(a), to_b(b);
  const Sampled_distances ab = sampled_distances(a, to_b), ba = sampled_distances(b, to_a);
  One_sided_hausdorff from_a(a, to_b, ab.max), from_b(b, to_a, ba.max);
  const std::size_t budget = 32 * (num_faces(a) + num_faces(b)) + 100000;
  auto bracket = [&](One_sided_hausdorff& one_way) {
    std::optional<Distance_bracket> r;
    for(double error = 1e-4 * d; !r; error *= 4)
      r = one_way(error, budget);
    return *r;
  };
  const Distance_bracket x = bracket(from_a), y = bracket(from_b);
  const double lower = (std::max)(x.lower, y.lower), upper = (std::max)(x.upper, y.upper);
  return {100 * lower / d, 100 * 0.5 * (ab.mean + ba.mean) / d, 100 * (upper - lower) / d};
}

// What gsa prints after a Hausdorff distance measured more coarsely than to
// 1e-4 of the diagonal.
inline std::string within(const Distances& d)
{
  if(!(d.precision_percent > 0.01))
    return std::string();
  std::ostringstream s;
  s << ", to within " << std::setprecision(2) << d.precision_percent << " % (finer would take too long)";
  return s.str();
}

// The exponent of the power of two that brings a's diagonal between 1/4 and
// 1, 0 where it is within [2^-16, 2^16] already.
inline int unit_exponent(const Mesh& a)
{
  const CGAL::Bbox_3 b = PMP::bbox(a);
  // halved: the difference of two coordinates of 1e150 is squared below
  const double half = (std::max)({b.xmax() / 2 - b.xmin() / 2, b.ymax() / 2 - b.ymin() / 2,
                                  b.zmax() / 2 - b.zmin() / 2});
  if(!(half > 0) || !std::isfinite(half))
    return 0;
  const int e = std::ilogb(half) + 3;  // the diagonal is below 2^e
  return e >= -16 && e <= 16 ? 0 : -e;
}

// The mesh with its points multiplied by 2^k, which is exact (the library
// does the same, Exact_rescaling.h).
inline Mesh scaled(const Mesh& m, int k)
{
  Mesh s = m;
  for(auto v : vertices(s)) {
    const Point_3& p = s.point(v);
    s.point(v) = Point_3(std::ldexp(p.x(), k), std::ldexp(p.y(), k), std::ldexp(p.z(), k));
  }
  return s;
}

// The largest side of a bounding box (not its diagonal, whose square
// underflows on very small meshes).
inline double largest_extent(const CGAL::Bbox_3& b)
{
  return (std::max)({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()});
}

// The translation that brings a's bounding box centre to the origin, where
// it is farther from it than 16 times a's extent; zero otherwise.
inline K::Vector_3 far_shift(const Mesh& a)
{
  const CGAL::Bbox_3 b = PMP::bbox(a);
  const double extent = largest_extent(b);
  const K::Vector_3 centre(b.xmin() / 2 + b.xmax() / 2, b.ymin() / 2 + b.ymax() / 2, b.zmin() / 2 + b.zmax() / 2);
  const double far = (std::max)({std::abs(centre.x()), std::abs(centre.y()), std::abs(centre.z())});
  return far > 16 * extent && std::isfinite(far) ? -centre : K::Vector_3(0, 0, 0);
}

// The mesh translated by t: the same rounding of the same coordinates, so
// that the points that a and b share stay shared.
inline Mesh translated(const Mesh& m, const K::Vector_3& t)
{
  Mesh s = m;
  for(auto v : vertices(s))
    s.point(v) = s.point(v) + t;
  return s;
}

// Percents of a's diagonal, which do not depend on the unit: measured in one
// where the meshes are neither very large nor very small. The sampling takes
// squared areas, the distances squared lengths, which overflow or underflow
// beyond about 1e77 and below 1e-77: a mesh of coordinates of 1e81 crashed
// CGAL's measures, and at 1e60 its Hausdorff distance came out three times
// too large. Meshes far from the origin are measured at it: the bounds of the
// Hausdorff distance are squared lengths there, whose digits below the
// coordinates' were lost (a sphere of diameter 2 at 1e8 from the origin was
// measured to within 10 % of its diagonal instead of 1e-4 of it).
//
// `name_a` and `name_b` name the meshes in the error of a mesh that cannot be
// measured.
inline Distances distances(const Mesh& a, const Mesh& b, const std::string& name_a = "the first mesh",
                           const std::string& name_b = "the second mesh")
{
  const K::Vector_3 shift = far_shift(a);
  const bool far = shift != K::Vector_3(0, 0, 0);
  const Mesh* x = &a;
  const Mesh* y = &b;
  Mesh near_a, near_b;
  if(far) {
    near_a = translated(a, shift);
    near_b = translated(b, shift);
    x = &near_a;
    y = &near_b;
  }
  const int k = unit_exponent(*x);
  if(k == 0)
    return distances_as_they_are(*x, *y, name_a, name_b);
  return distances_as_they_are(scaled(*x, k), scaled(*y, k), name_a, name_b);
}

// A perceptual colour map (viridis, by linear interpolation of five of its
// colours), t in [0,1].
inline CGAL::IO::Color perceptual_color(double t)
{
  static const std::array<std::array<double, 3>, 5> stops = {
    {{{68, 1, 84}}, {{59, 82, 139}}, {{33, 145, 140}}, {{94, 201, 98}}, {{253, 231, 37}}}};
  t = std::min(1.0, std::max(0.0, t)) * 4;
  const std::size_t i = std::min<std::size_t>(3, std::size_t(t));
  const double f = t - i;
  auto channel = [&](int c) { return (unsigned char)std::lround(stops[i][c] * (1 - f) + stops[i + 1][c] * f); };
  return CGAL::IO::Color(channel(0), channel(1), channel(2));
}

// Distinct, stable colours for partition numbers (a golden-ratio walk in hue).
inline CGAL::IO::Color partition_color(std::size_t i)
{
  const double h = std::fmod(i * 0.618033988749895, 1.0) * 6, s = 0.65, v = 0.95;
  const int k = int(h);
  const double f = h - k, p = v * (1 - s), q = v * (1 - s * f), r = v * (1 - s * (1 - f));
  double rgb[3];
  switch(k) {
    case 0: rgb[0] = v; rgb[1] = r; rgb[2] = p; break;
    case 1: rgb[0] = q; rgb[1] = v; rgb[2] = p; break;
    case 2: rgb[0] = p; rgb[1] = v; rgb[2] = r; break;
    case 3: rgb[0] = p; rgb[1] = q; rgb[2] = v; break;
    case 4: rgb[0] = r; rgb[1] = p; rgb[2] = v; break;
    default: rgb[0] = v; rgb[1] = p; rgb[2] = q; break;
  }
  return CGAL::IO::Color((unsigned char)(255 * rgb[0]), (unsigned char)(255 * rgb[1]), (unsigned char)(255 * rgb[2]));
}

// Colours the faces of m by the partitions that the feature edges cut; returns
// their number.
template <typename EdgeIsFeatureMap>
std::size_t color_partitions(Mesh& m, EdgeIsFeatureMap is_feature)
{
  auto partition = m.add_property_map<Mesh::Face_index, std::size_t>("f:partition", 0).first;
  const std::size_t n = PMP::connected_components(m, partition, CGAL::parameters::edge_is_constrained_map(is_feature));
  auto color = m.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  for(auto f : faces(m))
    put(color, f, partition_color(get(partition, f)));
  m.remove_property_map(partition);
  return n;
}

} // namespace gsa

#endif // GSA_MEASURES_H
