add_subdirectory(common)
add_subdirectory(powercrust)
add_subdirectory(scan2solid)
add_subdirectory(decimate_crust)
