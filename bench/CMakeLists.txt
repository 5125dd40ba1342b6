# powercrust_bench: the full reconstruction against the CGAL floor (two
# triangulations and the poles), in one run; see README.md ("Benchmark").
add_executable(powercrust_bench floor_vs_full.cpp)
target_link_libraries(powercrust_bench PRIVATE PowerCrust::core PowerCrust::mesh CGAL::CGAL)
