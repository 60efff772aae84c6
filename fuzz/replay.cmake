# The harnesses replayed by fuzz/replay_main.cpp as ctest entries, fuzz_replay.FORMAT: every seed
# as it is, then TESSELLA_FUZZ_REPLAY_RUNS seeded mutants (the same ones on every run). Seeds are
# the small files of the format in examples/ and tests/data/ (the fuzz regressions among them)
# and fuzz/corpus/FORMAT/. The harnesses write their input files under the build folder.
# The sanitized build is where a replay finds memory errors, so it runs ten times as many mutants
# (about 0.5 ms each there: 30,000 take 15 s per format). -DTESSELLA_FUZZ_REPLAY_RUNS=N overrides.
if(NOT DEFINED TESSELLA_FUZZ_REPLAY_RUNS)
  if(TESSELLA_SANITIZE)
    set(TESSELLA_FUZZ_REPLAY_RUNS 30000)
  else()
    set(TESSELLA_FUZZ_REPLAY_RUNS 3000)
  endif()
endif()

add_library(fuzz_replay_main OBJECT replay_main.cpp)
add_executable(fuzz_replay_read_mesh read_mesh_fuzzer.cpp $<TARGET_OBJECTS:fuzz_replay_main>)
target_link_libraries(fuzz_replay_read_mesh PRIVATE tessella_formats)
add_executable(fuzz_replay_read_run_folder read_run_folder_fuzzer.cpp $<TARGET_OBJECTS:fuzz_replay_main>)
target_link_libraries(fuzz_replay_read_run_folder PRIVATE tessella_package)

# Seed files of the given extensions under examples/, tests/data/ and fuzz/corpus/FORMAT/, at
# most 16 KiB each (as scripts/fuzz): mutants of larger files cost time and find the same.
function(fuzz_replay_seeds out format)
  set(patterns)
  foreach(extension ${ARGN})
    list(APPEND patterns ${CMAKE_SOURCE_DIR}/examples/*.${extension} ${CMAKE_SOURCE_DIR}/tests/data/*.${extension})
  endforeach()
  file(GLOB_RECURSE candidates CONFIGURE_DEPENDS ${patterns})
  file(GLOB corpus CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fuzz/corpus/${format}/*)
  set(seeds)
  foreach(file IN LISTS candidates corpus)
    file(SIZE ${file} size)
    if(size LESS_EQUAL 16384)
      list(APPEND seeds ${file})
    endif()
  endforeach()
  list(SORT seeds)
  set(${out} ${seeds} PARENT_SCOPE)
endfunction()

function(add_fuzz_replay_test format program)
  fuzz_replay_seeds(seeds ${format} ${ARGN})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/replay-${format})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME fuzz_replay.${format}
    COMMAND ${program} --format ${format} --runs ${TESSELLA_FUZZ_REPLAY_RUNS} --seed 1
            --dict ${CMAKE_SOURCE_DIR}/fuzz/${format}.dict --artifacts ${work} ${seeds}
    WORKING_DIRECTORY ${work})
  set_tests_properties(fuzz_replay.${format} PROPERTIES ENVIRONMENT "TMPDIR=${work}" TIMEOUT 900)
endfunction()

add_fuzz_replay_test(obj $<TARGET_FILE:fuzz_replay_read_mesh> obj)
add_fuzz_replay_test(ply $<TARGET_FILE:fuzz_replay_read_mesh> ply)
add_fuzz_replay_test(off $<TARGET_FILE:fuzz_replay_read_mesh> off)
add_fuzz_replay_test(stl $<TARGET_FILE:fuzz_replay_read_mesh> stl)
add_fuzz_replay_test(gltf $<TARGET_FILE:fuzz_replay_read_mesh> gltf glb)
add_fuzz_replay_test(run_folder $<TARGET_FILE:fuzz_replay_read_run_folder> runfolder)
