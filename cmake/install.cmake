# Installs headers, libraries and PowerCrustConfig.cmake so that a consumer
# can find_package(PowerCrust) and link PowerCrust::core / ::mesh / ::pcl.
# The libraries install themselves (install(TARGETS ... EXPORT
# PowerCrustTargets) and their include/ folders in modules/*/CMakeLists.txt);
# this file adds what turns them into a package. tests/pcl/consumer_test.sh
# checks the result from the outside.
include(CMakePackageConfigHelpers)
set(POWERCRUST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/PowerCrust)

# Every public header needs C++17 (inline constexpr, nested namespaces);
# saying so on the targets hands it to consumers through the export.
foreach(target powercrust_core powercrust_mesh powercrust_report powercrust_pcl powercrust_scan)
  if(TARGET ${target})
    target_compile_features(${target} PUBLIC cxx_std_17)
  endif()
endforeach()

install(EXPORT PowerCrustTargets NAMESPACE PowerCrust:: DESTINATION ${POWERCRUST_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/PowerCrustConfig.cmake.in
  ${CMAKE_BINARY_DIR}/PowerCrustConfig.cmake INSTALL_DESTINATION ${POWERCRUST_CMAKE_DIR})
# 0.x: a new minor version may break the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/PowerCrustConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/PowerCrustConfig.cmake
              ${CMAKE_BINARY_DIR}/PowerCrustConfigVersion.cmake
        DESTINATION ${POWERCRUST_CMAKE_DIR})
