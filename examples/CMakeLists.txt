# Small programs that show the libraries in use; built into <build>/bin.
add_subdirectory(pcl_chain)
