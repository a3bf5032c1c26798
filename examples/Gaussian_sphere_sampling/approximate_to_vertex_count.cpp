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
// The error-driven mode: a Surface_mesh approximated down to a number of
// vertices, the Gauss sphere's skeleton kept, and the Hausdorff distance of
// the result to the input.
// Usage: approximate_to_vertex_count mesh vertices
// Exit codes: 0 success, 1 bad arguments, 2 unreadable or unsuitable mesh,
// 4 the output is not a valid 2-manifold.

#include <CGAL/Gaussian_sphere_sampling.h>

#include "read_example_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace GSS = CGAL::Gaussian_sphere_sampling;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  if(argc != 3) {
    std::cerr << "usage: " << argv[0] << " mesh vertices\n";
    return 1;
  }
  std::size_t target = 0;
  try {
    std::size_t used = 0;
    target = std::stoul(argv[2], &used);
    if(used != std::string(argv[2]).size() || target == 0 || argv[2][0] == '-')
      throw std::invalid_argument(argv[2]);
  } catch(const std::exception&) {
    std::cerr << "error: the vertex count must be a positive integer\n";
    return 1;
  }
  Mesh mesh;
  if(!read_example_mesh(argv[1], mesh))
    return 2;

  std::vector<K::Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  bool reached = false;
  bool valid = false;
  try {
    valid = GSS::approximate_triangle_mesh(
      mesh, CGAL::parameters::target_number_of_vertices(target)
              .anchors(std::back_inserter(points)).triangles(std::back_inserter(triangles))
              .visitor([&](const GSS::Approximation_iteration& it) { reached = it.target_reached; }));
  } catch(const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  std::cout << "input: " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n"
            << "output: " << points.size() << " vertices, " << triangles.size() << " faces"
            << (reached ? "" : " (the boundaries and the surface's validity allow no fewer vertices)") << "\n";
  if(!valid) {
    std::cerr << "error: the output is not a valid 2-manifold\n";
    return 4;
  }
  Mesh out;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, out);
  const CGAL::Bbox_3 b = PMP::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                                    CGAL::square(b.zmax() - b.zmin()));
  const double h = PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(mesh, out, 1e-4 * diagonal);
  std::cout << "Hausdorff distance: " << h << " (" << 100 * h / diagonal << " % of the bounding box diagonal)\n";
  return 0;
}
