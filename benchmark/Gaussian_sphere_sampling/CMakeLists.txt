# Benchmark programs, run by hand (see the header comment of each); they are not
# part of the test suite.
add_executable(classification_throughput classification_throughput.cpp)
gss_program(classification_throughput)
