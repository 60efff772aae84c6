#!/usr/bin/env python3
"""Sweeps a roof over joint and surface tolerances and prints the trade-off front (docs/design.md §9).

    python3 examples/python/sweep_roof.py [ROOF.obj] [SWEEP_FOLDER] [SCHEDULER_ADDRESS]

Defaults: examples/obj/hypar.obj into hypar-sweep/, on a local process pool. Given a Dask
scheduler's address (tcp://host:8786; Debian's python3-distributed), the variants run on its
workers, which must see SWEEP_FOLDER and be able to import tessella. Open SWEEP_FOLDER/sweep.html
for the table and plots; `tessella fabricate SWEEP_FOLDER/variant-NN -o pkg` makes a package.
"""
import pathlib
import sys

import tessella

here = pathlib.Path(__file__).resolve().parent
roof = sys.argv[1] if len(sys.argv) > 1 else str(here.parent / "obj" / "hypar.obj")
output = sys.argv[2] if len(sys.argv) > 2 else pathlib.Path(roof).stem + "-sweep"
client = None
if len(sys.argv) > 3:
    import distributed

    client = distributed.Client(sys.argv[3])

result = tessella.sweep(roof, output, tolerance=["3mm", "5mm", "10mm"], surface_tolerance=["20mm", "50mm"],
                        client=client)
print(f"{len(result.variants)} variants of {roof} in {output}/ (sweep.html):")
for v in result.variants:
    o = v["outcome"]
    values = ", ".join(f"{flag} {value}" for flag, value in v["values"].items())
    figures = (f"{o['types']:3d} types, {o['unique_panels']:3d} unique, surface dev {o['surface_dev_max_mm']:6.1f} mm"
               if "types" in o else o["message"])
    print(f"  {v['name']}{' *' if v['pareto'] else '  '} {values:40s} {o['status']:8s} {figures}")
print("* on the trade-off front: " + ", ".join(result.front()))
if result.front():
    print(f"make a package: tessella fabricate {output}/{result.front()[0]} -o {result.front()[0]}-package")
