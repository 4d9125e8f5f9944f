# Core library, in rooms (docs/architecture.md): linalg/ (sparse kernels, CHOLMOD, supernodal and
# block solves, CG, threads) <- model/ (model data, validation, DOFs, assembly) <- structure/
# (the condensed structure, modes) <- drop/ (pads, impact equations, the run) <- design/ (cushion
# sizing proved by runs), with ode/ (the ODE
# contract and the one SUNDIALS adapter) beside them. Never includes io/. SUNDIALS is linked
# PRIVATE: no installed header names a SUNDIALS type (core/ode/sundials/ is internal).
add_library(dropgrid_core
  linalg/parallel.cpp linalg/blas_threads.cpp linalg/sparse_kernels.cpp linalg/sparse_cholesky.cpp
  linalg/supernodal_solve.cpp linalg/block_cholesky.cpp linalg/conjugate_gradient.cpp
  model/model.cpp model/model_warnings.cpp model/rigid_drop.cpp model/validate.cpp model/element_list.cpp model/dof_map.cpp model/assembly.cpp
  model/partitioned_matrix.cpp model/section_shape.cpp model/member_properties.cpp model/drop_attitude.cpp
  structure/condensed_stiffness.cpp structure/dense_condensation.cpp structure/structural_system.cpp
  structure/modal_analysis.cpp
  ode/time_integrator.cpp ode/sundials/vector_kernels.cpp ode/damped_mode.cpp ode/piece_propagator.cpp
  ode/exact_integrator.cpp
  signal/cfc_filter.cpp signal/filtered_peaks.cpp
  sweep/sweep_plan.cpp
  design/pad_distribution.cpp design/cushion_design.cpp
  drop/cushion_pad.cpp drop/drop_problem.cpp drop/massless_resolver.cpp drop/run_tracker.cpp drop/event_window.cpp drop/integration_limits.cpp drop/integrator_choice.cpp drop/drop_simulation.cpp)
add_library(dropgrid::core ALIAS dropgrid_core)
target_include_directories(dropgrid_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/dropgrid>)
target_link_libraries(dropgrid_core
  PUBLIC dropgrid_elements Eigen3::Eigen
  PRIVATE dropgrid_sundials CHOLMOD::CHOLMOD Spectra::Spectra OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
dropgrid_target_defaults(dropgrid_core)
set_target_properties(dropgrid_core PROPERTIES EXPORT_NAME core)

add_subdirectory(generators)
