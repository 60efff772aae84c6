"""What the sweep tests compare: every variant's run files, timings aside (docs/design.md §9.4)."""
import json
import os


def without_timings(value):
    """rationalization.json without its wall-clock figures: every key naming seconds."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if "seconds" not in k}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def run_files(folder):
    """{variant/relative path: comparable content} of every variant's run folder."""
    files = {}
    for variant in sorted(n for n in os.listdir(folder) if n.startswith("variant-")):
        for root, _, names in os.walk(os.path.join(folder, variant)):
            for name in names:
                path = os.path.join(root, name)
                key = os.path.relpath(path, folder)
                data = open(path, "rb").read()
                if name == "rationalization.json":
                    data = without_timings(json.loads(data))
                elif name == "tessella-manifest.json":
                    data = [e for e in json.loads(data)["files"] if e["path"] != "rationalization.json"]
                files[key] = data
    return files
