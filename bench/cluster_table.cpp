// Times clustering: cluster_table TRIANGLES CLASSES (TRIANGLES 0: the genus-3 example).
#include <chrono>
#include <cstdio>
#include "examples/membrane.h"
#include "examples/examples.h"
#include "optimize/cluster_triangles.h"
using namespace tessella;
int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: cluster_table TRIANGLES CLASSES  (TRIANGLES 0: the genus-3 example)\n");
    return 2;
  }
  const int n = atoi(argv[1]); const int k = atoi(argv[2]);
  Mesh m = n > 0 ? make_membrane(n) : make_example("genus3");
  auto t = std::chrono::steady_clock::now();
  ClusterResult r = cluster_triangles(m, {.types = k});
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  printf("%d tris -> %d classes: %.2f s, total %.6g\n", (int)m.F.rows(), k, s, r.total_distance);
}
