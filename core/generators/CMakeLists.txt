# Model sources: vehicles and benchmark grids built in code (dropgrid generate). They produce a
# Model and run core's validation on it; they know nothing of the numerics.
add_library(dropgrid_generators grid_generator.cpp ladder_generator.cpp platform_generator.cpp
  report_rule_pads.cpp)
add_library(dropgrid::generators ALIAS dropgrid_generators)
target_include_directories(dropgrid_generators PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/dropgrid>)
target_link_libraries(dropgrid_generators PUBLIC dropgrid_core)
dropgrid_target_defaults(dropgrid_generators)
set_target_properties(dropgrid_generators PROPERTIES EXPORT_NAME generators)
