# modules/core: the power crust algorithm alone (CGAL + Eigen, no I/O).
add_library(powercrust_core
  src/options.cpp
  src/input_preparation.cpp
  src/delaunay_poles.cpp
  src/power_diagram.cpp
  src/labeling.cpp
  src/crust_extraction.cpp
  src/crust_cleanup.cpp
  src/intentional_holes.cpp
  src/offset_surface.cpp
  src/medial_axis_simplification.cpp
  src/power_shape.cpp
  src/surface_check.cpp
  src/reconstruct.cpp
)
add_library(PowerCrust::core ALIAS powercrust_core)
set_target_properties(powercrust_core PROPERTIES EXPORT_NAME core OUTPUT_NAME powercrust_core)
target_include_directories(powercrust_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(powercrust_core PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)
install(TARGETS powercrust_core EXPORT PowerCrustTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
