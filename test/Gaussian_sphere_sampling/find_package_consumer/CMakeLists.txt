# Another CMake project using the installed package: find_package and one target.
cmake_minimum_required(VERSION 3.16)
project(gss_consumer CXX)
option(CONSUMER_LINK_ORDER_ONLY "Build only the two programs that link CGAL::CGAL and the package in both orders" OFF)

find_package(CGAL REQUIRED)
find_package(Gaussian_sphere_sampling REQUIRED)

# The package's named parameters must reach CGAL whichever target comes first.
add_executable(link_cgal_first link_order.cpp)
target_link_libraries(link_cgal_first PRIVATE CGAL::CGAL CGAL::Gaussian_sphere_sampling)
add_executable(link_package_first link_order.cpp)
target_link_libraries(link_package_first PRIVATE CGAL::Gaussian_sphere_sampling CGAL::CGAL)

if(NOT CONSUMER_LINK_ORDER_ONLY)
  add_executable(consumer consumer.cpp)
  target_link_libraries(consumer PRIVATE CGAL::Gaussian_sphere_sampling)
endif()
