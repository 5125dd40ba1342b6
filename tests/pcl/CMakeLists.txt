# Tests of modules/pcl (pcl::PowerCrust), examples/pcl_chain, the installed
# package, and apps/decimate_crust. Suite names start with "pcl_" or
# "decimate_" so that `ctest -R "pcl|decimat"` selects them.
if(TARGET crust_decimation)
  powercrust_add_test(decimate_crust_tests
    process_support.cpp
    decimate_crust_test.cpp
    decimate_crust_cli_test.cpp
  )
  target_link_libraries(decimate_crust_tests PRIVATE crust_decimation powercrust_test_support)
  target_compile_definitions(decimate_crust_tests
    PRIVATE DECIMATE_CRUST_EXECUTABLE="$<TARGET_FILE:decimate_crust>")
  add_dependencies(decimate_crust_tests decimate_crust)
endif()

if(NOT TARGET powercrust_pcl)
  return()
endif()

powercrust_add_test(powercrust_pcl_tests
  pcl_test_clouds.cpp
  power_crust_types_test.cpp
  power_crust_input_test.cpp
  power_crust_outputs_test.cpp
)
target_link_libraries(powercrust_pcl_tests PRIVATE PowerCrust::pcl powercrust_test_support)

if(TARGET pcl_chain)
  powercrust_add_test(pcl_chain_tests pcl_test_clouds.cpp process_support.cpp pcl_chain_test.cpp)
  target_link_libraries(pcl_chain_tests PRIVATE PowerCrust::mesh powercrust_test_support pcl_io)
  target_compile_definitions(pcl_chain_tests PRIVATE PCL_CHAIN_EXECUTABLE="$<TARGET_FILE:pcl_chain>")
  add_dependencies(pcl_chain_tests pcl_chain)
endif()

# Installs this build tree and builds tests/pcl/consumer against it: about a
# minute, most of it compiling PCL's headers.
add_test(NAME pcl_installed_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${PROJECT_SOURCE_DIR})
set_tests_properties(pcl_installed_consumer PROPERTIES TIMEOUT 600 LABELS install)
