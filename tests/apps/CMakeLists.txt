# Command-line behaviour of the apps, run as real processes.

# apps/common pieces that can be tested without a process.
if(TARGET powercrust_app_common)
  powercrust_add_test(app_common_tests memory_limit_test.cpp solid_exit_code_test.cpp)
  target_link_libraries(app_common_tests PRIVATE powercrust_app_common)
endif()
if(TARGET powercrust)
  add_test(NAME powercrust_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/powercrust_cli.sh $<TARGET_FILE:powercrust>)
  set_tests_properties(powercrust_cli PROPERTIES TIMEOUT 300)
endif()

# Every bad input through both apps; writes the table docs/bad_inputs.md is
# copied from to <build>/bad_inputs.md.
if(TARGET powercrust AND TARGET scan2solid)
  add_test(NAME bad_inputs
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.sh $<TARGET_FILE:powercrust>
                   $<TARGET_FILE:scan2solid> ${CMAKE_BINARY_DIR}/bad_inputs.md)
  set_tests_properties(bad_inputs PROPERTIES TIMEOUT 600)
endif()

# Killing powercrust mid-write (SIGINT, SIGTERM, SIGKILL) leaves no output.
if(TARGET powercrust)
  add_test(NAME interrupt_write
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_write.sh $<TARGET_FILE:powercrust>)
  set_tests_properties(interrupt_write PROPERTIES TIMEOUT 600)
  # Ctrl-C while the library runs cancels it (apps/common/interrupt.h).
  add_test(NAME interrupt_run
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_run.sh $<TARGET_FILE:powercrust>)
  set_tests_properties(interrupt_run PROPERTIES TIMEOUT 300)
endif()
