# The Python module: a pybind11 extension `fieldguide._fieldguide` and the
# pure-Python package `fieldguide` around it (docs/python.md).
#
# Debian's python3-numpy, python3-pybind11 and python3-pytest belong to the
# system interpreter, so it is preferred over any other python3 on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# The Debian package's dependency on this CPython version (CMakeLists.txt).
set(FIELDGUIDE_PYTHON_MINOR ${Python_VERSION_MINOR} PARENT_SCOPE)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs pybind11 (Debian: python3-pybind11; "
                      "scripts/install-deps.sh installs it), or configure with "
                      "-DFIELDGUIDE_BUILD_PYTHON=OFF")
endif()

file(GLOB FIELDGUIDE_PYTHON_SOURCES CONFIGURE_DEPENDS src/*.cpp)
pybind11_add_module(fieldguide_python MODULE ${FIELDGUIDE_PYTHON_SOURCES})
# The package is assembled in the build tree as it is installed, so the tests
# import exactly what `cmake --install` puts in place.
set(FIELDGUIDE_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fieldguide)
set_target_properties(fieldguide_python PROPERTIES
  OUTPUT_NAME _fieldguide
  LIBRARY_OUTPUT_DIRECTORY ${FIELDGUIDE_PYTHON_PACKAGE_DIR})
target_link_libraries(fieldguide_python PRIVATE fieldguide_app)
target_compile_options(fieldguide_python PRIVATE -Wall -Wextra)

file(GLOB FIELDGUIDE_PYTHON_FILES CONFIGURE_DEPENDS fieldguide/*.py fieldguide/*.pyi fieldguide/py.typed)
foreach(file ${FIELDGUIDE_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${FIELDGUIDE_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# The type stub, from the signatures pybind11 recorded (python/make_stub.py).
add_custom_command(TARGET fieldguide_python POST_BUILD
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stub.py ${FIELDGUIDE_PYTHON_PACKAGE_DIR}
  COMMENT "Writing the type stub of the Python module"
  VERBATIM)

# Debian's python3 reads /usr/local/lib/python3.X/dist-packages, and
# /usr/lib/python3/dist-packages for packages installed under /usr. The
# choice is made when installing, from the prefix actually used, so that
# `cmake --install --prefix /usr` and the Debian package (cpack, prefix /usr)
# land where python3 looks whatever prefix the build was configured with.
set(FIELDGUIDE_PYTHON_INSTALL_DIR ""
    CACHE STRING "Where `cmake --install` puts the fieldguide Python package, relative to the prefix (empty: as Debian's python3 expects for that prefix)")
if(FIELDGUIDE_PYTHON_INSTALL_DIR)
  set(fieldguide_python_dir "${FIELDGUIDE_PYTHON_INSTALL_DIR}")
else()
  install(CODE "
    if(CMAKE_INSTALL_PREFIX MATCHES \"(^|/)usr/?$\")
      set(FIELDGUIDE_PYTHON_DIR lib/python3/dist-packages)
    else()
      set(FIELDGUIDE_PYTHON_DIR lib/python3.${Python_VERSION_MINOR}/dist-packages)
    endif()")
  # Expanded by the install script, after the rule above has set it.
  set(fieldguide_python_dir "\${FIELDGUIDE_PYTHON_DIR}")
endif()
install(TARGETS fieldguide_python LIBRARY DESTINATION ${fieldguide_python_dir}/fieldguide)
install(FILES ${FIELDGUIDE_PYTHON_FILES} ${FIELDGUIDE_PYTHON_PACKAGE_DIR}/_fieldguide.pyi
  DESTINATION ${fieldguide_python_dir}/fieldguide)

if(FIELDGUIDE_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FIELDGUIDE_CLI=$<TARGET_FILE:fieldguide_cli>;FIELDGUIDE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;FIELDGUIDE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The tutorial's brachistochrone as a plugin, for the tests of load_problems.
if(FIELDGUIDE_BUILD_TESTS)
  fieldguide_add_problem_plugin(brachistochrone_problems
                                ${PROJECT_SOURCE_DIR}/examples/brachistochrone/plugin.cpp)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FIELDGUIDE_CLI=$<TARGET_FILE:fieldguide_cli>;FIELDGUIDE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;FIELDGUIDE_SOURCE_DIR=${PROJECT_SOURCE_DIR};FIELDGUIDE_TEST_PLUGIN=$<TARGET_FILE:brachistochrone_problems>")
endif()
