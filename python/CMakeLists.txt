# The Python package: vomcts/_core (pybind11) beside the pure-Python files,
# assembled in build/python/vomcts/ so `PYTHONPATH=build/python` imports it.
# Python_EXECUTABLE (set in the top CMakeLists.txt) picks the interpreter.
# The extension is a shared object: the static libraries it links must be
# position independent (core and planners already are, for plugins).
set_target_properties(sim sweep plugin PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(VOMCTS_BUILD_RENDER)
  set_target_properties(render PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
set(VOMCTS_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/vomcts)
pybind11_add_module(vomcts_python MODULE NO_EXTRAS  # no LTO: a serial LTO link took minutes
  src/module.cpp src/convert.cpp src/vector.cpp ${PROJECT_SOURCE_DIR}/tools/run_setup.cpp)
set_target_properties(vomcts_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${VOMCTS_PYTHON_DIR})
target_include_directories(vomcts_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(vomcts_python PRIVATE sim planners plugin sweep CLI11::CLI11 Python::NumPy
                      vomcts_warnings)
if(VOMCTS_BUILD_RENDER)
  target_link_libraries(vomcts_python PRIVATE render)
  target_compile_definitions(vomcts_python PRIVATE VOMCTS_HAVE_RENDER=1)
endif()

# The pure-Python files, copied next to the module at every build.
file(GLOB VOMCTS_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vomcts/*.py)
set(VOMCTS_PY_OUTPUTS "")
foreach(src ${VOMCTS_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${VOMCTS_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${VOMCTS_PYTHON_DIR}/${name}
                     DEPENDS ${src} VERBATIM)
  list(APPEND VOMCTS_PY_OUTPUTS ${VOMCTS_PYTHON_DIR}/${name})
endforeach()
add_custom_target(vomcts_python_files ALL DEPENDS ${VOMCTS_PY_OUTPUTS})
add_dependencies(vomcts_python vomcts_python_files)
