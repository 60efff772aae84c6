# The Python module `tessella` (issue 18): the package folder python/tessella (pure Python, stubs)
# with the compiled extension _tessella beside it, assembled in ${CMAKE_BINARY_DIR}/python so that
# PYTHONPATH=build/python imports it from the build folder. setup.py drives this same target.
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (the libraries it links are plain objects; LTO only lengthened the link).
pybind11_add_module(_tessella NO_EXTRAS ${binding_sources})
target_include_directories(_tessella PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_tessella PRIVATE tessella_package tessella_examples TBB::tbb nlohmann_json::nlohmann_json)
set(python_package_dir ${CMAKE_BINARY_DIR}/python/tessella)
set_target_properties(_tessella PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${python_package_dir})

file(GLOB python_package_files CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/tessella/*.py ${CMAKE_CURRENT_SOURCE_DIR}/tessella/*.pyi
  ${CMAKE_CURRENT_SOURCE_DIR}/tessella/py.typed)
set(copied_package_files)
foreach(file ${python_package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${python_package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${python_package_dir}/${name}
    DEPENDS ${file} VERBATIM)
  list(APPEND copied_package_files ${python_package_dir}/${name})
endforeach()
add_custom_target(tessella_python_package ALL DEPENDS ${copied_package_files})
add_dependencies(_tessella tessella_python_package)

# One ctest per test file, so that ctest -j runs them side by side; Debian's pytest runs under
# the interpreter the module was built for.
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TESSELLA_BUILD_DIR=${CMAKE_BINARY_DIR};TESSELLA_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
