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
// The named parameters this package adds to CGAL's list. No include guard: like
// CGAL's own list, this file is expanded once for each meaning given to the
// macro CGAL_add_named_parameter (tag enum, member function, free function).
// Were the package merged into CGAL, these lines would move into
// CGAL/STL_Extension/internal/parameters_interface.h and the overlay that
// includes this file would go.

CGAL_add_named_parameter(gauss_sphere_level_t, gauss_sphere_level, gauss_sphere_level)
CGAL_add_named_parameter(gauss_sphere_t, gauss_sphere, gauss_sphere)
CGAL_add_named_parameter(face_gauss_triangle_t, face_gauss_triangle, face_gauss_triangle_map)
CGAL_add_named_parameter(max_normal_deviation_t, max_normal_deviation, max_normal_deviation)
CGAL_add_named_parameter(anchor_vertices_t, anchor_vertices, anchor_vertices)
CGAL_add_named_parameter(target_number_of_vertices_t, target_number_of_vertices, target_number_of_vertices)
CGAL_add_named_parameter(max_error_t, max_error, max_error)
CGAL_add_named_parameter(flip_edges_t, flip_edges, flip_edges)
CGAL_add_named_parameter(min_removed_fraction_t, min_removed_fraction, min_removed_fraction)
CGAL_add_named_parameter(merge_single_face_partitions_t, merge_single_face_partitions, merge_single_face_partitions)
