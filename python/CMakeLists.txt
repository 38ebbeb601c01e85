# The Python module (docs/python.md): fracdem._core, a pybind11 extension over the library, and the
# package's pure-Python part beside it in build/python/fracdem (PYTHONPATH=build/python).
set(FRACDEM_PY_DIR ${CMAKE_BINARY_DIR}/python/fracdem)
pybind11_add_module(_core NO_EXTRAS module.cpp simulation.cpp tables.cpp)
target_link_libraries(_core PRIVATE fracdem_internal fracdem_warnings)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FRACDEM_PY_DIR})
set(FRACDEM_PY_FILES __init__.py errors.py _yaml.py)
foreach(f ${FRACDEM_PY_FILES})
  configure_file(fracdem/${f} ${FRACDEM_PY_DIR}/${f} COPYONLY)
  list(APPEND FRACDEM_PY_SOURCES fracdem/${f})
endforeach()

# into P's site-packages: Debian's python3 reads lib/python3/dist-packages under /usr
set(FRACDEM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the Python package, relative to the prefix")
install(TARGETS _core LIBRARY DESTINATION ${FRACDEM_PYTHON_INSTALL_DIR}/fracdem)
install(FILES ${FRACDEM_PY_SOURCES} DESTINATION ${FRACDEM_PYTHON_INSTALL_DIR}/fracdem)
