# Shared test helpers: shapes with known truth, distances to them.
add_library(powercrust_test_support STATIC shapes.cpp sharp_shapes.cpp surface_distance.cpp
            self_intersections.cpp)
target_include_directories(powercrust_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(powercrust_test_support PUBLIC PowerCrust::core PRIVATE powercrust_cgal)
