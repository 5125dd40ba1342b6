# modules/core: the power crust algorithm alone (CGAL + Eigen, no I/O).
powercrust_module_library(core
  src/options.cpp
  src/input_preparation.cpp
  src/outlier_removal.cpp
  src/noise_smoothing.cpp
  src/edge_sides.cpp
  src/edge_samples.cpp
  src/noise_estimate.cpp
  src/nearest_samples.cpp
  src/local_quadric.cpp
  src/delaunay_poles.cpp
  src/pole_choice.cpp
  src/pole_thinning.cpp
  src/power_diagram.cpp
  src/label_evidence.cpp
  src/labeling.cpp
  src/normal_evidence.cpp
  src/label_settling.cpp
  src/small_handle_removal.cpp
  src/thin_handle_removal.cpp
  src/cluster_join.cpp
  src/stray_pieces.cpp
  src/handle_locations.cpp
  src/sharp_corners.cpp
  src/crust_extraction.cpp
  src/crust_cleanup.cpp
  src/triangle_intersections.cpp
  src/triangle_intersections_update.cpp
  src/crust_region.cpp
  src/self_intersection_repair.cpp
  src/written_crust.cpp
  src/near_sheet_push.cpp
  src/intentional_holes.cpp
  src/offset_surface.cpp
  src/medial_axis_simplification.cpp
  src/power_shape.cpp
  src/surface_check.cpp
  src/reconstruct.cpp
)
target_link_libraries(powercrust_core PUBLIC Eigen3::Eigen PRIVATE powercrust_cgal)
# GUDHI (header-only, Debian libgudhi-dev, in the system include path)
# counts the persistent loops of the labeled cells.
find_path(GUDHI_INCLUDE_DIR gudhi/Persistent_cohomology.h REQUIRED)
