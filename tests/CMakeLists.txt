find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB CONFIGURE_DEPENDS support_sources ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(tessella_test_support STATIC ${support_sources})
target_link_libraries(tessella_test_support PUBLIC tessella_cli GTest::gtest)
target_compile_definitions(tessella_test_support PUBLIC
  TESSELLA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TESSELLA_BINARY="$<TARGET_FILE:tessella>")

# One test executable per library folder keeps link times low on two cores.
foreach(module core optimize fabricate formats cli)
  file(GLOB CONFIGURE_DEPENDS module_tests ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(module_tests)
    add_executable(${module}_tests ${module_tests})
    target_link_libraries(${module}_tests PRIVATE tessella_test_support GTest::gtest_main)
    add_dependencies(${module}_tests tessella)
    gtest_discover_tests(${module}_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
      DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
