# I/O library: model files in, result files out. Depends on core; core never depends on it.
add_library(dropgrid_io printable.cpp text_file.cpp key_path.cpp yaml_document.cpp source_map.cpp yaml_field.cpp model_reader.cpp atomic_file.cpp run_output.cpp modes_writer.cpp results_writer.cpp vtk_series_writer.cpp
  run_folder.cpp gnuplot_chart.cpp history_plot.cpp html_report.cpp model_writer.cpp run_metadata.cpp sha256.cpp scratch_folder.cpp plan_view.cpp
  sweep_file.cpp sweep_results.cpp sweep_charts.cpp html_page.cpp design_output.cpp
  fortran_cards.cpp deck1970_reader.cpp calculix_writer.cpp calculix_sections.cpp)
add_library(dropgrid::io ALIAS dropgrid_io)
target_include_directories(dropgrid_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/dropgrid>)
target_link_libraries(dropgrid_io PUBLIC dropgrid_core PRIVATE dropgrid_libyaml nlohmann_json::nlohmann_json)
target_compile_definitions(dropgrid_io PRIVATE DROPGRID_VERSION="${PROJECT_VERSION}")
dropgrid_target_defaults(dropgrid_io)
set_target_properties(dropgrid_io PROPERTIES EXPORT_NAME io)
