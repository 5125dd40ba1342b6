# modules/pcl: pcl::PowerCrust<PointT>, a pcl::SurfaceReconstruction.
if(NOT TARGET powercrust_mesh)
  return()
endif()
powercrust_module_library(pcl src/power_crust.cpp src/result_conversion.cpp)
# pcl_common (PCLBase, conversions, console) and pcl_search (the search
# classes pcl::SurfaceReconstruction holds) are all the class needs: not
# pcl_surface, whose CMake component would make every consumer load VTK.
# The PCL targets carry PCL's include folders and definitions.
target_link_libraries(powercrust_pcl PUBLIC PowerCrust::core PowerCrust::mesh
  pcl_common pcl_search)
