#!/usr/bin/python3
"""Reads drawings back with third-party readers and prints what the C++ tests check, as JSON.

  draw_check.py dxf FILE   ezdxf.recover.readfile + doc.audit(): version, header units, fixes and
                           errors (code, message), layers, and every modelspace entity with its
                           layer, points, closed flag and text.
  draw_check.py svg FILE   xml.etree: width/height (mm), viewBox, layer group ids, CUT polygons
                           and LABEL texts, in user units (mm, y down as written).
"""
import json
import re
import sys
import xml.etree.ElementTree as ET


def read_dxf(path):
    from ezdxf import recover

    doc, recover_auditor = recover.readfile(path)
    audit = doc.audit()

    def entries(items):
        return [{"code": int(e.code), "message": str(e.message)} for e in items]

    out = {
        "version": doc.dxfversion,
        "insunits": doc.header.get("$INSUNITS"),
        "measurement": doc.header.get("$MEASUREMENT"),
        "recover_errors": entries(recover_auditor.errors),
        "recover_fixes": entries(recover_auditor.fixes),
        "audit_errors": entries(audit.errors),
        "audit_fixes": entries(audit.fixes),
        "layers": {layer.dxf.name: layer.dxf.color for layer in doc.layers},
        "entities": [],
    }
    for e in doc.modelspace():
        # Absent groups read as their defaults (BYLAYER), as CAD takes them.
        item = {"type": e.dxftype(), "layer": e.dxf.layer, "color": e.dxf.get("color", 256),
                "linetype": e.dxf.get("linetype", "BYLAYER"), "lineweight": e.dxf.get("lineweight", -1),
                "ltscale": e.dxf.get("ltscale", 1.0)}
        if e.dxftype() == "LINE":
            item["points"] = [[e.dxf.start.x, e.dxf.start.y], [e.dxf.end.x, e.dxf.end.y]]
            item["closed"] = False
        elif e.dxftype() == "LWPOLYLINE":
            item["points"] = [[p[0], p[1]] for p in e.get_points("xy")]
            item["closed"] = bool(e.closed)
        elif e.dxftype() == "POLYLINE":
            item["points"] = [[v.dxf.location.x, v.dxf.location.y] for v in e.vertices]
            item["closed"] = bool(e.is_closed)
        elif e.dxftype() == "DIMENSION":
            item["text"] = e.dxf.get("text", "")
            item["points"] = [[e.dxf.defpoint2.x, e.dxf.defpoint2.y], [e.dxf.defpoint3.x, e.dxf.defpoint3.y]]
            item["dimtype"] = e.dxf.dimtype
            if e.dxf.dimtype & 7 == 5:  # 3-point angular: the vertex of the angle
                item["vertex"] = [e.dxf.defpoint4.x, e.dxf.defpoint4.y]
        elif e.dxftype() == "TEXT":
            item["text"] = e.dxf.text
            item["points"] = [[e.dxf.insert.x, e.dxf.insert.y]]
            item["height"] = e.dxf.height
        out["entities"].append(item)
    return out


def mm(value):
    match = re.fullmatch(r"\s*([0-9.]+)mm\s*", value)
    if not match:
        raise SystemExit("width/height not in mm: %r" % value)
    return float(match.group(1))


def read_svg(path):
    ns = {"svg": "http://www.w3.org/2000/svg"}
    root = ET.parse(path).getroot()
    out = {
        "width_mm": mm(root.get("width")),
        "height_mm": mm(root.get("height")),
        "viewBox": [float(v) for v in root.get("viewBox").split()],
        "groups": [g.get("id") for g in root.findall("svg:g", ns)],
        "cut_polygons": [],
        "label_texts": [],
        "transforms_outside_text": 0,
    }
    for element in root.iter():
        if element.get("transform") is not None and not element.tag.endswith("text"):
            out["transforms_outside_text"] += 1
    for g in root.findall("svg:g", ns):
        if g.get("id") == "CUT":
            for poly in g.findall("svg:polygon", ns):
                pts = [[float(c) for c in p.split(",")] for p in poly.get("points").split()]
                out["cut_polygons"].append(pts)
        if g.get("id") == "LABEL":
            out["label_texts"] = [t.text for t in g.findall("svg:text", ns)]
    return out


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("dxf", "svg"):
        raise SystemExit(__doc__)
    result = read_dxf(sys.argv[2]) if sys.argv[1] == "dxf" else read_svg(sys.argv[2])
    json.dump(result, sys.stdout)


if __name__ == "__main__":
    main()
