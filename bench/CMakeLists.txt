# powercrust_bench: the full reconstruction against the CGAL floor (two
# triangulations and the poles), in one run; see README.md ("Benchmark").
add_executable(powercrust_bench floor_vs_full.cpp shape_samples.cpp)
target_link_libraries(powercrust_bench PRIVATE PowerCrust::core PowerCrust::mesh powercrust_cgal)

# noise_cost: what Options::noise_auto costs, the estimate on clean samples
# and the denoising on noisy ones, beside the reconstruction (README.md).
add_executable(noise_cost noise_cost.cpp shape_samples.cpp)
target_link_libraries(noise_cost PRIVATE PowerCrust::core powercrust_cgal)
target_compile_definitions(noise_cost PRIVATE CGAL_EIGEN3_ENABLED)  # jet fitting

# powercrust_compare: the app against the original program, CGAL's
# advancing-front reconstruction and the Delaunay triangulation alone, in
# one run (see README.md, "Speed against other programs").
add_executable(powercrust_compare compare_main.cpp child_process.cpp reference_runs.cpp
                                  shape_samples.cpp)
target_link_libraries(powercrust_compare PRIVATE PowerCrust::mesh powercrust_cgal)
target_compile_definitions(powercrust_compare PRIVATE POWERCRUST_APP="$<TARGET_FILE:powercrust>")
add_dependencies(powercrust_compare powercrust)

# registration_compare: the scan module's own point-to-plane ICP against
# PCL's IterativeClosestPointWithNormals, in one run (README.md, "scan2solid").
add_executable(registration_compare registration_compare.cpp)
target_link_libraries(registration_compare PRIVATE PowerCrust::scan)
if(TARGET CLI11::CLI11)
  target_link_libraries(registration_compare PRIVATE CLI11::CLI11)
endif()
