# Core library: model, DOFs, assembly, CHOLMOD condensation, modal analysis (later: integrators).
# Never includes io/.
add_library(dropgrid_core
  model.cpp element_list.cpp dof_map.cpp parallel.cpp assembly.cpp sparse_kernels.cpp
  partitioned_matrix.cpp sparse_cholesky.cpp condensed_stiffness.cpp dense_condensation.cpp
  structural_system.cpp supernodal_solve.cpp block_cholesky.cpp modal_analysis.cpp grid_generator.cpp ladder_generator.cpp
  platform_generator.cpp report_rule_pads.cpp blas_threads.cpp huge_pages.cpp
  conjugate_gradient.cpp cushion_pad.cpp drop_problem.cpp drop_simulation.cpp sundials/time_integrator.cpp sundials/vector_kernels.cpp)
add_library(dropgrid::core ALIAS dropgrid_core)
target_include_directories(dropgrid_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/dropgrid>)
target_link_libraries(dropgrid_core
  PUBLIC dropgrid_elements Eigen3::Eigen dropgrid_sundials
  PRIVATE CHOLMOD::CHOLMOD Spectra::Spectra OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
dropgrid_target_defaults(dropgrid_core)
set_target_properties(dropgrid_core PROPERTIES EXPORT_NAME core)
