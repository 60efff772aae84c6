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
# The sanitized build (make test-asan) runs no benchmark, so it builds them only when asked: their
# compile under ASan is minutes of CI's cold run for nothing.
file(GLOB table_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_table.cpp)
set(table_build_flag "")
if(TESSELLA_SANITIZE)
  set(table_build_flag EXCLUDE_FROM_ALL)
endif()
foreach(source ${table_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${table_build_flag} ${source})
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
