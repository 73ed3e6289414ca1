# The `depict` Python package: pybind11 bindings over the library (python/src/) and the pure-Python
# part (python/depict/), assembled in ${CMAKE_BINARY_DIR}/python/depict so that
# PYTHONPATH=build/python imports it from the build tree (tests, docs walkthrough); setup.py
# installs the same files into a user's environment.
#
# The interpreter is Debian's python3 (numpy, pytest, skimage come from apt): a python3 earlier
# on PATH (pyenv, conda) has none of them. -DPython3_EXECUTABLE=… picks another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "depict Python package: not built (needs python3-dev and pybind11-dev)")
  return()
endif()
set(DEPICT_HAVE_PYTHON ON PARENT_SCOPE)
set(DEPICT_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

set(DEPICT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(depict_python MODULE
  src/module.cpp src/bind_color.cpp src/bind_image.cpp src/bind_scene.cpp src/bind_drawing.cpp
  src/bind_palette.cpp)
set_target_properties(depict_python PROPERTIES
  OUTPUT_NAME _depict
  LIBRARY_OUTPUT_DIRECTORY ${DEPICT_PYTHON_DIR}/depict)
target_link_libraries(depict_python PRIVATE depict_cli_lib depict_warnings)

# The pure-Python files, copied beside the module whenever one changes.
file(GLOB DEPICT_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/depict/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/depict/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/depict/py.typed)
set(DEPICT_PY_OUTPUTS)
foreach(f ${DEPICT_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${DEPICT_PYTHON_DIR}/depict/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${f} ${DEPICT_PYTHON_DIR}/depict/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND DEPICT_PY_OUTPUTS ${DEPICT_PYTHON_DIR}/depict/${name})
endforeach()
add_custom_target(depict_python_files ALL DEPENDS ${DEPICT_PY_OUTPUTS})
add_dependencies(depict_python depict_python_files)

# depict demo's Python section runs python/examples/gallery.py with this package.
target_compile_definitions(depict_cli_lib PRIVATE
  DEPICT_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}" DEPICT_PYTHON_DIR="${DEPICT_PYTHON_DIR}")
