#!/usr/bin/env python3
"""Reads a roof, rationalizes it at 3 mm, prints the class table and writes the fabrication package.

    python3 examples/python/rationalize_roof.py [ROOF.obj] [PACKAGE_FOLDER]

Defaults: examples/obj/hypar.obj (a 16 m hyperbolic-paraboloid shell, metres) into hypar-package/.
Run from a checkout with PYTHONPATH=build/python, or after `pip install --no-build-isolation .`.
"""
import pathlib
import sys

import tessella

here = pathlib.Path(__file__).resolve().parent
roof = sys.argv[1] if len(sys.argv) > 1 else str(here.parent / "obj" / "hypar.obj")
output = sys.argv[2] if len(sys.argv) > 2 else pathlib.Path(roof).stem + "-package"

mesh = tessella.read_mesh(roof, units="m")
print(f"{roof}: {mesh.F.shape[0]} triangles, diagonal {mesh.diagonal:.2f} m")


def progress(stats):
    if stats.iteration % 25 == 1:
        print(f"  iteration {stats.iteration:4d}: {stats.types:3d} types, "
              f"max joint deviation {stats.max_joint_dev * 1000:.2f} mm")


result = tessella.rationalize(mesh, tolerance="3mm", surface_tolerance="50mm", on_iteration=progress)
verdict = "met" if result.met_tolerance else "NOT met"
print(f"3 mm {verdict}: {result.class_types} types + {result.custom_panels} custom panels, "
      f"max joint deviation {result.max_joint_dev * 1000:.2f} mm, "
      f"surface deviation {result.surface_dev_max * 1000:.1f} mm, {result.iterations} iterations, {result.seconds:.1f} s")

package = tessella.fabricate(result, joint="12mm", project=pathlib.Path(roof).stem)
print(f"\n{'type':5} {'count':>5} {'front':>5} {'back':>5} {'edges (mm)':>26} {'area (m²)':>10}")
for t in package.types:
    edges = " ".join(f"{length * 1000:8.1f}" for length in t.edge_lengths)
    print(f"{t.id:5} {t.count:5d} {t.front_count:5d} {t.back_count:5d} {edges:>26} {t.area:10.3f}")
audit = package.audit
print(f"\naudit {'PASS' if package.passed else 'FAIL'}: {audit.joints} joints, max deviation "
      f"{audit.dev_max * 1000:.2f} mm, {audit.violations} over ε, {audit.clashes} clashes")

tessella.write_package(package, output)
print(f"wrote {output}/ (report.html, drawings/, cutting/, assembly.glb, assembly.ifc, schedule.xlsx)")
sys.exit(0 if result.met_tolerance and package.passed else 1)
