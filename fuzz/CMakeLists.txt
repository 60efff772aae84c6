# libFuzzer harnesses for read_mesh, one per format (issue 8): fuzz_read_obj, fuzz_read_ply,
# fuzz_read_off, fuzz_read_stl, fuzz_read_gltf (.gltf and .glb). Only clang has libFuzzer; the
# top-level CMakeLists adds this folder for clang builds, and scripts/fuzz drives it.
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
  ${CMAKE_SOURCE_DIR}/formats/internal/mesh_file_text.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/openmesh_soup.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/read_gltf_mesh.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/read_obj_soup.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/scan_off.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/scan_ply.cpp
  ${CMAKE_SOURCE_DIR}/formats/internal/scan_stl.cpp)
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
