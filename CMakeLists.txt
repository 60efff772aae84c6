cmake_minimum_required(VERSION 3.22)
project(tessella VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(TESSELLA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TESSELLA_SANITIZE)
  # Line tables only (-g1): the sanitizers' reports keep every function, file and line, and the
  # build compiles a quarter faster than with full debug information (-g: 70 s against 52 s on
  # three of its heaviest files); it is most of a cold CI run.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Position-dependent executables: a sanitized PIE carries 2.5 million load-time relocations (the
  # sanitizers' metadata), so each process spent 0.37 s starting against 0.19 s without; the
  # suite starts a process per test and the CLI tests start tessella thousands of times more.
  add_compile_options(-fno-pie)
  add_link_options(-no-pie)
  # Debian's static libceres.a carries unsanitized Eigen code; ASan changes Eigen's aligned-malloc
  # rule, so both sides must agree that malloc is already aligned (ASan's is, to 16 bytes).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# The Python module (python/, issue 18) links the same static libraries into a shared object,
# which needs position-independent code in all of them. Off with the sanitizers: an ASan-built
# module cannot be loaded by an interpreter that is not.
if(TESSELLA_SANITIZE)
  set(tessella_python_default OFF)
else()
  set(tessella_python_default ON)
endif()
option(TESSELLA_PYTHON "Build the Python module tessella (pybind11)" ${tessella_python_default})
if(TESSELLA_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Debian's python3-numpy, -pytest and pybind11 are installed for /usr/bin/python3 only; another
  # python3 first on PATH would build a module none of them can import.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XLSXWRITER REQUIRED IMPORTED_TARGET xlsxwriter)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo-pdf)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATHS /usr/include/suitesparse REQUIRED)

set(TESSELLA_VERSION ${PROJECT_VERSION})

# One library per folder; arrows only downstream:
# core <- optimize <- fabricate <- formats <- package <- cli, python; io (below formats) <- core.
# A folder whose sources are still being written gets an empty translation unit so the tree configures.
file(WRITE ${CMAKE_BINARY_DIR}/empty.cpp "")
function(tessella_library name)
  if(NOT ARGN)
    set(ARGN ${CMAKE_BINARY_DIR}/empty.cpp)
  endif()
  add_library(${name} STATIC ${ARGN})
endfunction()
file(GLOB core_sources CONFIGURE_DEPENDS core/*.cpp core/internal/*.cpp)
tessella_library(tessella_core ${core_sources})
target_include_directories(tessella_core PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(tessella_core PUBLIC TESSELLA_VERSION="${TESSELLA_VERSION}")
target_link_libraries(tessella_core PUBLIC Eigen3::Eigen)

file(GLOB optimize_sources CONFIGURE_DEPENDS optimize/*.cpp optimize/internal/*.cpp)
tessella_library(tessella_optimize ${optimize_sources})
target_include_directories(tessella_optimize PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(tessella_optimize PUBLIC tessella_core
  PRIVATE CGAL::CGAL Ceres::ceres TBB::tbb ${CHOLMOD_LIBRARY})

file(GLOB examples_sources CONFIGURE_DEPENDS examples/*.cpp)
tessella_library(tessella_examples ${examples_sources})
target_link_libraries(tessella_examples PUBLIC tessella_core PRIVATE CGAL::CGAL)

file(GLOB fabricate_sources CONFIGURE_DEPENDS fabricate/*.cpp fabricate/internal/*.cpp)
tessella_library(tessella_fabricate ${fabricate_sources})
target_link_libraries(tessella_fabricate PUBLIC tessella_optimize PRIVATE TBB::tbb)

# io/: file I/O below every codec (atomic output and staging, checksums, CSV and number text, dates).
file(GLOB io_sources CONFIGURE_DEPENDS io/*.cpp)
tessella_library(tessella_io ${io_sources})
target_link_libraries(tessella_io PUBLIC tessella_core PRIVATE OpenSSL::Crypto)

# formats/: codecs of external file formats only (meshes, glb, IFC, xlsx, PDF, DXF/SVG, HTML).
file(GLOB formats_sources CONFIGURE_DEPENDS formats/*.cpp formats/internal/*.cpp)
tessella_library(tessella_formats ${formats_sources})
target_compile_definitions(tessella_formats PRIVATE
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)
target_link_libraries(tessella_formats PUBLIC tessella_fabricate tessella_io
  PRIVATE OpenMeshCore TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
          PkgConfig::XLSXWRITER PkgConfig::DXFLIB PkgConfig::CAIRO TBB::tbb)

# package/: tessella's own folders (run folder, package, manifest, records) and the compositions
# the front ends call (load input, settings, run, make, write and audit a package).
file(GLOB package_sources CONFIGURE_DEPENDS package/*.cpp package/internal/*.cpp)
tessella_library(tessella_package ${package_sources})
target_link_libraries(tessella_package PUBLIC tessella_formats
  PRIVATE nlohmann_json::nlohmann_json TBB::tbb)

file(GLOB cli_sources CONFIGURE_DEPENDS cli/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX ".*/main\\.cpp$")
tessella_library(tessella_cli ${cli_sources})
target_link_libraries(tessella_cli PUBLIC tessella_package tessella_examples
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
add_executable(tessella cli/main.cpp)
target_link_libraries(tessella PRIVATE tessella_cli CLI11::CLI11)
set_target_properties(tessella PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
if(TESSELLA_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(tests)
add_subdirectory(bench)
add_subdirectory(fuzz)  # libFuzzer harnesses (clang, scripts/fuzz) and their replay in ctest
