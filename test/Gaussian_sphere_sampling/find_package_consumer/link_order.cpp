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

// A lean translation unit that compiles only if the package's named parameters
// are registered with CGAL; built twice by the consumer project, linking
// CGAL::CGAL before and after CGAL::Gaussian_sphere_sampling.
#include <CGAL/Gaussian_sphere_sampling/named_parameters.h>

int main()
{
  const auto np = CGAL::parameters::random_seed(1).gauss_sphere_level(2);
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return choose_parameter(get_parameter(np, CGAL::internal_np::gauss_sphere_level), 0) == 2 ? 0 : 1;
}
