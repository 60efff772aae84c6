"""Reads report.html as XML (it is written XHTML-compatible) and, optionally, a PNG screenshot of
it; prints one JSON object:
  keys: {data-key: data-value} for elements outside tables with data-type / data-joint rows
  types: {type id: {data-key: data-value}}; worst: [{joint, dev}] in table order
  histograms: {data-key: {count, bins: [counts]}}; heat_map_joints: {joint id: dev_mm}
  convergence: [{iteration, max_mm, mean_mm}]; links: [href]; scripts, external: counts
  png: {width, height, colour_type, distinct_colours} decoded with zlib only (no PIL)
Usage: /usr/bin/python3 tests/support/export_report_check.py report.html [screenshot.png]
"""
import json
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

NS = {"h": "http://www.w3.org/1999/xhtml", "s": "http://www.w3.org/2000/svg"}


def local(tag):
    return tag.split("}", 1)[-1]


def read_report(path):
    root = ET.parse(path).getroot()
    out = {"keys": {}, "types": {}, "worst": [], "histograms": {}, "heat_map_joints": {},
           "convergence": [], "links": [], "scripts": 0, "external": 0, "banner": None}
    parents = {child: parent for parent in root.iter() for child in parent}

    def row_owner(element):
        while element in parents:
            element = parents[element]
            if element.get("data-type") or (local(element.tag) == "tr" and element.get("data-joint")):
                return element
        return None

    for element in root.iter():
        tag = local(element.tag)
        if tag == "script":
            out["scripts"] += 1
        for attribute in ("href", "src"):
            value = element.get(attribute)
            if value and (value.startswith("http:") or value.startswith("https:") or value.startswith("//")):
                out["external"] += 1
        if tag == "a" and element.get("href"):
            out["links"].append(element.get("href"))
        key = element.get("data-key")
        if key is None:
            continue
        owner = row_owner(element)
        value = element.get("data-value")
        if owner is not None and owner.get("data-type"):
            out["types"].setdefault(owner.get("data-type"), {})[key] = value
        elif owner is not None:
            if key == "dev":
                out["worst"].append({"joint": owner.get("data-joint"), "dev": float(value)})
        elif tag == "svg" and key.endswith("_histogram"):
            bins = [int(r.get("data-count")) for r in element.iter("{%s}rect" % NS["s"])
                    if r.get("data-count") is not None]
            out["histograms"][key] = {"count": int(element.get("data-count")), "bins": bins,
                                      "from_mm": float(element.get("data-from-mm")),
                                      "to_mm": float(element.get("data-to-mm"))}
        elif tag == "svg" and key == "heat_map":
            for line in element.iter("{%s}line" % NS["s"]):
                if line.get("data-joint"):
                    out["heat_map_joints"][line.get("data-joint")] = float(line.get("data-dev-mm"))
        elif tag == "svg" and key == "convergence":
            for point in element.iter("{%s}circle" % NS["s"]):
                if point.get("data-iteration") is not None:
                    out["convergence"].append({"iteration": int(point.get("data-iteration")),
                                               "max_mm": float(point.get("data-max-mm")),
                                               "mean_mm": float(point.get("data-mean-mm"))})
        else:
            out["keys"][key] = value if value is not None else "".join(element.itertext())
        if key == "pass":
            out["banner"] = "".join(element.itertext())
    return out


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit("not a PNG")
    offset, idat, header = 8, b"", None
    while offset < len(data):
        length, kind = struct.unpack(">I4s", data[offset:offset + 8])
        body = data[offset + 8:offset + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        offset += 12 + length
    width, height, depth, colour_type, _, _, interlace = header
    if depth != 8 or interlace != 0 or colour_type not in (0, 2, 4, 6):
        raise SystemExit("unsupported PNG layout %s" % (header,))
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour_type]
    raw = zlib.decompress(idat)
    stride = width * channels
    previous = bytearray(stride)
    colours = set()
    position = 0
    for _ in range(height):
        kind = raw[position]
        line = bytearray(raw[position + 1:position + 1 + stride])
        position += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + ((left + up) >> 1)) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                predictor = left if pa <= pb and pa <= pc else (up if pb <= pc else corner)
                line[i] = (line[i] + predictor) & 255
        for x in range(0, stride, channels * 4):  # every 4th pixel is plenty to count colours
            colours.add(bytes(line[x:x + channels]))
        previous = line
    return {"width": width, "height": height, "colour_type": colour_type,
            "distinct_colours": len(colours)}


result = read_report(sys.argv[1])
if len(sys.argv) > 2:
    result["png"] = read_png(sys.argv[2])
print(json.dumps(result))
