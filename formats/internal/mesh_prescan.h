#pragma once
#include <limits>
#include <string>
#include <string_view>
#include <vector>

// Pre-scans of PLY, OFF and STL files, run before OpenMesh's readers see them. OpenMesh 9.0's
// readers trust their input: header counts drive loops without end-of-file checks, a bad number
// silently leaves the stream failed (every later value reads as 0), a negative list size becomes
// 4 billion corners, a missing `end_header` loops forever. Each scan walks the file the way the
// OpenMesh reader will and throws InvalidInput "PATH: problem" for anything it would misread.
namespace tessella::internal {

struct PlyScan {
  bool is_binary = false;
  long long vertex_count = 0;
  long long face_count = 0;
};
// Each scan refuses more than `max_faces` faces (facets) from the header's count, before walking
// the data, or for ascii STL as soon as the count passes it.
constexpr long long kNoFaceLimit = std::numeric_limits<long long>::max();
PlyScan scan_ply(const std::string& path, std::string_view bytes, long long max_faces = kNoFaceLimit);

struct OffScan {
  long long vertex_count = 0;
  long long face_count = 0;
};
OffScan scan_off(const std::string& path, std::string_view bytes, long long max_faces = kNoFaceLimit);

struct StlScan {
  bool is_binary = false;
  long long facet_count = 0;
  std::vector<long long>
      degenerate_facets;  ///< facets whose corners coincide (OpenMesh drops them)
};
StlScan scan_stl(const std::string& path, std::string_view bytes, long long max_faces = kNoFaceLimit);

}  // namespace tessella::internal
