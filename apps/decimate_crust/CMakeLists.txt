# apps/decimate_crust: a crust mesh -> fewer triangles (OpenMesh's decimater).
# crust_decimation is the work alone, so that tests call it directly.
if(NOT TARGET powercrust_mesh OR NOT TARGET OpenMeshTools)
  return()
endif()
add_library(crust_decimation STATIC mesh_conversion.cpp property_transfer.cpp crust_decimation.cpp)
target_include_directories(crust_decimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crust_decimation PUBLIC PowerCrust::mesh PRIVATE OpenMeshTools)

add_executable(decimate_crust main.cpp)
target_link_libraries(decimate_crust PRIVATE crust_decimation powercrust_app_common)
if(TARGET CLI11::CLI11)
  target_link_libraries(decimate_crust PRIVATE CLI11::CLI11)
endif()
install(TARGETS decimate_crust RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
