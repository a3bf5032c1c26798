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

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARALLEL_FOR_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARALLEL_FOR_H

#include <CGAL/assertions.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/blocked_range.h>
#  include <tbb/parallel_for.h>
#  include <tbb/parallel_invoke.h>
#endif

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// Calls f(i) for i in [0, n), in parallel with CGAL::Parallel_tag, in ranges
// of `grain` indices at least. f must only write to the i-th element of its
// outputs, so that the result does not depend on the schedule.
template <typename ConcurrencyTag, typename F>
void for_each_index(std::size_t n, const F& f, std::size_t grain = 4096)
{
#ifndef CGAL_LINKED_WITH_TBB
  CGAL_static_assertion_msg(!(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value),
                            "Parallel_tag is enabled but TBB is unavailable.");
#else
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t i = r.begin(); i != r.end(); ++i)
                          f(i);
                      });
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i)
    f(i);
}

// Calls f() and g(), at the same time with CGAL::Parallel_tag: two stages
// that only read what they share.
template <typename ConcurrencyTag, typename F, typename G>
void invoke_both(const F& f, const G& g)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_invoke(f, g);
    return;
  }
#endif
  f();
  g();
}

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_PARALLEL_FOR_H
