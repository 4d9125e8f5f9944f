# Finds every third-party dependency once, as imported targets, with a readable message when one
# is missing (all of them come from Debian packages: see scripts/setup.sh).

function(dropgrid_require_package name debian_package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "dropgrid needs ${name}: install the Debian package ${debian_package} "
                        "(or run scripts/setup.sh)")
  endif()
endfunction()

dropgrid_require_package(Eigen3 libeigen3-dev 3.3 NO_MODULE)
dropgrid_require_package(CHOLMOD libsuitesparse-dev)
dropgrid_require_package(Spectra libspectra-dev)
dropgrid_require_package(nlohmann_json nlohmann-json3-dev 3.2)
dropgrid_require_package(CLI11 libcli11-dev)
dropgrid_require_package(OpenMP "the compiler's OpenMP runtime (libgomp)")

# SUNDIALS drives the time integration (CVODE, ARKODE); its CMake package exports targets for
# components Debian ships only in part, so the libraries are located directly.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h)
find_library(SUNDIALS_CVODE_LIBRARY sundials_cvode)
find_library(SUNDIALS_ARKODE_LIBRARY sundials_arkode)
find_library(SUNDIALS_NVECSERIAL_LIBRARY sundials_nvecserial)
if(NOT SUNDIALS_INCLUDE_DIR OR NOT SUNDIALS_CVODE_LIBRARY OR NOT SUNDIALS_ARKODE_LIBRARY
   OR NOT SUNDIALS_NVECSERIAL_LIBRARY)
  message(FATAL_ERROR "dropgrid needs SUNDIALS (CVODE, ARKODE): install the Debian package "
                      "libsundials-dev (or run scripts/setup.sh)")
endif()
if(NOT TARGET dropgrid_sundials)
  add_library(dropgrid_sundials INTERFACE)
  target_include_directories(dropgrid_sundials SYSTEM INTERFACE "${SUNDIALS_INCLUDE_DIR}")
  target_link_libraries(dropgrid_sundials INTERFACE "${SUNDIALS_CVODE_LIBRARY}"
                        "${SUNDIALS_ARKODE_LIBRARY}" "${SUNDIALS_NVECSERIAL_LIBRARY}")
endif()

# libyaml parses model files (its event API: io/yaml_document.cpp); it ships no CMake package.
find_path(LIBYAML_INCLUDE_DIR yaml.h)
find_library(LIBYAML_LIBRARY yaml)
if(NOT LIBYAML_INCLUDE_DIR OR NOT LIBYAML_LIBRARY)
  message(FATAL_ERROR "dropgrid needs libyaml: install the Debian package libyaml-dev (or run scripts/setup.sh)")
endif()
if(NOT TARGET dropgrid_libyaml)
  add_library(dropgrid_libyaml INTERFACE)
  target_include_directories(dropgrid_libyaml SYSTEM INTERFACE "${LIBYAML_INCLUDE_DIR}")
  target_link_libraries(dropgrid_libyaml INTERFACE "${LIBYAML_LIBRARY}")
endif()
