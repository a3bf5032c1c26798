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
// The arrays of the working mesh and of the stages that run over it, by
// vertex, corner or face: a std::vector whose allocations of 2 MiB or more
// are, on Linux, aligned to 2 MiB and advised to be in huge pages
// (madvise(MADV_HUGEPAGE), which transparent huge pages in the "madvise" mode,
// Debian's default, wait for). Elsewhere, or below 2 MiB, the standard
// allocator's.
// Why: a call on a large mesh fills hundreds of megabytes of fresh memory,
// and each 4 KiB page costs a fault where it is first written, about 7 us on
// the virtual machines measured. On the subdivided bunny (1.2 million faces)
// to 1 % of its vertices, the error-driven call touched about 290 MB of
// fresh pages (71,000 faults, half a second of system time); in huge pages,
// with the coarse passes' entries reserved, it took 0.19 s less (2.35 ->
// 2.15 s, medians of 5 interleaved runs).
// The advice is only advice: where the system refuses it, nothing changes.

#ifndef CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_LARGE_ARRAY_H
#define CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_LARGE_ARRAY_H

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Gaussian_sphere_sampling {
namespace internal {

// Stateless: all instances are equal, as the standard allocator's.
template <typename T>
struct Large_array_allocator
{
  typedef T value_type;
  static constexpr std::size_t huge_page = std::size_t(1) << 21;
  // Whether the blocks of huge_page bytes or more are aligned to huge_page
  // and advised to be in huge pages (on Linux).
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  static constexpr bool in_huge_pages = true;
#else
  static constexpr bool in_huge_pages = false;
#endif

  Large_array_allocator() = default;
  template <typename U>
  Large_array_allocator(const Large_array_allocator<U>&) noexcept {}

  T* allocate(std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t bytes = n * sizeof(T);
    if(n <= (std::size_t(-1) / sizeof(T)) && bytes >= huge_page) {
      void* p = nullptr;
      if(::posix_memalign(&p, huge_page, bytes) != 0)
        throw std::bad_alloc();
      // The whole huge pages of the block (p is aligned to one).
      ::madvise(p, bytes & ~(huge_page - 1), MADV_HUGEPAGE);
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(n * sizeof(T) >= huge_page) {
      std::free(p);
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }
};

template <typename T, typename U>
bool operator==(const Large_array_allocator<T>&, const Large_array_allocator<U>&) { return true; }
template <typename T, typename U>
bool operator!=(const Large_array_allocator<T>&, const Large_array_allocator<U>&) { return false; }

template <typename T>
using Large_array = std::vector<T, Large_array_allocator<T>>;

} // namespace internal
} // namespace Gaussian_sphere_sampling
} // namespace CGAL

#endif // CGAL_GAUSSIAN_SPHERE_SAMPLING_INTERNAL_LARGE_ARRAY_H
