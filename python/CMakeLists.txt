# The Python module `dropgrid` (issue 17): the pybind11 extension dropgrid._dropgrid and the
# package's Python files, assembled in BUILD/python/dropgrid/ (importable with
# PYTHONPATH=BUILD/python) and installed into PREFIX/lib/python3.X/dist-packages/dropgrid
# (on Debian's python3's path for PREFIX /usr/local; set PYTHONPATH for another PREFIX).
pybind11_add_module(dropgrid_python MODULE NO_EXTRAS bindings.cpp)  # no LTO: its serial-compilation note
set_target_properties(dropgrid_python PROPERTIES OUTPUT_NAME _dropgrid LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/dropgrid)
target_include_directories(dropgrid_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dropgrid_python PRIVATE dropgrid_io)
dropgrid_target_defaults(dropgrid_python)

set(DROPGRID_PYTHON_FILES dropgrid/__init__.py dropgrid/__init__.pyi dropgrid/py.typed)
set(copied)
foreach(f IN LISTS DROPGRID_PYTHON_FILES)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_CURRENT_BINARY_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND copied ${CMAKE_CURRENT_BINARY_DIR}/${f})
endforeach()
add_custom_target(dropgrid_python_files ALL DEPENDS ${copied})
add_dependencies(dropgrid_python dropgrid_python_files)

set(DROPGRID_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS dropgrid_python LIBRARY DESTINATION ${DROPGRID_PYTHON_INSTALL_DIR}/dropgrid)
foreach(f IN LISTS DROPGRID_PYTHON_FILES)
  install(FILES ${f} DESTINATION ${DROPGRID_PYTHON_INSTALL_DIR}/dropgrid)
endforeach()
