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

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_H

/// \file Gaussian_sphere_sampling.h
/// \brief Includes the whole public interface of the package: the named
/// parameters, `Gauss_sphere`, `detect_feature_edges()`,
/// `compute_feature_persistence()` and `approximate_triangle_mesh()`.

#include <CGAL/Gaussian_sphere_sampling/named_parameters.h>
#include <CGAL/Gaussian_sphere_sampling/Gauss_sphere.h>
#include <CGAL/Gaussian_sphere_sampling/detect_feature_edges.h>
#include <CGAL/Gaussian_sphere_sampling/compute_feature_persistence.h>
#include <CGAL/Gaussian_sphere_sampling/approximate_triangle_mesh.h>

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_H
