"""Reads the DOM headless Chromium built from sweep.html (its --dump-dom output, HTML syntax, so
parsed with html.parser, not as XML) and prints one JSON object:
  rows: [{variant, pareto, status, classes, attributes}] for every <tr data-variant>, in page order
  plots: {svg data-key: {circles: [{variant, classes}], paths: [class], texts: [text]}}
  scripts: count of <script> elements
Usage: /usr/bin/python3 tests/support/sweep_dom_check.py dom.html
"""
import json
import sys
from html.parser import HTMLParser


class SweepDom(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.out = {"rows": [], "plots": {}, "scripts": 0}
        self.plot = None       # the data-key of the svg being read
        self.in_text = False   # inside an svg <text>

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        classes = (a.get("class") or "").split()
        if tag == "script":
            self.out["scripts"] += 1
        elif tag == "tr" and "data-variant" in a:
            self.out["rows"].append({"variant": a["data-variant"], "pareto": a.get("data-pareto"),
                                     "status": a.get("data-status"), "classes": classes,
                                     "attributes": {k: v for k, v in a.items() if k.startswith("data-")}})
        elif tag == "svg" and a.get("data-key"):
            self.plot = self.out["plots"].setdefault(a["data-key"], {"circles": [], "paths": [], "texts": []})
        elif self.plot is not None and tag == "circle":
            self.plot["circles"].append({"variant": a.get("data-variant"), "classes": classes})
        elif self.plot is not None and tag == "path":
            self.plot["paths"].append(a.get("class") or "")
        elif self.plot is not None and tag == "text":
            self.in_text = True
            self.plot["texts"].append("")

    def handle_endtag(self, tag):
        if tag == "svg":
            self.plot = None
        elif tag == "text":
            self.in_text = False

    def handle_data(self, data):
        if self.plot is not None and self.in_text:
            self.plot["texts"][-1] += data


parser = SweepDom()
with open(sys.argv[1], encoding="utf-8") as dom:
    parser.feed(dom.read())
parser.close()
print(json.dumps(parser.out))
