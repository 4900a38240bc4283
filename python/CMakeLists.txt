# The Python package rotproof: the compiled part rotproof._rotproof (pybind11) and the pure-Python
# modules beside it, assembled in the build tree (build/python/) and installed into site-packages.
if(NOT ROTPROOF_PYTHON)
  message(STATUS "Python module: off (ROTPROOF_PYTHON=OFF)")
  return()
endif()
if(ROTPROOF_SANITIZE OR ROTPROOF_FUZZ)
  # An instrumented extension needs the sanitizer runtime loaded before python3 starts
  # (LD_PRELOAD), and python3's own allocations then flood LeakSanitizer: not worth it here.
  message(STATUS "Python module: skipped in sanitizer and fuzz builds (ROTPROOF_SANITIZE / ROTPROOF_FUZZ)")
  return()
endif()

# Debian's interpreter by default, the one python3-numpy, python3-scipy and python3-pytest belong
# to: a python3 from pyenv or a venv earlier on PATH has no numpy, and FindPython would take it.
# Python3_EXECUTABLE (or Python_EXECUTABLE / PYTHON_EXECUTABLE) on the command line overrides.
if(NOT DEFINED Python3_EXECUTABLE)
  if(DEFINED Python_EXECUTABLE)
    set(default_python ${Python_EXECUTABLE})
  elseif(DEFINED PYTHON_EXECUTABLE)
    set(default_python ${PYTHON_EXECUTABLE})
  elseif(EXISTS /usr/bin/python3)
    set(default_python /usr/bin/python3)
  endif()
  if(default_python)
    set(Python3_EXECUTABLE ${default_python} CACHE FILEPATH "The Python the module is built for (default /usr/bin/python3)")
  endif()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "Python module: skipped, no Python 3 with its headers (python3-dev)")
  return()
endif()
# pybind11 uses the Python3 found above (its "new" FindPython mode), never a second search.
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: skipped, pybind11 not found (pybind11-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(STATUS "Python module: skipped, ${Python3_EXECUTABLE} has no numpy (python3-numpy)")
  return()
endif()

# NO_EXTRAS: no link-time optimisation or stripping; the time is spent in rotproof's archives,
# which are not built for LTO, and an LTO link of the module only lengthens the build.
pybind11_add_module(rotproof_python MODULE NO_EXTRAS
  src/module.cpp
  src/array_args.cpp
  src/bind_conformance.cpp
  src/bind_conventions.cpp
  src/bind_table.cpp
  src/bind_validate.cpp
  src/bind_vectors.cpp
  src/validation_result.cpp)
target_link_libraries(rotproof_python PRIVATE rotproof::validate rotproof::core rotproof_warnings)
# One translation unit: every file parses pybind11's headers (numpy.h, stl.h), most of each
# file's compile time. File-local helpers therefore need distinct names across these files.
set_target_properties(rotproof_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# The package in the build tree: build/python/rotproof/ holds _rotproof*.so and the .py files, so
# PYTHONPATH=build/python imports it without installing (the pytest tests do).
set(ROTPROOF_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/rotproof CACHE INTERNAL "the importable package in the build tree")
set_target_properties(rotproof_python PROPERTIES OUTPUT_NAME _rotproof LIBRARY_OUTPUT_DIRECTORY ${ROTPROOF_PYTHON_PACKAGE_DIR})
set(ROTPROOF_PYTHON_SOURCES rotproof/__init__.py rotproof/_results.py rotproof/testing.py)
foreach(file IN LISTS ROTPROOF_PYTHON_SOURCES)
  # configure_file reruns CMake when a .py file changes, so the build tree never holds a stale copy.
  configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/${file} COPYONLY)
endforeach()

# Where `cmake --install` puts the package, relative to the prefix: the default scheme's
# site-packages for the interpreter's own prefix (Debian's /usr/local: lib/python3.11/dist-packages,
# on its sys.path), otherwise the scheme a prefix or venv uses (lib/python3.11/site-packages).
set(ROTPROOF_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where the Python package rotproof is installed, relative to CMAKE_INSTALL_PREFIX or absolute (empty: from the prefix)")
set(python_install_dir ${ROTPROOF_PYTHON_INSTALL_DIR})
if(NOT python_install_dir)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import os, sys, sysconfig\nprefix = os.path.normpath(sys.argv[1])\nif os.path.normpath(sysconfig.get_path('data')) == prefix:\n    path = sysconfig.get_path('platlib')\nelse:\n    path = sysconfig.get_path('platlib', 'posix_prefix', vars={'base': prefix, 'platbase': prefix})\nprint(os.path.relpath(path, prefix))"
      ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE python_install_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
  if(failed OR NOT python_install_dir)
    set(python_install_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
  endif()
endif()
# For tests/python/check_install.sh: where the package lands under the configured prefix.
set(ROTPROOF_PYTHON_INSTALLED_DIR ${python_install_dir} CACHE INTERNAL "the package's install directory, relative to the prefix")
install(TARGETS rotproof_python LIBRARY DESTINATION ${python_install_dir}/rotproof COMPONENT python)
install(FILES ${ROTPROOF_PYTHON_SOURCES} DESTINATION ${python_install_dir}/rotproof COMPONENT python)
message(STATUS "Python module: rotproof for ${Python3_EXECUTABLE} (${Python3_VERSION}), installed into "
               "${CMAKE_INSTALL_PREFIX}/${python_install_dir}")
