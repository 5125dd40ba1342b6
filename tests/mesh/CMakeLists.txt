# Tests of modules/mesh. Suite names start with "mesh_" so that
# `ctest -R mesh` selects them.
powercrust_add_test(powercrust_mesh_tests
  test_support.cpp
  ply_builder.cpp
  point_read_test.cpp
  point_errors_test.cpp
  point_write_test.cpp
  crust_mesh_test.cpp
  medial_axis_test.cpp
  mesh_io_test.cpp
  atomic_file_test.cpp
  far_coordinates_test.cpp
)
target_link_libraries(powercrust_mesh_tests PRIVATE PowerCrust::mesh powercrust_test_support)
