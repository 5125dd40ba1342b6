# Installs headers, libraries and PowerCrustConfig.cmake so that a consumer
# can find_package(PowerCrust) and link PowerCrust::core / ::mesh / ::pcl.
include(CMakePackageConfigHelpers)
set(POWERCRUST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/PowerCrust)
install(EXPORT PowerCrustTargets NAMESPACE PowerCrust:: DESTINATION ${POWERCRUST_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/PowerCrustConfig.cmake.in
  ${CMAKE_BINARY_DIR}/PowerCrustConfig.cmake INSTALL_DESTINATION ${POWERCRUST_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/PowerCrustConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/PowerCrustConfig.cmake
              ${CMAKE_BINARY_DIR}/PowerCrustConfigVersion.cmake
        DESTINATION ${POWERCRUST_CMAKE_DIR})
