# The dropgrid command-line program.
add_executable(dropgrid main.cpp modes_command.cpp run_command.cpp plot_command.cpp report_command.cpp generate_command.cpp)
target_link_libraries(dropgrid PRIVATE dropgrid_io CLI11::CLI11)
dropgrid_target_defaults(dropgrid)
