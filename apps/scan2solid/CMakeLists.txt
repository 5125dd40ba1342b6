# apps/scan2solid: the command-line front end of the scan module
# (modules/scan): range scans in, one watertight solid out. It adds only the
# command line, the defaults, the summary and the output files.
if(TARGET powercrust_pcl)
  add_executable(scan2solid main.cpp cli.cpp plan.cpp scan_progress.cpp output_files.cpp
                 crust_step.cpp report_content.cpp summary.cpp summary_json.cpp)
  target_link_libraries(scan2solid PRIVATE PowerCrust::scan PowerCrust::pcl powercrust_app_common
                                           PowerCrust::mesh)
  # Fallback for finding datasets/ when the binary is not in <build>/bin.
  target_compile_definitions(scan2solid PRIVATE SCAN2SOLID_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")
  install(TARGETS scan2solid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
