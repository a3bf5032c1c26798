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
// Overlay of CGAL's list of named parameters. CGAL builds its named-parameter
// class by expanding this one file (three times, with three meanings of the
// macro CGAL_add_named_parameter), so a tag added to the file becomes a member
// of CGAL::Named_function_parameters and a free function of CGAL::parameters,
// and chains with CGAL's own tags in any order. Placed on the include path
// before CGAL's own headers, this overlay expands CGAL's list, then ours.
// No include guard, for the same reason as the file it stands in for.

#if defined(__GNUC__)
#  pragma GCC system_header  // #include_next is a GNU extension that -Wpedantic reports
#endif

#include_next <CGAL/STL_Extension/internal/parameters_interface.h>
#include <CGAL/Gaussian_sphere_sampling/internal/parameters_interface.h>
