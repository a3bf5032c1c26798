# Wiring of CGAL and TBB shared by the package's own build and its installed
# package config (Gaussian_sphere_samplingConfig.cmake), so that a program gets
# the same flags whether it is built here or links the installed package.
#
# Why the include order matters: the package registers its named parameters
# with an overlay of CGAL/STL_Extension/internal/parameters_interface.h that
# uses #include_next, so the overlay folder must be searched before CGAL's. GCC
# and Clang search every -I folder before every -isystem folder, whatever their
# order on the command line; among folders of the same kind, CMake keeps the
# link order. The overlay is therefore made a -I folder and CGAL's folders
# -isystem ones, which holds in either link order and wherever CGAL lives. A
# CGAL in /usr/include (Debian's) is searched last anyway: CMake passes no flag
# for it.

# Marks the include folders of CGAL::CGAL as system ones for every consumer,
# also for those that set NO_SYSTEM_FROM_IMPORTED (CGAL's developer mode does):
# INTERFACE_SYSTEM_INCLUDE_DIRECTORIES is honoured regardless of it.
function(gss_cgal_includes_as_system)
  get_target_property(cgal CGAL::CGAL ALIASED_TARGET)
  if(NOT cgal)
    set(cgal CGAL::CGAL)
  endif()
  get_target_property(dirs ${cgal} INTERFACE_INCLUDE_DIRECTORIES)
  get_target_property(system_dirs ${cgal} INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  if(dirs AND NOT system_dirs STREQUAL dirs)
    set_property(TARGET ${cgal} PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${dirs}")
  endif()
endfunction()

# Makes the overlay folder of the imported target `target` a -I folder: the
# include folders of an imported target are system ones by default, which
# would put the overlay after CGAL's folders when a program links CGAL::CGAL
# first. The package's other folder, `include_dir`, stays a system one, as
# usual for an installed library.
function(gss_overlay_before_cgal target include_dir)
  set(overlay "${include_dir}/CGAL/Gaussian_sphere_sampling/internal/np_overlay")
  if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.25)
    set_property(TARGET ${target} PROPERTY SYSTEM FALSE)
  elseif(CMAKE_VERSION VERSION_GREATER_EQUAL 3.23)
    set_property(TARGET ${target} PROPERTY IMPORTED_NO_SYSTEM TRUE)
  else()
    # No way to make an imported folder non-system: pass the overlay as a plain
    # -I option instead (not exercised by the test suite, which runs CMake 3.25).
    get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
    list(REMOVE_ITEM dirs "${overlay}")
    set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${dirs}")
    set_property(TARGET ${target} APPEND PROPERTY INTERFACE_COMPILE_OPTIONS "-I${overlay}")
  endif()
  set_property(TARGET ${target} PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${include_dir}")
endfunction()

# Sets `result` to TRUE when TBB is found and CGAL's target CGAL::TBB_support
# (which defines CGAL_LINKED_WITH_TBB, needed by CGAL::Parallel_tag) exists.
# TBB is optional: without it, CGAL::Sequential_tag still works, so a missing
# TBB must not fail find_package(Gaussian_sphere_sampling) as find_dependency
# would.
function(gss_find_tbb result)
  if(NOT TARGET CGAL::TBB_support)
    find_package(TBB QUIET)
    if(TBB_FOUND)
      include(CGAL_TBB_support)
    endif()
  endif()
  if(TARGET CGAL::TBB_support)
    set(${result} TRUE PARENT_SCOPE)
  else()
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
