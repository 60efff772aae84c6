find_package(benchmark QUIET)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(benchmark_FOUND AND bench_sources)
  foreach(source ${bench_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} EXCLUDE_FROM_ALL ${source})
    target_link_libraries(${name} PRIVATE tessella_cli benchmark::benchmark)
    list(APPEND bench_targets ${name})
  endforeach()
  add_custom_target(benchmarks DEPENDS ${bench_targets})
endif()

# Plain programs that print the README's results tables (bench/*_table.cpp); `make bench` runs them.
file(GLOB table_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_table.cpp)
foreach(source ${table_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE tessella_optimize tessella_examples)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()

# The scale series (issue 7) also fabricates and exports, and builds its own CHOLMOD reference.
if(TARGET scale_table)
  target_link_libraries(scale_table PRIVATE tessella_cli TBB::tbb nlohmann_json::nlohmann_json ${CHOLMOD_LIBRARY})
  target_include_directories(scale_table PRIVATE ${CHOLMOD_INCLUDE_DIR})
endif()

# Fabrication-export timings (bench/export_table.cpp): needs the writers and the fabricate command.
if(TARGET export_table)
  target_link_libraries(export_table PRIVATE tessella_cli)
endif()

# Issue 28's comparison with Debian's libnest2d (bench/nest_compare.cpp), only where it is installed
# (libnest2d-dev, libpolyclipping-dev, libnlopt-cxx-dev). Its CMake config does not find Debian's
# clipper, so the header-only library is used directly with the definitions that config sets.
find_path(LIBNEST2D_INCLUDE_DIR libnest2d/libnest2d.hpp)
find_library(POLYCLIPPING_LIBRARY polyclipping)
find_library(NLOPT_LIBRARY nlopt)
if(LIBNEST2D_INCLUDE_DIR AND POLYCLIPPING_LIBRARY AND NLOPT_LIBRARY)
  add_executable(nest_compare EXCLUDE_FROM_ALL nest_compare.cpp nest_compare_libnest2d.cpp)
  set_source_files_properties(nest_compare_libnest2d.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
  target_compile_definitions(nest_compare PRIVATE LIBNEST2D_THREADING_std LIBNEST2D_GEOMETRIES_clipper
                                                  LIBNEST2D_OPTIMIZER_nlopt)
  target_link_libraries(nest_compare PRIVATE tessella_package ${POLYCLIPPING_LIBRARY} ${NLOPT_LIBRARY} Threads::Threads)
  set_target_properties(nest_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
