"""Reads a PDF (as LibreOffice writes it) and prints one JSON object:
  pages: the page count (pdfinfo); blank_pages: 1-based pages without text (pdftotext);
  min_font_pt, max_font_pt: the smallest and largest size of any text, from the `size Tf`
  operators of the page content streams (LibreOffice sets text by Td and Tf alone, with no text
  or graphics matrix scaling it, so the Tf operand is the printed size in points); text_runs: how
  many Tf operators were read.
Usage: /usr/bin/python3 tests/support/pdf_text_sizes.py FILE.pdf
"""
import json
import re
import subprocess
import sys
import zlib

path = sys.argv[1]
data = open(path, "rb").read()
sizes = []
scaled = False
for stream in re.finditer(rb"stream\r?\n(.*?)endstream", data, re.S):
    try:
        content = zlib.decompress(stream.group(1))
    except zlib.error:
        continue  # fonts and images that are not Flate text streams
    found = [float(size) for size in re.findall(rb"([0-9.]+) Tf", content)]
    sizes += found
    # A Tm or cm inside a text object would scale the Tf size: refuse to read such a file.
    if found and re.search(rb"BT[^E]*?\b(Tm|cm)\b", content):
        scaled = True
info = subprocess.run(["pdfinfo", path], capture_output=True, text=True, check=True).stdout
pages = int(re.search(r"Pages:\s+(\d+)", info).group(1))
blank = []
for page in range(1, pages + 1):
    text = subprocess.run(["pdftotext", "-f", str(page), "-l", str(page), path, "-"],
                          capture_output=True, text=True, check=True).stdout
    if not text.strip():
        blank.append(page)
print(json.dumps({"pages": pages, "blank_pages": blank, "min_font_pt": min(sizes) if sizes else None,
                  "max_font_pt": max(sizes) if sizes else None, "text_runs": len(sizes),
                  "scaled_text": scaled}))
