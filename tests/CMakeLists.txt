find_package(GTest REQUIRED)
include(GoogleTest)

# The tests' own code compiles at -O1 in every build: the work it checks runs in the libraries
# (optimized as the build type says, and sanitized the same), and its heavy gtest/JSON files compile
# a third faster (run_folder_test.cpp under the sanitizers: 74.8 s at -O2, 48.3 s at -O1); test
# objects are 40 % of the sanitized build and 45 % of the Release one, most of a cold CI run.
function(tessella_test_code_flags target)
  target_compile_options(${target} PRIVATE -O1)
endfunction()
# At -O1 GCC 12 warns that std::regex's std::function members "may be used uninitialized" inside
# libstdc++ (a false positive it does not reach at -O2), in the one test file that uses std::regex.
set_source_files_properties(formats/cutting_plans_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# Shapes and helpers shared by the tests; depends on core and the examples only.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(tessella_test_support STATIC ${support_sources})
tessella_test_code_flags(tessella_test_support)
target_link_libraries(tessella_test_support PUBLIC tessella_examples GTest::gtest)
# PRIVATE: only tests/support/paths.cpp reads them, and absolute paths in every test's flags would
# keep ccache from sharing test objects between clones in different folders.
target_compile_definitions(tessella_test_support PRIVATE
  TESSELLA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TESSELLA_BUILD_DIR="${CMAKE_BINARY_DIR}")

# IFC++ (Debian's libifcplusplus) reads assembly.ifc as a second opinion beside web-ifc: a program
# of its own (tests/support/ifcpp), so its headers and its 2019 code stay out of the test binaries.
# Its headers are in /usr/include already: no include directory (a SYSTEM /usr/include breaks
# libstdc++'s #include_next).
find_library(IFCPP_LIBRARY IfcPlusPlus REQUIRED)
find_path(IFCPP_INCLUDE_DIR ifcpp/reader/ReaderSTEP.h REQUIRED)
add_executable(ifcpp_read ${CMAKE_CURRENT_SOURCE_DIR}/support/ifcpp/ifcpp_read.cpp)
target_link_libraries(ifcpp_read PRIVATE ${IFCPP_LIBRARY})
tessella_test_code_flags(ifcpp_read)
set_target_properties(ifcpp_read PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# One test executable per library folder, each linking only its own library, so a folder's tests
# build without the folders downstream of it.
set(module_library_core tessella_core)
set(module_library_examples tessella_examples)
set(module_library_optimize tessella_optimize)
set(module_library_fabricate tessella_fabricate)
set(module_library_io tessella_io)
set(module_library_formats tessella_formats)
set(module_library_package tessella_package)
set(module_library_cli tessella_cli)
foreach(module core examples optimize fabricate io formats package cli)
  file(GLOB module_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(module_tests)
    add_executable(${module}_tests ${module_tests})
    tessella_test_code_flags(${module}_tests)
    target_link_libraries(${module}_tests PRIVATE ${module_library_${module}} tessella_test_support
      GTest::gtest_main)
    if(module STREQUAL "cli")
      add_dependencies(cli_tests tessella)
    endif()
    # The golden outputs are the Release build's hashes (cli), and the slowest loop comparisons run
    # on fewer shapes under the sanitizers (optimize): tests say so with TESSELLA_SANITIZED_BUILD.
    if(TESSELLA_SANITIZE AND module MATCHES "^(cli|optimize)$")
      target_compile_definitions(${module}_tests PRIVATE TESSELLA_SANITIZED_BUILD)
    endif()
    if(module STREQUAL "formats")
      add_dependencies(formats_tests ifcpp_read)
      target_link_libraries(formats_tests PRIVATE PkgConfig::CAIRO)  # the canvas test rasterises with cairo
    endif()
    gtest_discover_tests(${module}_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
      DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endforeach()

# The architecture (issue 29, docs/architecture.md §1): the include graph has no arrow upward,
# no room reaches into another's internals, every citation of docs/ resolves; no production
# function is longer than 80 lines.
add_test(NAME architecture.include_graph COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check-architecture ${CMAKE_SOURCE_DIR})
add_test(NAME architecture.function_length COMMAND ${CMAKE_SOURCE_DIR}/scripts/long-functions 80)
