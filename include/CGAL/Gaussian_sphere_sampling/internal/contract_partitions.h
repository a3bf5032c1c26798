// Copyright (c) 2026 The Gaussian_sphere_sampling authors.
// All rights reserved.
//
// This file is part of the Gaussian_sphere_sampling package, proposed for CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Gaussian_sphere_sampling authors
//
// Stages 5 and 6 of the approximation: wiring the anchors around each
// partition and triangulating the partitions.
//
// Like VSA's discrete meshing, every vertex is given to an anchor by flooding
// from the anchors (a pseudo-CDT): along the partition boundaries first, so
// that the boundary between two consecutive anchors goes to them alone, then
// into the partitions' interiors. An input face whose three vertices went to
// three different anchors is a triangle of the output. Instead of building
// those triangles apart from the mesh, each anchor's cell is contracted onto
// the anchor by edge collapses along the flooding tree, farthest vertex first:
// a boundary path between two anchors becomes the wire joining them, and the
// partition the polygon that the wires bound, triangulated by the dual of the
// cells. A collapse that would break the surface (the link condition),
// reverse or flatten a face is not made, and its vertex stays as an extra
// anchor: the paper's remedy (Section 6.1, Figure 7 right) for polygons that
// would self-intersect, fold or make non-manifold edges, which here applies
// to any partition, whether a disk, an annulus or a band around a handle.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CONTRACT_PARTITIONS_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CONTRACT_PARTITIONS_H

#include <CGAL/Gaussian_sphere_sampling/internal/Feature_graph.h>
#include <CGAL/Gaussian_sphere_sampling/internal/Mesh_arrays.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

struct Contraction_statistics
{
  std::size_t collapses = 0;
  std::size_t kept_for_validity = 0;  // vertices no valid collapse could remove
  std::size_t unreached = 0;          // anchors added where the flooding did not reach
};

template <typename Mesh>
class Partition_contraction
{
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Edge_index Edge;
  typedef typename Mesh::Point Point;
  typedef typename Kernel_traits<Point>::Kernel K;
  typedef typename K::Vector_3 Vector_3;

public:
  // `is_anchor` is indexed like the vertices of `m` (no garbage), and so is
  // `collapsed_into` on return: the vertex each removed vertex was collapsed
  // into, npos for the vertices that remain.
  // `input` is carried over to the vertex that survives a collapse.
  Partition_contraction(Mesh& m, Feature_graph<Mesh>& g, std::vector<char> is_anchor,
                        typename Mesh::template Property_map<Vertex, std::size_t> input)
    : m_(m), g_(g), anchor_(std::move(is_anchor)), input_(input)
  {
    const std::size_t n = m.number_of_vertices();
    vertex_of_local_.resize(n);
    local_ = m.template add_property_map<Vertex, std::size_t>("v:gss_local", 0).first;
    for(Vertex v : vertices(m)) {
      put(local_, v, v.idx());
      vertex_of_local_[v.idx()] = v;
    }
    collapsed_into_.assign(n, npos);
    // Whether a vertex lies on feature edges does not change during the
    // contraction (merged edges stay features), so it is read once.
    chain_.assign(n, 0);
    for(Vertex v : vertices(m))
      chain_[v.idx()] = g.degree(v) > 0;
  }

  ~Partition_contraction() { m_.remove_property_map(local_); }

  Contraction_statistics run()
  {
    Contraction_statistics stats;
    flood(stats);
    std::vector<std::size_t> order(dist_.size());
    for(std::size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    // Farthest first, so that a vertex is collapsed after the subtree that
    // hangs from it; depth breaks ties between equal distances.
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return dist_[a] != dist_[b] ? dist_[a] > dist_[b] : depth_[a] > depth_[b];
    });
    std::vector<std::size_t> kept;
    for(std::size_t v : order) {
      if(anchor_[v])
        continue;
      if(collapse(v, parent_[v]))
        ++stats.collapses;
      else
        kept.push_back(v);
    }
    // Collapses refused once may be valid once the neighbourhood changed; any
    // allowed neighbour will do now.
    for(int pass = 0; pass < 2 && !kept.empty(); ++pass) {
      std::vector<std::size_t> still_kept;
      for(std::size_t v : kept) {
        bool done = false;
        for(std::size_t u : allowed_targets(v))
          if(collapse(v, u)) {
            done = true;
            break;
          }
        if(done)
          ++stats.collapses;
        else
          still_kept.push_back(v);
      }
      if(still_kept.size() == kept.size())
        break;
      kept.swap(still_kept);
    }
    stats.kept_for_validity = kept.size();
    return stats;
  }

  const std::vector<std::size_t>& collapsed_into() const { return collapsed_into_; }

private:
  bool is_chain(Vertex v) const { return chain_[get(local_, v)] != 0; }

  // Multi-source Dijkstra from the anchors. Vertices on feature edges are
  // reached only along feature edges, so that a boundary path is shared between
  // the anchors at its ends and contracts into the wire between them.
  void flood(Contraction_statistics& stats)
  {
    const std::size_t n = vertex_of_local_.size();
    dist_.assign(n, std::numeric_limits<double>::infinity());
    parent_.assign(n, npos);
    depth_.assign(n, 0);
    typedef std::pair<double, std::size_t> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    auto seed = [&](std::size_t a) {
      dist_[a] = 0;
      queue.emplace(0.0, a);
    };
    for(std::size_t v = 0; v < n; ++v)
      if(anchor_[v])
        seed(v);
    std::size_t next_unreached = 0;
    for(;;) {
      while(!queue.empty()) {
        const Entry top = queue.top();
        queue.pop();
        const std::size_t x = top.second;
        if(top.first > dist_[x])
          continue;
        const Vertex vx = vertex_of_local_[x];
        for(Halfedge h : halfedges_around_source(vx, m_)) {
          const Vertex vy = m_.target(h);
          const std::size_t y = get(local_, vy);
          if(anchor_[y] || (!g_.feature(h) && chain_[y]))
            continue;
          const double d = dist_[x] + length(h);
          if(d < dist_[y]) {
            dist_[y] = d;
            parent_[y] = x;
            depth_[y] = depth_[x] + 1;
            queue.emplace(d, y);
          }
        }
      }
      // A part that no anchor reaches (a closed component whose partitions
      // all merged away) gets one of its vertices as anchor.
      while(next_unreached < n && dist_[next_unreached] != std::numeric_limits<double>::infinity())
        ++next_unreached;
      if(next_unreached == n)
        return;
      anchor_[next_unreached] = 1;
      ++stats.unreached;
      seed(next_unreached);
    }
  }

  double length(Halfedge h) const
  {
    return CGAL::sqrt(CGAL::to_double(CGAL::squared_distance(m_.point(m_.source(h)), m_.point(m_.target(h)))));
  }

  std::vector<std::size_t> allowed_targets(std::size_t v) const
  {
    std::vector<std::size_t> targets;
    const Vertex vv = vertex_of_local_[v];
    const bool chain = is_chain(vv);
    for(Halfedge h : halfedges_around_source(vv, m_))
      if(!chain || g_.feature(h))
        targets.push_back(get(local_, m_.target(h)));
    std::sort(targets.begin(), targets.end(), [&](std::size_t a, std::size_t b) { return dist_[a] < dist_[b]; });
    return targets;
  }

  // Would replacing v by u in the faces around v that survive the collapse
  // reverse or flatten one of them?
  bool keeps_faces_valid(Vertex v, Vertex u) const
  {
    const Point& pu = m_.point(u);
    const Point& pv = m_.point(v);
    for(Halfedge k : halfedges_around_target(v, m_)) {
      if(m_.is_border(k))
        continue;
      const Vertex a = m_.source(k), b = m_.target(m_.next(k));
      if(a == u || b == u)
        continue;  // the faces of the collapsed edge disappear
      const Point& pa = m_.point(a);
      const Point& pb = m_.point(b);
      const Vector_3 before = CGAL::cross_product(pv - pa, pb - pa);
      const Vector_3 after = CGAL::cross_product(pu - pa, pb - pa);
      if(!(CGAL::to_double(before * after) > 0))
        return false;
      // No sliver: twice the area against the longest edge squared, the sine
      // of the smallest angle up to a factor, must not vanish.
      const double longest = (std::max)({CGAL::to_double(CGAL::squared_distance(pu, pa)),
                                         CGAL::to_double(CGAL::squared_distance(pu, pb)),
                                         CGAL::to_double(CGAL::squared_distance(pa, pb))});
      if(!(CGAL::to_double(after.squared_length()) > 1e-12 * longest * longest))
        return false;
    }
    return true;
  }

  bool collapse(std::size_t v, std::size_t u)
  {
    const Vertex vv = vertex_of_local_[v], vu = vertex_of_local_[u];
    const auto hb = halfedge(vv, vu, m_);
    if(!hb.second)
      return false;
    const Edge e = m_.edge(hb.first);
    if(!CGAL::Euler::does_satisfy_link_condition(e, m_) || !keeps_faces_valid(vv, vu))
      return false;
    // The two edges of each collapsed face merge into one; it is a feature
    // edge if either was. Which of the two CGAL keeps is documented.
    const Halfedge hh = m_.halfedge(e);
    for(Halfedge x : {hh, m_.opposite(hh)})
      if(!m_.is_border(x) && g_.feature(m_.prev(x)))
        g_.set_feature(m_.edge(m_.next(x)), true);
    const Point pu = m_.point(vu);
    const Vertex kept = CGAL::Euler::collapse_edge(e, m_);
    // The survivor is u, whichever vertex record CGAL kept.
    m_.point(kept) = pu;
    put(input_, kept, get(input_, vu));
    put(local_, kept, u);
    vertex_of_local_[u] = kept;
    collapsed_into_[v] = u;
    return true;
  }

  Mesh& m_;
  Feature_graph<Mesh>& g_;
  std::vector<char> anchor_;
  typename Mesh::template Property_map<Vertex, std::size_t> input_, local_;
  std::vector<Vertex> vertex_of_local_;
  std::vector<double> dist_;
  std::vector<std::size_t> parent_, depth_, collapsed_into_;
  std::vector<char> chain_;
};

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_CONTRACT_PARTITIONS_H
