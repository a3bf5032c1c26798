# Another CMake project using the installed package: find_package and one target.
cmake_minimum_required(VERSION 3.16)
project(gss_consumer CXX)
find_package(Gaussian_sphere_sampling REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Gaussian_sphere_sampling)
