# modules/mesh: point-file readers/writers, the crust and the power shape as
# OpenMesh meshes, mesh files, atomic writes.
powercrust_module_library(mesh
  src/path_util.cpp
  src/read_error.cpp
  src/number_parse.cpp
  src/point_collector.cpp
  src/xyz_reader.cpp
  src/ply_header.cpp
  src/ply_values.cpp
  src/ply_reader.cpp
  src/point_reader.cpp
  src/point_writer.cpp
  src/temp_registry.cpp
  src/atomic_file.cpp
  src/openmesh_messages.cpp
  src/nearest_point.cpp
  src/face_adder.cpp
  src/crust_mesh.cpp
  src/medial_axis_mesh.cpp
  src/mesh_formats.cpp
  src/float_precision.cpp
  src/double_mesh_writer.cpp
  src/double_coordinates_reader.cpp
  src/mesh_writer.cpp
  src/mesh_reader.cpp
  src/surface_report.cpp
  src/openmesh_instances.cpp
)
# CGAL only for the kd-tree in src/nearest_point.cpp: private.
target_link_libraries(powercrust_mesh PUBLIC PowerCrust::core OpenMeshCore PRIVATE powercrust_cgal)
