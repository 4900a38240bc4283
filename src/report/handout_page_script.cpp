/// @file
/// The interactive page's script: builds the sliders, looks the exact values up, draws the SVG, places its labels.
#include "report/handout_page.hpp"

namespace rotproof::handout {

// The drawing follows aeroplane_figure() (handout_geometry.hpp): the same projection, model,
// painter's order, body axes, tripod and, at a singularity, the two coinciding rotation axes.
// The exact strings are shown exactly as rotproof wrote them; doubles for the drawing come
// from reading those strings (integers, + - * /, parentheses and sqrt only).
const char* handout_page_script() {
  return R"JS("use strict";
(function () {
  var data = JSON.parse(document.getElementById("rotproof-data").textContent);
  var svgNS = "http://www.w3.org/2000/svg";
  var step = data.step, n = 360 / step, names = data.names, rows = data.orientations, strings = data.strings;
  var rad = Math.PI / 180;
  var ca = Math.cos(data.view.azimuth * rad), sa = Math.sin(data.view.azimuth * rad);
  var ce = Math.cos(data.view.elevation * rad), se = Math.sin(data.view.elevation * rad);
  var ROW = {index: 0, angles: 1, singular: 4, matrix: 5, quaternion: 14, axis: 18, angle: 21, cos: 22};

  function project(w) {
    var toward = -sa * w[0] + ca * w[2];
    return [ca * w[0] + sa * w[2], ce * w[1] - se * toward, se * w[1] + ce * toward];
  }

  function evaluate(text) {
    var at = 0;
    function fail(why) { throw new Error("cannot read the exact value '" + text + "': " + why + " at " + at); }
    function skip() { while (text.charAt(at) === " ") at++; }
    function sum() {
      var v = product();
      for (;;) {
        skip();
        var c = text.charAt(at);
        if (c === "+") { at++; v += product(); } else if (c === "-") { at++; v -= product(); } else return v;
      }
    }
    function product() {
      var v = unary();
      for (;;) {
        skip();
        var c = text.charAt(at);
        if (c === "*") { at++; v *= unary(); } else if (c === "/") { at++; v /= unary(); } else return v;
      }
    }
    function unary() { skip(); if (text.charAt(at) === "-") { at++; return -unary(); } return atom(); }
    function parenthesised() {
      if (text.charAt(at) !== "(") fail("expected (");
      at++;
      var v = sum();
      skip();
      if (text.charAt(at) !== ")") fail("expected )");
      at++;
      return v;
    }
    function atom() {
      skip();
      if (text.substr(at, 4) === "sqrt") { at += 4; return Math.sqrt(parenthesised()); }
      if (text.charAt(at) === "(") return parenthesised();
      var digits = /^[0-9]+/.exec(text.slice(at));
      if (!digits) fail("expected a number");
      at += digits[0].length;
      return Number(digits[0]);
    }
    var value = sum();
    skip();
    if (at !== text.length) fail("unexpected text");
    return value;
  }

  // The rotation that turns the aeroplane: the table's matrix, transposed when passive.
  var activeCache = {};
  function activeMatrix(r) {
    if (activeCache[r]) return activeCache[r];
    var row = rows[r], m = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
    for (var i = 0; i < 3; i++)
      for (var j = 0; j < 3; j++) {
        var value = evaluate(strings[row[ROW.matrix + 3 * i + j]]);
        if (data.passive) m[j][i] = value; else m[i][j] = value;
      }
    return (activeCache[r] = m);
  }
  function times(m, v) {
    return [m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]];
  }
  function unit(k) { var e = [0, 0, 0]; e[k] = 1; return e; }

  // Every grid combination of each orientation, in the table's order (angles in [0, 360)).
  var combinations = rows.map(function () { return []; });
  data.grid.forEach(function (r, g) {
    combinations[r].push([Math.floor(g / (n * n)) * step, (Math.floor(g / n) % n) * step, (g % n) * step]);
  });

  function element(name, attributes, parent) {
    var e = document.createElementNS(svgNS, name);
    for (var key in attributes) e.setAttribute(key, String(attributes[key]));
    if (parent) parent.appendChild(e);
    return e;
  }
  function html(name, attributes, parent, text) {
    var e = document.createElement(name);
    for (var key in attributes) e.setAttribute(key, attributes[key]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  function strokeOf(colour, width, dash) {
    var a = {stroke: colour, "stroke-width": width, "stroke-linejoin": "round"};
    if (dash === "dashed") a["stroke-dasharray"] = "3 2";
    if (dash === "dotted") { a["stroke-dasharray"] = "0.01 " + 2 * width; a["stroke-linecap"] = "round"; }
    return a;
  }
  function withStroke(a, s) { for (var k in s) a[k] = s[k]; return a; }
  function pointsText(points) { return points.map(function (p) { return p[0] + "," + p[1]; }).join(" "); }
  // Returns the head's corners, or none for an axis seen end-on (it has no direction on the page).
  function arrowHead(parent, from, to, length, colour) {
    var dx = to[0] - from[0], dy = to[1] - from[1], norm = Math.hypot(dx, dy);
    if (norm < 1e-9) return [];
    var ux = dx / norm, uy = dy / norm, half = 0.35 * length;
    var corners = [to, [to[0] - length * ux - half * uy, to[1] - length * uy + half * ux],
                   [to[0] - length * ux + half * uy, to[1] - length * uy - half * ux]];
    element("polygon", {points: pointsText(corners), fill: colour, stroke: "none", "data-role": "arrow-head"}, parent);
    return corners;
  }
  // `at` is the middle of the text's advance, 0.35 em above its baseline (as on the handout).
  function moveText(e, at, size) { e.setAttribute("x", String(at[0])); e.setAttribute("y", String(at[1] + 0.35 * size)); }
  function label(parent, l) {
    var a = {"font-size": l.size, "text-anchor": "middle", "data-role": l.role};
    if (l.italic) a["font-style"] = "italic";
    l.element = element("text", a, parent);
    l.element.textContent = l.text;
    moveText(l.element, l.at, l.size);
  }
  // The box around a tip and the points given, grown by margin: what no label may cover.
  function zoneAround(tip, points, margin) {
    var xs = [tip[0]].concat(points.map(function (p) { return p[0]; }));
    var ys = [tip[1]].concat(points.map(function (p) { return p[1]; }));
    var x = Math.min.apply(null, xs) - margin, y = Math.min.apply(null, ys) - margin;
    return {x: x, y: y, w: Math.max.apply(null, xs) + margin - x, h: Math.max.apply(null, ys) + margin - y};
  }

  // ---- label placement ------------------------------------------------------------------------
  // The rules of the printed handout (src/report/handout_labels.cpp), in the SVG's user units and
  // with the browser's getBBox as the measure: the tripod's labels are placed first, then the
  // body axes', then the rotation axes'. A spot is free when its box keeps CLEARANCE from the
  // texts placed before and from every label's tip zone (its own too). A label keeps its
  // preferred spot when that is free and inside the picture; else it takes the first free spot among spots at growing
  // gaps beyond its tip, the directions nearest the preferred one first, spots inside the
  // picture and off the drawing winning over the others.
  var CLEARANCE = 1, GAPS = [1, 2.5, 4.5, 7, 10, 14, 19, 25], TURNS = [0];
  for (var t = 1; t < 24; t++) TURNS.push(t % 2 === 1 ? (t + 1) / 2 : -t / 2);  // 15-degree steps: 0, 1, -1, ..., -11, 12
  var RANK = {"world-axis": 0, "body-axis": 1, "rotation-axis": 2};

  function overlaps(a, b, room) {
    return a.x < b.x + b.w + room && b.x < a.x + a.w + room && a.y < b.y + b.h + room && b.y < a.y + a.h + room;
  }
  function within(a, b) { return a.x >= b.x && a.y >= b.y && a.x + a.w <= b.x + b.w && a.y + a.h <= b.y + b.h; }
  // Whether the segment from p to q passes through box r: the part of the segment's parameter
  // range [0, 1] inside each of the box's four half-planes must not be empty.
  function segmentMeets(p, q, r) {
    var lo = 0, hi = 1;
    var sides = [[p[0] - q[0], p[0] - r.x], [q[0] - p[0], r.x + r.w - p[0]],
                 [p[1] - q[1], p[1] - r.y], [q[1] - p[1], r.y + r.h - p[1]]];
    for (var i = 0; i < 4; i++) {
      var rate = sides[i][0], room = sides[i][1];
      if (rate === 0) { if (room < 0) return false; continue; }
      if (rate < 0) lo = Math.max(lo, room / rate); else hi = Math.min(hi, room / rate);
      if (lo > hi) return false;
    }
    return true;
  }
  // A closed polygon meets box r when one of its edges does or r lies inside it (then r's centre
  // does: even-odd count of the edges crossing the horizontal ray to its right).
  function polygonMeets(points, r) {
    var cx = r.x + r.w / 2, cy = r.y + r.h / 2, crossings = 0;
    for (var i = 0; i < points.length; i++) {
      var a = points[i], b = points[(i + 1) % points.length];
      if (segmentMeets(a, b, r)) return true;
      if ((a[1] > cy) !== (b[1] > cy) && cx < a[0] + (cy - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) crossings++;
    }
    return crossings % 2 === 1;
  }
  function coversDrawing(drawing, r) {
    return drawing.polygons.some(function (points) { return points.length > 0 && polygonMeets(points, r); }) ||
           drawing.segments.some(function (s) { return segmentMeets(s[0], s[1], r); });
  }
  // The `at` points to try after the preferred one, for a text whose box is m relative to `at`.
  function spotsAround(l, m) {
    var hw = m.w / 2, hh = m.h / 2, cx = m.x + hw, cy = m.y + hh;  // the box's centre relative to `at`
    var px = l.at[0] + cx - l.tip[0], py = l.at[1] + cy - l.tip[1], norm = Math.hypot(px, py);
    if (norm < 1e-6) { px = 0; py = -1; } else { px /= norm; py /= norm; }  // a spot on the tip: up
    var spots = [];
    GAPS.forEach(function (gap) {
      TURNS.forEach(function (turn) {
        var c = Math.cos(15 * turn * rad), s = Math.sin(15 * turn * rad), ex = px * c - py * s, ey = px * s + py * c;
        // Measured along the direction, so a moved label stacks beyond the text already there.
        var along = gap + hw * Math.abs(ex) + hh * Math.abs(ey);
        spots.push([l.tip[0] + along * ex - cx, l.tip[1] + along * ey - cy]);
      });
    });
    return spots;
  }
  function placeLabels(labels, drawing, picture) {
    var placed = [];
    function free(r) {
      return placed.every(function (o) { return !overlaps(r, o, CLEARANCE); }) &&
             labels.every(function (o) { return !overlaps(r, o.zone, CLEARANCE); });
    }
    var ordered = labels.slice().sort(function (a, b) { return RANK[a.role] - RANK[b.role]; });  // stable
    ordered.forEach(function (l) {
      var b = l.element.getBBox(), m = {x: b.x - l.at[0], y: b.y - l.at[1], w: b.width, h: b.height};
      var boxAt = function (at) { return {x: at[0] + m.x, y: at[1] + m.y, w: m.w, h: m.h}; };
      var preferredFree = free(boxAt(l.at));
      if (!preferredFree || !within(boxAt(l.at), picture)) {
        // Kinds: 0 inside the picture and off the drawing, 1 inside, 2 outside but off it, 3 neither.
        var best = null, bestKind = 4;
        spotsAround(l, m).some(function (at) {
          var r = boxAt(at);
          if (!free(r)) return false;
          var kind = (within(r, picture) ? 0 : 2) + (coversDrawing(drawing, r) ? 1 : 0);
          if (kind < bestKind) { best = at; bestKind = kind; }
          return kind === 0;
        });
        // None free, or only spots outside the picture while the preferred one is free: it stays.
        if (best && !(preferredFree && bestKind >= 2)) { l.at = best; moveText(l.element, best, l.size); }
      }
      placed.push(boxAt(l.at));
    });
  }

  var svg = document.getElementById("picture");
  var box = svg.viewBox.baseVal;
  var scale = data.fill * Math.min(box.width, box.height), center = [box.width / 2, box.height / 2];
  function place(origin, length, world) {
    var p = project(world);
    return [origin[0] + length * p[0], origin[1] - length * p[1]];
  }

  function draw(r) {
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    var m = activeMatrix(r), dark = "#595959", grey = "#8c8c8c";
    var drawing = {polygons: [], segments: []}, labels = [];
    var parts = data.model.map(function (part) {
      var depth = 0, points = part.points.map(function (p) {
        var world = times(m, p);
        depth += project(world)[2];
        return place(center, scale, world);
      });
      return {part: part, points: points, depth: depth / part.points.length};
    });
    parts.sort(function (a, b) { return a.depth - b.depth; });  // far to near; stable for ties
    parts.forEach(function (d) {
      drawing.polygons.push(d.points);
      element("polygon", withStroke({points: pointsText(d.points), fill: d.part.fill, "data-part": d.part.part},
                                    strokeOf(d.part.stroke, d.part.width, d.part.dash)), svg);
    });
    var lines = [], axisNames = ["x", "y", "z"], worldNames = ["X", "Y", "Z"];
    for (var k = 0; k < 3; k++) {
      var world = times(m, unit(k)), tip = place(center, data.axis_length * scale, world);
      var head = arrowHead(svg, center, tip, 3.5, dark);
      drawing.polygons.push(head);
      labels.push({at: place(center, (data.axis_length + 0.16) * scale, world), text: axisNames[k], size: 6.5,
                   italic: true, role: "body-axis", tip: tip, zone: zoneAround(tip, head, 0.5)});
      lines.push([{x1: center[0], y1: center[1], x2: tip[0], y2: tip[1], id: "body-axis-" + axisNames[k],
                   "data-role": "body-axis"}, strokeOf(dark, 0.5, "dashed")]);
    }
    var tripod = Math.min(14, 0.12 * Math.min(box.width, box.height)), origin = [tripod * 0.9, box.height - tripod * 0.6];
    for (k = 0; k < 3; k++) {
      var end = place(origin, tripod, unit(k)), tripodHead = arrowHead(svg, origin, end, 2.5, grey);
      drawing.polygons.push(tripodHead);
      labels.push({at: place(origin, tripod + 4.5, unit(k)), text: worldNames[k], size: 5.5, italic: false,
                   role: "world-axis", tip: end, zone: zoneAround(end, tripodHead, 0.4)});
      lines.push([{x1: origin[0], y1: origin[1], x2: end[0], y2: end[1], id: "world-axis-" + worldNames[k],
                   "data-role": "world-axis"}, strokeOf(grey, 0.6, "solid")]);
    }
    var row = rows[r], singular = row[ROW.singular] === 1;
    if (singular) {
      // The first rotation's axis and the third's lie on one line (as on the handout's page 1):
      // intrinsic, the first is the world's and the third the body's; extrinsic, the reverse.
      var first = data.axes[0], third = data.axes[2], intrinsic = data.frame === "intrinsic";
      var firstAxis = intrinsic ? unit(first) : times(m, unit(first));
      var thirdAxis = intrinsic ? times(m, unit(third)) : unit(third);
      var same = firstAxis[0] * thirdAxis[0] + firstAxis[1] * thirdAxis[1] + firstAxis[2] * thirdAxis[2] > 0;
      var reach = 1.3 * scale, beyond = reach + 0.22 * scale;
      [[firstAxis, "dashed", 0.9, names[0], true, "first"], [thirdAxis, "dotted", 1.6, names[2], !same, "third"]]
        .forEach(function (c) {
          var a = place(center, -reach, c[0]), b = place(center, reach, c[0]);
          lines.push([{x1: a[0], y1: a[1], x2: b[0], y2: b[1], id: "coinciding-axis-" + c[5], "data-role": "rotation-axis"},
                      strokeOf("#000000", c[2], c[1])]);
          var labelled = c[4] ? b : a;  // no arrow head: the zone is the line's round end and a little room
          labels.push({at: place(center, c[4] ? beyond : -beyond, c[0]), text: c[3] + " axis", size: 6.5, italic: false,
                       role: "rotation-axis", tip: labelled, zone: zoneAround(labelled, [], c[2] / 2 + 0.75)});
        });
    }
    lines.forEach(function (l) {
      drawing.segments.push([[l[0].x1, l[0].y1], [l[0].x2, l[0].y2]]);
      element("line", withStroke(l[0], l[1]), svg);
    });
    labels.forEach(function (l) { label(svg, l); });
    placeLabels(labels, drawing, {x: 0, y: 0, w: box.width, h: box.height});
  }

  // ---- the controls and the values beside the picture ----------------------------------------
  var form = document.getElementById("sliders"), sliders = [], outputs = [];
  // Extrinsic products are applied right to left; say so, since the sliders go 1, 2, 3.
  html("p", {}, form, data.product + (data.frame === "intrinsic"
       ? "  (intrinsic: the sliders' order 1, 2, 3, each turn about the body's axes as the turns before left them"
       : "  (extrinsic: the sliders' order 1, 2, 3, right to left in the product, each turn about the fixed world axes") +
       (data.passive ? "; passive)" : "; active)"));
  for (var s = 0; s < 3; s++) {
    var row = html("label", {}, form);
    var about = data.frame === "intrinsic" ? "the body " + "xyz".charAt(data.axes[s]) : "the world " + "XYZ".charAt(data.axes[s]);
    html("span", {}, row, (s + 1) + ". " + names[s] + " (about " + about + ")");
    sliders.push(html("input", {type: "range", id: "angle-" + s, min: -180, max: 180, step: step, value: 0,
                                "aria-label": names[s]}, row));
    outputs.push(html("output", {id: "angle-" + s + "-value", for: "angle-" + s}, row, "0"));
  }
  document.getElementById("view-note").textContent =
    "Fixed view from azimuth " + data.view.azimuth + "\u00b0, elevation " + data.view.elevation +
    "\u00b0: the dashed arrows x, y, z are the nose, the top and the right wing (R x, R y, R z of the active rotation); " +
    "the grey tripod X, Y, Z is the world.";

  var panel = document.getElementById("values");
  var current = html("p", {id: "combination"}, panel);
  var flag = html("p", {id: "singular", hidden: ""}, panel);
  html("h2", {}, panel, "Exact matrix R" + (data.passive ? " (passive: rows are the nose, top, right wing)" : ""));
  var matrix = html("table", {class: "matrix", id: "matrix"}, panel), cells = [];
  for (var i = 0; i < 3; i++) {
    var tr = html("tr", {}, matrix);
    for (var j = 0; j < 3; j++) cells.push(html("td", {id: "m" + i + j}, tr));
  }
  function exactLine(caption, ids) {
    var p = html("p", {}, panel, caption + " (");
    var spans = ids.map(function (id, k) {
      if (k > 0) p.appendChild(document.createTextNode(", "));
      return html("span", {id: id, class: "exact"}, p);
    });
    p.appendChild(document.createTextNode(")"));
    return {p: p, spans: spans};
  }
  var quaternion = exactLine("Quaternion q = (w, x, y, z) =", ["q-w", "q-x", "q-y", "q-z"]).spans;
  var axisLine = exactLine("Axis", ["axis-0", "axis-1", "axis-2"]);
  axisLine.p.appendChild(document.createTextNode(", angle "));
  var angle = html("span", {id: "angle", class: "exact"}, axisLine.p);
  var canonical = html("p", {id: "canonical"}, panel);
  html("h2", {}, panel, "Other combinations of this grid with the same orientation (" + names.join(", ") + ")");
  var others = html("p", {id: "others"}, panel);

  function update() {
    var v = sliders.map(function (e) { return Number(e.value); });
    v.forEach(function (value, k) { outputs[k].textContent = String(value); });
    var index = v.map(function (value) { return (((value % 360) + 360) % 360) / step; });
    var r = data.grid[(index[0] * n + index[1]) * n + index[2]], row = rows[r];
    current.textContent = "Combination " + names.map(function (name, k) { return name + " " + v[k]; }).join(", ");
    for (var k = 0; k < 9; k++) cells[k].textContent = strings[row[ROW.matrix + k]];
    for (k = 0; k < 4; k++) quaternion[k].textContent = strings[row[ROW.quaternion + k]];
    for (k = 0; k < 3; k++) axisLine.spans[k].textContent = strings[row[ROW.axis + k]];
    angle.textContent = row[ROW.angle] >= 0 ? row[ROW.angle] + "\u00b0" : "arccos(" + strings[row[ROW.cos]] + ")";
    canonical.textContent = "Canonical angles (orientation " + row[ROW.index] + " of " + rows.length + "): " +
      names.map(function (name, k) { return name + " " + row[ROW.angles + k]; }).join(", ");
    var mine = index.map(function (i) { return i * step; }).join(",");
    var rest = combinations[r].filter(function (c) { return c.join(",") !== mine; });
    // Shown in the sliders' range, -180 to 180, so that each can be set.
    var signed = function (a) { return a > 180 ? a - 360 : a; };
    others.textContent = rest.length === 0 ? "none" : rest.map(function (c) { return "(" + c.map(signed).join(", ") + ")"; }).join(" ");
    if (row[ROW.singular] === 1) {
      flag.hidden = false;
      flag.textContent = "SINGULAR (gimbal lock): the " + names[0] + " and " + names[2] + " axes coincide; only " +
        data.families[String(row[ROW.angles + 1])] + " counts";
    } else {
      flag.hidden = true;
      flag.textContent = "";
    }
    draw(r);
  }
  sliders.forEach(function (e) { e.addEventListener("input", update); });
  update();
})();
)JS";
}

}  // namespace rotproof::handout
