# Command-line behaviour of the apps, run as real processes.
if(TARGET powercrust)
  add_test(NAME powercrust_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/powercrust_cli.sh $<TARGET_FILE:powercrust>)
  set_tests_properties(powercrust_cli PROPERTIES TIMEOUT 300)
endif()
