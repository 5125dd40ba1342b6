# powercrust_module_library(NAME SOURCES...): the library powercrust_NAME
# of modules/NAME, exported as PowerCrust::NAME, with its include/ folder
# public (and installed) and src/ private.
function(powercrust_module_library name)
  set(target powercrust_${name})
  add_library(${target} ${ARGN})
  add_library(PowerCrust::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  install(TARGETS ${target} EXPORT PowerCrustTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
