# The replay of the harnesses (issue 20), in every build: replay_main.cpp stands in for libFuzzer,
# running each harness on its seeds and on a fixed, seeded set of mutants. In the sanitized build
# (make test-asan, CI) this puts the readers under ASan and UBSan on every run; the harnesses
# link the ordinary libraries, so they are instrumented as the build is.
include(replay.cmake)

# libFuzzer harnesses (issue 8): read_mesh, one per format (fuzz_read_obj, fuzz_read_ply,
# fuzz_read_off, fuzz_read_stl, fuzz_read_gltf for .gltf and .glb), and read_run_folder
# (fuzz_read_run_folder). Only clang has libFuzzer, and scripts/fuzz drives them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()
#
# The readers are compiled again here with coverage and sanitizers, without the rest of
# tessella_formats (and so without CGAL, Ceres and the writers). OpenMesh and tinygltf are
# Debian's shared libraries: not instrumented, so libFuzzer sees coverage of our pre-scans and
# extraction only, and ASan catches their errors only through its interceptors.
set(fuzz_compile_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
set(fuzz_link_flags -fsanitize=fuzzer,address,undefined)

add_library(tessella_fuzz_readers STATIC
  ${CMAKE_SOURCE_DIR}/formats/read_mesh.cpp
  ${CMAKE_SOURCE_DIR}/io/mesh_file_text.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/openmesh_soup.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/read_gltf_mesh.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/read_obj_soup.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/scan_off.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/scan_ply.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/scan_stl.cpp
  ${CMAKE_SOURCE_DIR}/core/triangulate_polygon.cpp)
target_include_directories(tessella_fuzz_readers PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(tessella_fuzz_readers PRIVATE
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)
target_compile_options(tessella_fuzz_readers PRIVATE ${fuzz_compile_flags})
target_link_libraries(tessella_fuzz_readers PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore TinyGLTF::TinyGLTF)

foreach(format obj ply off stl gltf)
  add_executable(fuzz_read_${format} read_mesh_fuzzer.cpp)
  target_compile_definitions(fuzz_read_${format} PRIVATE TESSELLA_FUZZ_FORMAT="${format}")
  target_compile_options(fuzz_read_${format} PRIVATE ${fuzz_compile_flags})
  target_link_options(fuzz_read_${format} PRIVATE ${fuzz_link_flags})
  target_link_libraries(fuzz_read_${format} PRIVATE tessella_fuzz_readers)
endforeach()

# fuzz_read_run_folder: read_run_folder with its CSV and JSON parsing, on top of the OBJ reader
# above (surface.obj). The write side of run_folder.cpp pulls in panel numbering and placement,
# compiled here too so that the harness needs nothing from the main libraries.
add_library(tessella_fuzz_run_folder STATIC
  ${CMAKE_SOURCE_DIR}/package/run_folder.cpp
  ${CMAKE_SOURCE_DIR}/package/run_record_json.cpp
  ${CMAKE_SOURCE_DIR}/io/csv_table.cpp
  ${CMAKE_SOURCE_DIR}/io/atomic_output.cpp
  ${CMAKE_SOURCE_DIR}/io/staging_registry.cpp
  ${CMAKE_SOURCE_DIR}/formats/write_mesh.cpp
  ${CMAKE_SOURCE_DIR}/core/topology.cpp
  ${CMAKE_SOURCE_DIR}/core/units.cpp
  ${CMAKE_SOURCE_DIR}/core/validate_mesh.cpp
  ${CMAKE_SOURCE_DIR}/core/shown_number.cpp
  ${CMAKE_SOURCE_DIR}/core/weld_vertices.cpp
  ${CMAKE_SOURCE_DIR}/fabricate/installation_sequence.cpp
  ${CMAKE_SOURCE_DIR}/fabricate/number_panels.cpp
  ${CMAKE_SOURCE_DIR}/fabricate/numbered_id.cpp
  ${CMAKE_SOURCE_DIR}/fabricate/order_types.cpp
  ${CMAKE_SOURCE_DIR}/fabricate/place_panel.cpp)
target_compile_options(tessella_fuzz_run_folder PRIVATE ${fuzz_compile_flags})
target_link_libraries(tessella_fuzz_run_folder PUBLIC tessella_fuzz_readers nlohmann_json::nlohmann_json)

add_executable(fuzz_read_run_folder read_run_folder_fuzzer.cpp)
target_compile_options(fuzz_read_run_folder PRIVATE ${fuzz_compile_flags})
target_link_options(fuzz_read_run_folder PRIVATE ${fuzz_link_flags})
target_link_libraries(fuzz_read_run_folder PRIVATE tessella_fuzz_run_folder)
