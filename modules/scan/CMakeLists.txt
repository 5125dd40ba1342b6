# modules/scan: range scans in, one posed and merged point cloud out
# (outlier removal, pose finding for scans without poses, registration,
# merge). Needs PCL and PowerCrust::core only (no mesh module): a PCL user
# calls it without the scan2solid app. PCL headers (slow to compile) appear
# only in the sources listed under "# PCL" and in scan_chain.h, the PCL-typed
# interface; no other header includes them.
powercrust_module_library(scan
  src/conf_file.cpp
  src/conf_writer.cpp
  src/scan_pose.cpp
  src/pose_difference.cpp
  src/scan.cpp
  src/range_grid_normals.cpp
  src/xyz_points.cpp
  src/stage.cpp
  src/matches.cpp
  src/point_to_plane.cpp
  src/icp.cpp
  src/overlap_graph.cpp
  src/pose_graph.cpp
  src/joint_alignment.cpp
  src/registration.cpp
  src/scan_merge.cpp
  src/pose_search.cpp
  src/pipeline.cpp
  src/handle_support.cpp
  # PCL
  src/ply_points_pcl.cpp
  src/pcd_points.cpp
  src/scan_surface.cpp
  src/pcl_icp.cpp
  src/lum_alignment.cpp
  src/outlier_filter.cpp
  src/coarse_alignment.cpp
  src/scan_chain.cpp
  src/pcl_console.cpp
)
target_link_libraries(powercrust_scan PUBLIC PowerCrust::core Eigen3::Eigen pcl_common
  PRIVATE pcl_io pcl_search pcl_kdtree pcl_features pcl_filters pcl_registration FLANN::FLANN
  powercrust_cgal)
# GCC 12's -Warray-bounds misfires inside Eigen's Umeyama, which PCL's SVD
# transformation estimation (used by SampleConsensusPrerejective)
# and ICP instantiate: a known false positive in headers this project does
# not own.
set_source_files_properties(src/coarse_alignment.cpp src/pcl_icp.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
