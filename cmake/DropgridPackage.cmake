# Installs dropgrid's libraries and a CMake package, so that another project can say
#   find_package(dropgrid REQUIRED)
#   target_link_libraries(app PRIVATE dropgrid::io)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(dropgrid_sundials PROPERTIES EXPORT_NAME sundials)
set_target_properties(dropgrid_libyaml PROPERTIES EXPORT_NAME libyaml)
install(TARGETS dropgrid_elements dropgrid_core dropgrid_generators dropgrid_io dropgrid_sundials dropgrid_libyaml dropgrid
        EXPORT dropgridTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer elements core io)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dropgrid/${layer}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "sundials" EXCLUDE)  # core/ode/sundials/: internal
endforeach()
install(EXPORT dropgridTargets NAMESPACE dropgrid:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dropgrid)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/dropgridConfig.cmake.in
  ${PROJECT_BINARY_DIR}/dropgridConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dropgrid)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dropgridConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/dropgridConfig.cmake ${PROJECT_BINARY_DIR}/dropgridConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/cmake/FindCHOLMOD.cmake ${PROJECT_SOURCE_DIR}/cmake/DropgridDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dropgrid)
