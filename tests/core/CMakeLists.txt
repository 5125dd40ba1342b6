powercrust_add_test(core_tests
  test_surface_check.cpp
  test_crust_shapes.cpp
  test_poles.cpp
  test_degenerate_input.cpp
  test_practical_parts.cpp
  test_noise_estimate.cpp
  test_pole_thinning.cpp
  test_small_handle_removal.cpp
  test_handle_locations.cpp
  test_sharp_corners.cpp
  test_edge_sides.cpp
  test_nearest_samples.cpp
  test_stray_pieces.cpp
  test_valid_solid.cpp
  test_self_intersection_repair.cpp
  test_triangle_intersections.cpp
  test_thread_count.cpp
  test_label_settling.cpp
  test_normal_evidence.cpp
  test_off_surface_outliers.cpp
  test_clean_edge_points.cpp
  test_edge_point_poles.cpp)
target_link_libraries(core_tests PRIVATE powercrust_test_support PowerCrust::core)
# test_triangle_intersections checks an internal step against CGAL directly.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/modules/core/src)

# Its own executable: progress and cancellation, quick to build alone.
powercrust_add_test(core_cancel_tests test_cancellation.cpp)
target_link_libraries(core_cancel_tests PRIVATE PowerCrust::core)
