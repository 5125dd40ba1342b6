# Pieces both command-line apps share: terminal progress, option parsing,
# input options, the memory limit, the HTML report and snapshot, the
# JSON summary.
add_library(powercrust_app_common STATIC terminal_progress.cpp options_cli.cpp run_summary.cpp run_json.cpp
            app_main.cpp memory_limit.cpp input_options.cpp report_outputs.cpp output_paths.cpp
            interrupt.cpp allocator_tuning.cpp)
target_include_directories(powercrust_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(powercrust_app_common PUBLIC PowerCrust::core PowerCrust::mesh PowerCrust::report)
if(TARGET CLI11::CLI11)
  target_link_libraries(powercrust_app_common PUBLIC CLI11::CLI11)
endif()
