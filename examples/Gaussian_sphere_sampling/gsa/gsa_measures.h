// Distances between meshes, colours and partitions for gsa's outputs.

#ifndef GSA_MEASURES_H
#define GSA_MEASURES_H

#include "gsa_io.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace gsa {

inline double diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// Mean distance from points sampled uniformly on a to b.
inline double mean_distance(const Mesh& a, const Mesh& b)
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
  std::vector<Point_3> samples;
  // Area-weighted sampling never ends on a surface of zero area: its
  // vertices stand for it.
  if(!(PMP::area(a) > 0))
    for(auto v : vertices(a))
      samples.push_back(a.point(v));
  else
    PMP::sample_triangle_mesh(
      a, std::back_inserter(samples),
      CGAL::parameters::number_of_points_on_faces((std::max)(std::size_t(20000), std::size_t(num_faces(a))))
        .do_sample_vertices(false).do_sample_edges(false));
  Tree tree(faces(b).first, faces(b).second, b);
  tree.accelerate_distance_queries();
  double sum = 0;
  for(const Point_3& p : samples)
    sum += std::sqrt(tree.squared_distance(p));
  return samples.empty() ? 0 : sum / samples.size();
}

struct Distances
{
  double hausdorff_percent;  // symmetric, percent of a's bounding-box diagonal
  double mean_percent;       // mean of the two directions, same unit
};

inline Distances distances_as_they_are(const Mesh& a, const Mesh& b)
{
  const double d = diagonal(a);
  const double h = PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(a, b, 1e-4 * d);
  const double mean = 0.5 * (mean_distance(a, b) + mean_distance(b, a));
  return {100 * h / d, 100 * mean / d};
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

// Percents of a's diagonal, which do not depend on the unit: measured in one
// where the meshes are neither very large nor very small. CGAL's measures
// take squared areas, which overflow or underflow beyond about 1e77 and below
// 1e-77: a mesh of coordinates of 1e81 crashed them, and at 1e60 the
// Hausdorff distance came out three times too large.
inline Distances distances(const Mesh& a, const Mesh& b)
{
  const int k = unit_exponent(a);
  if(k == 0)
    return distances_as_they_are(a, b);
  return distances_as_they_are(scaled(a, k), scaled(b, k));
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
