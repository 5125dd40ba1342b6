# pcl_chain: a PCL pipeline ending in pcl::PowerCrust (see main.cpp).
if(NOT TARGET powercrust_pcl)
  return()
endif()
add_executable(pcl_chain main.cpp load_cloud.cpp)
target_link_libraries(pcl_chain PRIVATE PowerCrust::pcl PowerCrust::mesh pcl_io pcl_filters)
if(TARGET CLI11::CLI11)
  target_link_libraries(pcl_chain PRIVATE CLI11::CLI11)
endif()
