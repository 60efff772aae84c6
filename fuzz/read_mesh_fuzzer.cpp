// libFuzzer harness for read_mesh, built once per format (TESSELLA_FUZZ_FORMAT = obj, ply, off,
// stl or gltf), and once for the replay driver, which names the format at run time. OpenMesh
// reads by file name, so each input is written to a file with the format's extension first.
// InvalidInput and IoError are read_mesh's documented answers to bad input; any other exception,
// a crash, a sanitizer report, a hang, a mesh with indices out of range or more faces than
// max_faces is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>

#include "core/errors.h"
#include "formats/read_mesh.h"

namespace {

// libFuzzer builds fix the format at compile time; the replay driver (replay_main.cpp) serves
// every format from one program and names it in the environment.
std::string fuzz_format() {
#ifdef TESSELLA_FUZZ_FORMAT
  return TESSELLA_FUZZ_FORMAT;
#else
  const char* format = std::getenv("TESSELLA_FUZZ_FORMAT");
  if (format == nullptr) std::abort();
  return format;
#endif
}

std::string input_path(const char* extension) {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path dir =
      std::filesystem::path(tmp ? tmp : "/tmp") / ("tessella-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / (std::string("input.") + extension)).string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string format = fuzz_format();
  // One harness for both glTF forms: binary when the input starts like a GLB.
  const bool is_glb = format == "gltf" && size >= 4 && data[0] == 'g' && data[1] == 'l' &&
                      data[2] == 'T' && data[3] == 'F';
  static const std::string text_path = input_path(format.c_str());
  static const std::string glb_path = input_path("glb");
  const std::string& path = is_glb ? glb_path : text_path;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  std::fclose(file);
  try {
    // Odd sizes also exercise fan triangulation; even sizes the polygon rejection. One input in
    // three runs under a small face limit (--max-faces), which read_mesh must never exceed.
    const long long max_faces = size % 3 == 0 ? 16 : std::numeric_limits<long long>::max();
    const tessella::Mesh mesh = tessella::read_mesh(path, {.triangulate = size % 2 == 1, .max_faces = max_faces});
    if (mesh.F.rows() == 0 || mesh.F.rows() > max_faces) std::abort();  // read_mesh promises faces
    if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows()) std::abort();
  } catch (const tessella::InvalidInput&) {
  } catch (const tessella::IoError&) {
  }
  return 0;
}
