// meshoptimizer's meshopt_simplify() as a peer of the approximation, shared by
// the benchmark programs: the input as a float soup, one run at a target
// index count, and the search of the target that gives a number of vertices.

#ifndef GSS_BENCHMARK_MESHOPT_PEER_H
#define GSS_BENCHMARK_MESHOPT_PEER_H

#include "benchmark_machine.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <vector>

namespace gss_benchmark {

// The input of meshopt_simplify(): float positions and 32-bit indices.
struct Soup
{
  std::vector<float> positions;
  std::vector<unsigned int> indices;
  std::size_t vertex_count() const { return positions.size() / 3; }
};

template <typename Mesh>
Soup to_soup(const Mesh& mesh)
{
  Soup soup;
  std::vector<unsigned int> index(mesh.num_vertices());  // by Vertex_index, removed ones included
  unsigned int n = 0;
  for(typename Mesh::Vertex_index v : vertices(mesh)) {
    index[v.idx()] = n++;
    const auto& p = mesh.point(v);
    soup.positions.insert(soup.positions.end(), {float(p.x()), float(p.y()), float(p.z())});
  }
  for(typename Mesh::Face_index f : faces(mesh))
    for(typename Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
      soup.indices.push_back(index[v.idx()]);
  return soup;
}

struct Meshopt_run
{
  std::size_t target_index_count = 0;
  std::size_t triangles = 0, vertices = 0;
  float error = 0;
  Times seconds;
  std::vector<unsigned int> indices;  // the triangles, when asked for
};

inline Meshopt_run simplify(const Soup& soup, std::size_t target_index_count, bool keep_indices = false)
{
  Meshopt_run run;
  run.target_index_count = target_index_count;
  std::vector<unsigned int> destination(soup.indices.size());
  const Stopwatch stopwatch;
  const std::size_t count =
    meshopt_simplify(destination.data(), soup.indices.data(), soup.indices.size(), soup.positions.data(),
                     soup.vertex_count(), 3 * sizeof(float), target_index_count, 1.0f, 0, &run.error);
  run.seconds = stopwatch.elapsed();
  // The vertices that meshopt_optimizeVertexFetch() would keep: the indexed ones.
  std::vector<char> used(soup.vertex_count(), 0);
  for(std::size_t i = 0; i < count; ++i)
    used[destination[i]] = 1;
  run.triangles = count / 3;
  if(keep_indices)
    run.indices.assign(destination.begin(), destination.begin() + std::ptrdiff_t(count));
  run.vertices = std::size_t(std::count(used.begin(), used.end(), 1));
  std::cerr << "  meshopt_simplify, target " << target_index_count << " indices: " << run.vertices
            << " vertices, " << run.seconds.wall << " s\n";
  return run;
}

inline double relative_difference(std::size_t a, std::size_t goal) { return (double(a) - double(goal)) / double(goal); }

// meshopt_simplify() driven to `goal` vertices: the target index count is
// rescaled by the ratio of the vertex counts until the result is within 1%.
struct Meshopt_series
{
  std::vector<Meshopt_run> runs;  // in the order they were made
  std::size_t best = 0;           // the closest to the goal
  const Meshopt_run& closest() const { return runs[best]; }
};

inline Meshopt_series simplify_to(const Soup& soup, std::size_t goal, bool keep_indices = false)
{
  Meshopt_series series;
  auto distance = [&](const Meshopt_run& r) { return std::abs(relative_difference(r.vertices, goal)); };
  // meshopt_simplify() asserts that the target is at most the input's index count.
  const std::size_t most = soup.indices.size();
  std::size_t target = (std::min)(6 * goal, most);  // a closed triangle mesh has about twice as many faces as vertices
  for(int attempt = 0; attempt < 6; ++attempt) {
    series.runs.push_back(simplify(soup, target, keep_indices));
    const Meshopt_run& r = series.runs.back();
    if(distance(r) < distance(series.closest()))
      series.best = series.runs.size() - 1;
    if(distance(r) <= 0.01 || r.vertices == 0)
      break;
    if(r.vertices < goal && target == most)
      break;  // the input itself has too few vertices: meshoptimizer cannot get closer
    target = (std::min)(most, 3 * std::size_t(std::llround(double(target) * double(goal) / double(r.vertices) / 3)));
  }
  return series;
}

} // namespace gss_benchmark

#endif // GSS_BENCHMARK_MESHOPT_PEER_H
