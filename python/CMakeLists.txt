# The Python face of Logic: the extension tumorvis._tumorvis (pybind11) and the pure-Python
# package python/tumorvis/ around it, assembled in ${CMAKE_BINARY_DIR}/python/tumorvis so that
# PYTHONPATH=build/python finds it; `cmake --install` puts the package into the Python site
# directory (TUMORVIS_PYTHON_INSTALL_DIR).

# The extension is named _tumorvis (inside the package tumorvis): the CLI target already
# holds the CMake name `tumorvis`, and `import tumorvis` gets the package with its helpers.
pybind11_add_module(tv_python MODULE
  bindings/Module.cpp
  bindings/PythonProgress.cpp
  bindings/VolumeBindings.cpp
  bindings/StudyBindings.cpp
  bindings/RenderBindings.cpp
  bindings/ComparisonBindings.cpp
)
target_link_libraries(tv_python PRIVATE tv_comparison tv_logic)
target_include_directories(tv_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bindings)
set(TUMORVIS_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/tumorvis)
set_target_properties(tv_python PROPERTIES OUTPUT_NAME _tumorvis
  LIBRARY_OUTPUT_DIRECTORY ${TUMORVIS_PYTHON_PACKAGE_DIR})

# The pure-Python files, copied next to the extension at build time (a change re-copies).
set(TUMORVIS_PYTHON_SOURCES __init__.py cohort.py)
set(copied)
foreach(file IN LISTS TUMORVIS_PYTHON_SOURCES)
  add_custom_command(OUTPUT ${TUMORVIS_PYTHON_PACKAGE_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/tumorvis/${file}
            ${TUMORVIS_PYTHON_PACKAGE_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tumorvis/${file}
    COMMENT "Copying tumorvis/${file} into ${TUMORVIS_PYTHON_PACKAGE_DIR}")
  list(APPEND copied ${TUMORVIS_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(tv_python_package ALL DEPENDS ${copied})
add_dependencies(tv_python tv_python_package)

# Where `cmake --install` puts the package: the interpreter's own platlib for the default
# prefix (on Debian lib/python3.X/dist-packages under /usr/local, on sys.path of /usr/bin/python3),
# else lib/python3.X/site-packages; relative to the prefix, so `cmake --install --prefix P` works.
if(NOT DEFINED TUMORVIS_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sys, sysconfig; p = sys.argv[1]; d = sysconfig.get_path('platlib') if p == '/usr/local' else sysconfig.get_path('platlib', 'posix_prefix', vars={'base': p, 'platbase': p}); print(d[len(p) + 1:] if d.startswith(p + '/') else d)"
    ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE detected OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(TUMORVIS_PYTHON_INSTALL_DIR "${detected}" CACHE PATH
    "Where cmake --install puts the tumorvis Python package (relative: under the install prefix)")
endif()
install(TARGETS tv_python LIBRARY DESTINATION ${TUMORVIS_PYTHON_INSTALL_DIR}/tumorvis)
foreach(file IN LISTS TUMORVIS_PYTHON_SOURCES)
  install(FILES tumorvis/${file} DESTINATION ${TUMORVIS_PYTHON_INSTALL_DIR}/tumorvis)
endforeach()
