# modules/pcl: pcl::PowerCrust<PointT>, a pcl::SurfaceReconstruction.
if(NOT TARGET powercrust_mesh)
  return()
endif()
add_library(powercrust_pcl src/power_crust.cpp src/result_conversion.cpp)
add_library(PowerCrust::pcl ALIAS powercrust_pcl)
set_target_properties(powercrust_pcl PROPERTIES EXPORT_NAME pcl OUTPUT_NAME powercrust_pcl)
target_include_directories(powercrust_pcl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# pcl_common (PCLBase, conversions, console) and pcl_search (the search
# classes pcl::SurfaceReconstruction holds) are all the class needs: not
# pcl_surface, whose CMake component would make every consumer load VTK.
# The PCL targets carry PCL's include folders and definitions.
target_link_libraries(powercrust_pcl PUBLIC PowerCrust::core PowerCrust::mesh
  pcl_common pcl_search)
install(TARGETS powercrust_pcl EXPORT PowerCrustTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
