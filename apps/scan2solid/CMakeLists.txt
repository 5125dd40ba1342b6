# apps/scan2solid: Cyberware-style range scans (Stanford .conf) -> one clean
# point cloud -> watertight power crust.
#
# scan2solid_pipeline is the scan side alone (reading, outlier removal,
# registration, merging, reports); it needs only PCL and PowerCrust::core, so
# it builds and is tested without the mesh module. PCL headers (slow to compile)
# appear only in the files listed under "# PCL", never in a header.
add_library(scan2solid_pipeline STATIC
  conf_file.cpp
  scan_pose.cpp
  scan.cpp
  stage.cpp
  matches.cpp
  point_to_plane.cpp
  icp.cpp
  overlap_graph.cpp
  registration.cpp
  scan_merge.cpp
  pipeline.cpp
  summary.cpp
  summary_json.cpp
  # PCL
  ply_points_pcl.cpp
  scan_surface.cpp
  lum_alignment.cpp
  outlier_filter.cpp
  pcl_console.cpp
)
target_include_directories(scan2solid_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(scan2solid_pipeline SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(scan2solid_pipeline PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(scan2solid_pipeline PUBLIC PowerCrust::core Eigen3::Eigen PRIVATE ${PCL_LIBRARIES})

# The app needs the mesh module (point-file reading, mesh writing).
if(TARGET powercrust_mesh)
  add_executable(scan2solid main.cpp cli.cpp plan.cpp scan_progress.cpp output_files.cpp
                 report_content.cpp)
  target_link_libraries(scan2solid PRIVATE scan2solid_pipeline powercrust_app_common PowerCrust::mesh)
  # Fallback for finding datasets/ when the binary is not in <build>/bin.
  target_compile_definitions(scan2solid PRIVATE SCAN2SOLID_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")
  install(TARGETS scan2solid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
