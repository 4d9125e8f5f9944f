# Element library: depends on Eigen only.
add_library(dropgrid_elements grid_member.cpp vertical_link.cpp lumped_mass.cpp nodal_load.cpp)
add_library(dropgrid::elements ALIAS dropgrid_elements)
target_include_directories(dropgrid_elements PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/dropgrid>)
target_link_libraries(dropgrid_elements PUBLIC Eigen3::Eigen)
dropgrid_target_defaults(dropgrid_elements)
set_target_properties(dropgrid_elements PROPERTIES EXPORT_NAME elements)
