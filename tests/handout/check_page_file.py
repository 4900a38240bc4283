#!/usr/bin/env python3
# Checks one `rotproof handout --format page` file without a browser: nothing fetched, one inline
# data block and one inline script, the grid of the step. Usage: check_page_file.py PAGE STEP
# (exit 0 when it holds, 1 with the failed assertion otherwise).
import html.parser, json, sys
text = open(sys.argv[1], encoding="utf-8").read()
step = int(sys.argv[2])
class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.scripts = []; self.inside = None; self.data = ""
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("src", "href", "srcset", "poster", "data"):
            assert key not in a, (tag, key)
        if tag == "script": self.scripts.append(a.get("type", "")); self.inside = a.get("id")
    def handle_endtag(self, tag):
        if tag == "script": self.inside = None
    def handle_data(self, d):
        if self.inside == "rotproof-data": self.data += d
p = P(); p.feed(text)
assert p.scripts == ["application/json", ""], p.scripts
for banned in ("url(", "@import", "https://", "fetch(", "XMLHttpRequest"):
    assert banned not in text, banned
data = json.loads(p.data)
n = 360 // step
assert data["step"] == step and len(data["grid"]) == n ** 3, (data["step"], len(data["grid"]))
assert data["names"] == ["heading", "attitude", "bank"], data["names"]
assert max(data["grid"]) == len(data["orientations"]) - 1
