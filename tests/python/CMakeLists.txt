# python:FILE, one CTest test per pytest file: Debian's python3 -m pytest against the package in the
# build tree (build/python), with the CLI's path for the tests that compare with `rotproof validate`.
set(ROTPROOF_PYTEST_FILES test_api.py test_validate.py test_scipy.py test_mistakes.py test_cli_agreement.py test_garbage.py)
foreach(file IN LISTS ROTPROOF_PYTEST_FILES)
  get_filename_component(name ${file} NAME_WE)
  # -p no:cacheprovider and no bytecode: a test run writes nothing into the source tree.
  add_test(NAME python:${name}
           COMMAND ${Python3_EXECUTABLE} -B -m pytest -q -p no:cacheprovider --rootdir=${CMAKE_CURRENT_SOURCE_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python:${name} PROPERTIES LABELS python
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROTPROOF_CLI=$<TARGET_FILE:rotproof>;PYTHONDONTWRITEBYTECODE=1")
endforeach()

add_test(NAME python:install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE}
                 ${CMAKE_INSTALL_PREFIX} ${ROTPROOF_PYTHON_INSTALLED_DIR})
set_tests_properties(python:install PROPERTIES LABELS python TIMEOUT 120)
