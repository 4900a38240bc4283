// The interactive handout page (`rotproof handout --format page`) in headless chromium: drawn
// tips against the exact matrices of `rotproof table`, the shown strings against the table's,
// and the drawn labels kept off one another and off the arrow tips.
// Usage: node check_page.mjs ROTPROOF PLAYWRIGHT_DIR OUT_DIR [--self-test]
//   Without --self-test: loads pages from file:// for three conventions, moves the sliders
//   (once with the keyboard), and checks every state; a screenshot of a singular state goes to
//   OUT_DIR/handout-page.png. With --self-test: the negative controls (a wrong expected
//   matrix, tampered pages) must each be caught. Exit 0 when all hold, 1 otherwise.
import { execFileSync } from "node:child_process";
import { existsSync, mkdtempSync, renameSync, rmSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { pathToFileURL } from "node:url";

const [rotproof, playwrightDir, outDir, mode] = process.argv.slice(2);
if (!rotproof || !playwrightDir || !outDir || (mode !== undefined && mode !== "--self-test")) {
  console.error("usage: node check_page.mjs ROTPROOF PLAYWRIGHT_DIR OUT_DIR [--self-test]");
  process.exit(2);
}
const { chromium } = createRequire(join(resolve(playwrightDir), "node_modules", "/"))("playwright-core");
const work = mkdtempSync(join(tmpdir(), "rotproof-page-"));
const started = Date.now();

// What the handout documents (handout_geometry.hpp): az = -30, el = 20 degrees; the body axes
// drawn 1.3 body units long; one body unit is 0.32 of the picture's smaller side.
const degree = Math.PI / 180;
function projected(w) {
  const ca = Math.cos(-30 * degree), sa = Math.sin(-30 * degree), ce = Math.cos(20 * degree), se = Math.sin(20 * degree);
  const toward = -sa * w[0] + ca * w[2];
  return [ca * w[0] + sa * w[2], ce * w[1] - se * toward];
}
// The exact strings hold integers, + - * /, parentheses and sqrt only.
function numeric(text) {
  if (!/^[0-9+\-*/() sqrt]*$/.test(text)) throw new Error(`not an exact value: ${text}`);
  return Function(`"use strict"; return (${text.replace(/sqrt/g, "Math.sqrt")});`)();
}
const column = (m, k) => [m[0][k], m[1][k], m[2][k]];
const apply = (m, v) => [0, 1, 2].map((i) => m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]);
const unit = (k) => [0, 1, 2].map((i) => (i === k ? 1 : 0));
const mod360 = (a) => ((a % 360) + 360) % 360;

function rotproofOutput(args) { return execFileSync(rotproof, args, { maxBuffer: 1 << 28 }).toString("utf8"); }

// The table of a case, with its orientations found by grid combination.
function loadTable(args) {
  const table = JSON.parse(rotproofOutput(["table", "--format", "json", ...args]));
  table.byCombination = new Map();
  for (const o of table.orientations) for (const c of o.combinations) table.byCombination.set(c.join(","), o);
  return table;
}

// Everything the checks read off the page, in one round trip.
async function readState(page) {
  return page.evaluate(() => {
    const svg = document.getElementById("picture");
    const text = (id) => document.getElementById(id).textContent;
    const lines = {};
    for (const l of svg.querySelectorAll("line[id]"))
      lines[l.id] = ["x1", "y1", "x2", "y2"].map((a) => Number(l.getAttribute(a)));
    const polygons = [...svg.querySelectorAll("polygon[data-part]")].map((p) => ({
      part: p.dataset.part,
      points: p.getAttribute("points").trim().split(/\s+/).map((xy) => xy.split(",").map(Number)),
    }));
    // The drawn labels' boxes in the SVG's user units: getBBox is in the text's own user space,
    // so its corners go through the text's screen matrix and back through the SVG's.
    const toSvg = svg.getScreenCTM().inverse();
    const texts = [...svg.querySelectorAll("text")].map((t) => {
      const b = t.getBBox(), m = toSvg.multiply(t.getScreenCTM());
      const corners = [[b.x, b.y], [b.x + b.width, b.y], [b.x, b.y + b.height], [b.x + b.width, b.y + b.height]]
        .map(([x, y]) => new DOMPoint(x, y).matrixTransform(m));
      const xs = corners.map((q) => q.x), ys = corners.map((q) => q.y);
      return { text: t.textContent, box: [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)] };
    });
    // Every polygon that is not a part of the aeroplane is an arrow head.
    const heads = [...svg.querySelectorAll("polygon:not([data-part])")].map((p) =>
      p.getAttribute("points").trim().split(/\s+/).map((xy) => xy.split(",").map(Number)));
    const ids = ["m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22", "q-w", "q-x", "q-y", "q-z",
                 "axis-0", "axis-1", "axis-2", "angle", "canonical", "others", "combination"];
    const shown = Object.fromEntries(ids.map((id) => [id, text(id)]));
    const flag = document.getElementById("singular");
    return { box: svg.viewBox.baseVal.width + " " + svg.viewBox.baseVal.height, lines, polygons, texts, heads, shown,
             singular: flag.hidden ? null : flag.textContent,
             sliders: [0, 1, 2].map((k) => Number(document.getElementById("angle-" + k).value)),
             ranges: [0, 1, 2].map((k) => ["min", "max", "step"].map((a) => document.getElementById("angle-" + k)[a]).join(" ")),
             labels: [...document.querySelectorAll("#sliders label span")].map((e) => e.textContent),
             order: document.querySelector("#sliders p").textContent };
  });
}

async function setSlider(page, k, value) {
  await page.evaluate(([k, value]) => {
    const e = document.getElementById("angle-" + k);
    e.value = String(value);
    e.dispatchEvent(new Event("input", { bubbles: true }));
  }, [k, value]);
}

function near(a, b) { return Math.abs(a - b) <= 1e-6; }

// The labels of one state: no two boxes overlap, none covers an arrow tip (an arrow head's
// bounding box, or a coinciding rotation axis's end, which has no head: 0.8 around it; both
// ends of those lines are labelled). Touching is allowed; `singular` says whether two more
// labels (the coinciding axes') belong to the state.
function labelFaults(state, singular) {
  const faults = [];
  const expected = singular ? 8 : 6;
  if (state.texts.length !== expected) faults.push(`${state.texts.length} labels drawn, expected ${expected}`);
  // Six axes have heads; at most one axis is seen end-on and drawn without.
  if (state.heads.length < 5) faults.push(`only ${state.heads.length} arrow heads found`);
  const overlap = (a, b) => a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
  const tips = state.heads.map((points) => {
    const xs = points.map((q) => q[0]), ys = points.map((q) => q[1]);
    return { name: `the arrow head at (${points[0].map((v) => v.toFixed(1))})`,
             box: [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)] };
  });
  const ends = [];
  for (const id of ["coinciding-axis-first", "coinciding-axis-third"]) {
    const l = state.lines[id];
    if (l) ends.push([l[0], l[1]], [l[2], l[3]]);
  }
  ends.forEach(([x, y], i) => {
    if (ends.slice(0, i).some((e) => near(e[0], x) && near(e[1], y))) return;  // the two lines share their ends
    tips.push({ name: `the rotation axes' end at (${x.toFixed(1)},${y.toFixed(1)})`, box: [x - 0.8, y - 0.8, x + 0.8, y + 0.8] });
  });
  state.texts.forEach((a, i) => {
    state.texts.slice(i + 1).forEach((b) => { if (overlap(a.box, b.box)) faults.push(`labels '${a.text}' and '${b.text}' overlap`); });
    for (const t of tips) if (overlap(a.box, t.box)) faults.push(`label '${a.text}' covers ${t.name}`);
  });
  return faults;
}

// The failures of one state: the combination `combo` (slider values) of the case `c`.
function checkState(state, c, combo, table) {
  const failures = [];
  const say = (what) => failures.push(`${c.label} (${combo.join(", ")}): ${what}`);
  if (state.sliders.join(",") !== combo.join(",")) say(`sliders at ${state.sliders}, expected ${combo}`);
  const o = table.byCombination.get(combo.map(mod360).join(","));
  if (!o) return [`${c.label}: the table has no orientation for (${combo})`];

  // The sliders: one per angle, in the order the rotations apply, over the grid.
  const seq = [...table.convention.sequence].map((l) => "XYZ".indexOf(l));
  const names = table.convention.angles;
  names.forEach((name, k) => {
    const about = table.convention.frame === "intrinsic" ? `the body ${"xyz"[seq[k]]}` : `the world ${"XYZ"[seq[k]]}`;
    const label = `${k + 1}. ${name} (about ${about})`;
    if (state.labels[k] !== label) say(`slider ${k} is labelled '${state.labels[k]}', expected '${label}'`);
    if (state.ranges[k] !== `-180 180 ${table.step}`) say(`slider ${k} runs over '${state.ranges[k]}', not the grid`);
  });
  // Intrinsic rotations multiply on the right, extrinsic ones on the left.
  const factors = names.map((n, k) => `R${"xyz"[seq[k]]}(${n})`);
  const ordered = (table.convention.frame === "intrinsic" ? factors : factors.reverse()).join(" ");
  const product = `R = ${c.passive ? `(${ordered})^T` : ordered}`;
  if (!state.order.startsWith(product)) say(`the rotation order reads '${state.order}', expected it to start with '${product}'`);

  // Drawn tips: center + scale * P(R e_k), R the active rotation (the transpose when passive).
  const exactRows = o.matrix.map((row) => row.map(numeric));
  const r = c.passive ? exactRows[0].map((_, j) => exactRows.map((row) => row[j])) : exactRows;
  const [w, h] = state.box.split(" ").map(Number);
  const scale = 0.32 * Math.min(w, h), center = [w / 2, h / 2];
  const at = (length, world) => { const p = projected(world); return [center[0] + length * p[0], center[1] - length * p[1]]; };
  ["x", "y", "z"].forEach((name, k) => {
    const line = state.lines["body-axis-" + name];
    const tip = at(1.3 * scale, column(r, k));
    if (!line) return say(`no body axis ${name} drawn`);
    if (!near(line[0], center[0]) || !near(line[1], center[1]) || !near(line[2], tip[0]) || !near(line[3], tip[1]))
      say(`body axis ${name} drawn to (${line[2]}, ${line[3]}), R e_${name} projects to (${tip})`);
  });
  // The nose cone's tip (body (1, 0, 0)) and the right wing's tip (body (0, 0, 1)) are vertices.
  for (const [part, body] of [["nose", [1, 0, 0]], ["right-wing", [0, 0, 1]]]) {
    const expected = at(scale, apply(r, body));
    const found = state.polygons.some((p) => p.part === part && p.points.some((q) => near(q[0], expected[0]) && near(q[1], expected[1])));
    if (!found) say(`no ${part} polygon has its tip at (${expected})`);
  }

  // The exact strings, as `table` prints them.
  o.matrix.flat().forEach((entry, k) => {
    const id = "m" + Math.floor(k / 3) + (k % 3);
    if (state.shown[id] !== entry) say(`${id} shows '${state.shown[id]}', table has '${entry}'`);
  });
  for (const part of ["w", "x", "y", "z"])
    if (state.shown["q-" + part] !== o.quaternion[part]) say(`q.${part} shows '${state.shown["q-" + part]}', table has '${o.quaternion[part]}'`);
  o.axis.forEach((a, k) => { if (state.shown["axis-" + k] !== a) say(`axis[${k}] shows '${state.shown["axis-" + k]}', table has '${a}'`); });
  const angle = o.angle === null ? `arccos(${o.angle_cos})` : `${o.angle}\u00b0`;
  if (state.shown.angle !== angle) say(`angle shows '${state.shown.angle}', table has '${angle}'`);
  const canonical = names.map((n) => `${n} ${o.angles[n]}`).join(", ");
  if (!state.shown.canonical.endsWith(canonical) || !state.shown.canonical.includes(`orientation ${o.index} of ${table.distinct}`))
    say(`canonical angles shown as '${state.shown.canonical}', table has orientation ${o.index}: ${canonical}`);
  const others = o.combinations.map((t) => t.join(",")).filter((t) => t !== combo.map(mod360).join(",")).sort();
  const shownOthers = state.shown.others === "none" ? [] :
    [...state.shown.others.matchAll(/\((-?\d+), (-?\d+), (-?\d+)\)/g)].map((m) => m.slice(1).map(Number).map(mod360).join(",")).sort();
  if (others.join(" ") !== shownOthers.join(" ")) say(`other combinations shown '${state.shown.others}', table has ${others.join(" ")}`);

  // SINGULAR and the family; "only a + c counts" means (a + s, b, c - s) is the same orientation.
  if (o.singular !== (state.singular !== null)) say(`singular is ${o.singular} in the table, the page says '${state.singular}'`);
  if (o.singular && state.singular !== null) {
    const family = state.singular.match(/only (\S+) ([+-]) (\S+) counts/);
    if (!family || family[1] !== names[0] || family[3] !== names[2]) {
      say(`the singular family is not named: '${state.singular}'`);
    } else {
      const s = table.step, sign = family[2] === "+" ? -1 : 1;
      const moved = table.byCombination.get([combo[0] + s, combo[1], combo[2] + sign * s].map(mod360).join(","));
      if (moved !== o) say(`'${family[0]}', but (${combo[0] + s}, ${combo[1]}, ${combo[2] + sign * s}) is another orientation`);
    }
    // The two coinciding axes: the first rotation's (intrinsic: the world's) and the third's.
    const intrinsic = table.convention.frame === "intrinsic";
    const first = intrinsic ? unit(seq[0]) : column(r, seq[0]);
    const a = state.lines["coinciding-axis-first"], b = state.lines["coinciding-axis-third"];
    const end = at(1.3 * scale, first);
    if (!a || !b) say("the coinciding axes are not drawn");
    else {
      if (!near(a[2], end[0]) || !near(a[3], end[1])) say(`the ${names[0]} axis is drawn to (${a[2]}, ${a[3]}), expected (${end})`);
      const cross = (a[2] - a[0]) * (b[3] - b[1]) - (a[3] - a[1]) * (b[2] - b[0]);
      if (Math.abs(cross) > 1e-6 || !near((b[0] + b[2]) / 2, center[0]) || !near((b[1] + b[3]) / 2, center[1]))
        say("the third rotation's axis is not drawn on the first one's line");
    }
  } else if (state.lines["coinciding-axis-first"] || state.lines["coinciding-axis-third"]) {
    say("rotation axes drawn at a regular orientation");
  }
  for (const fault of labelFaults(state, o.singular)) say(fault);
  return failures;
}

// One case: its page loaded from file:// (offline), each combination set and checked.
async function runCase(browser, c, options = {}) {
  const args = [...c.args, "--step", String(c.step)];
  const table = options.table || loadTable(args);
  let html = rotproofOutput(["handout", "--format", "page", ...args]);
  if (options.tamper) html = options.tamper(html);
  const file = join(work, c.label.replace(/\W+/g, "_") + ".html");
  writeFileSync(file, html);
  const context = await browser.newContext({ offline: true, viewport: { width: 1200, height: 900 } });
  const page = await context.newPage();
  const failures = [];
  page.on("console", (m) => { if (m.type() === "error") failures.push(`${c.label}: console error: ${m.text()}`); });
  page.on("pageerror", (e) => failures.push(`${c.label}: script error: ${e.message}`));
  page.on("request", (q) => { if (!q.url().startsWith("file:")) failures.push(`${c.label}: the page requested ${q.url()}`); });
  await page.goto(pathToFileURL(file).href);
  for (const combo of c.combinations) {
    if (combo.keyboard) {
      // As a person would: the middle slider moved with the arrow keys, one grid step a press.
      await setSlider(page, 0, combo[0]);
      await setSlider(page, 2, combo[2]);
      await setSlider(page, 1, 0);
      await page.focus("#angle-1");
      for (let i = 0; i < Math.abs(combo[1]) / c.step; ++i) await page.keyboard.press(combo[1] > 0 ? "ArrowRight" : "ArrowLeft");
    } else {
      for (let k = 0; k < 3; ++k) await setSlider(page, k, combo[k]);
    }
    failures.push(...checkState(await readState(page), c, [...combo], table));
    if (combo.screenshot && options.screenshot) {
      const partial = join(outDir, ".handout-page.png.partial");
      await page.screenshot({ path: partial, fullPage: true, type: "png" });
      renameSync(partial, join(outDir, "handout-page.png"));
    }
  }
  await context.close();
  return failures;
}

const keyboard = (combo) => Object.assign(combo, { keyboard: true, screenshot: true });
const cases = [
  { label: "heading-attitude-bank step 15", args: [], step: 15,
    combinations: [[0, 0, 0], [30, 45, 60], keyboard([15, 90, 30]), [-90, -90, 45], [180, 15, -165], [-180, 180, 180], [105, -75, 135]] },
  { label: "ZXZ passive step 45", args: ["--convention", "ZXZ", "--passive"], step: 45, passive: true,
    combinations: [[45, 90, -45], [90, 0, 45], [135, 180, 0], [-135, 45, 180]] },
  { label: "extrinsic-xyz step 30", args: ["--convention", "extrinsic-xyz"], step: 30,
    combinations: [[30, 60, 90], [60, 90, 30], [0, -90, 120], [-150, 30, -60]] },
];

// Each negative control must make the checks fail.
function controls() {
  const base = cases[0];
  const only = (combinations) => ({ ...base, combinations });
  const table = loadTable(["--step", "15"]);
  const swapped = new Map(table.byCombination);
  // A wrong expected matrix: the transpose of the right one, for (30, 45, 60).
  const o = structuredClone(table.byCombination.get("30,45,60"));
  o.matrix = o.matrix[0].map((_, j) => o.matrix.map((row) => row[j]));
  for (const c of o.combinations) swapped.set(c.join(","), o);
  return [
    ["a wrong expected matrix", only([[30, 45, 60]]), { table: { ...table, byCombination: swapped } }],
    ["a page drawn from another view", only([[30, 45, 60]]), { tamper: (h) => h.replace('"azimuth":-30.0', '"azimuth":-25.0') }],
    // 2/4 is the same number as 1/2, so only the string comparison can see it.
    ["a page with an exact string spelt differently", only([[0, 0, 60]]), { tamper: (h) => h.replace('"1/2",', '"2/4",') }],
    ["a page whose family says minus", only([[15, 90, 30]]),
     { tamper: (h) => h.replace('"90":"heading + bank"', '"90":"heading - bank"') }],
    // Placement switched off: every label stays at its preferred spot, where "heading axis" lies on "x".
    ["a page that keeps every label at its preferred spot", only([[15, 90, 30]]),
     { tamper: (h) => h.replace("function placeLabels(labels, drawing, picture) {", "$& return;") }],
    ["a page that is never singular", only([[15, 90, 30]]), { tamper: (h) => h.replace("row[ROW.singular] === 1", "false") }],
    ["a page that draws a passive matrix as active", { ...cases[1], combinations: [[45, 90, -45]] },
     { tamper: (h) => h.replace("if (data.passive) m[j][i]", "if (false) m[j][i]") }],
    ["a page with its sliders in the wrong order", only([[0, 0, 0]]),
     { tamper: (h) => h.replace('"names":["heading","attitude","bank"]', '"names":["bank","attitude","heading"]') }],
    ["a page with a console error", only([[0, 0, 0]]), { tamper: (h) => h.replace("update();\n})();", "update();\nconsole.error('tampered');\n})();") }],
    ["a page that loads an image from the network", only([[0, 0, 0]]),
     { tamper: (h) => h.replace("</body>", '<img src="https://example.invalid/a.png" alt=""></body>') }],
  ];
}

const chromiumPath = process.env.ROTPROOF_CHROMIUM || "/usr/bin/chromium";
if (!existsSync(chromiumPath)) {
  console.error(`FAIL: no chromium at ${chromiumPath} (./run installs the Debian package chromium)`);
  process.exit(1);
}
// Chromium refuses to start as root with its sandbox on (as in a container): --no-sandbox.
const browser = await chromium.launch({ executablePath: chromiumPath, args: ["--no-sandbox"], headless: true });
let status = 0;
try {
  if (mode === "--self-test") {
    for (const [name, c, options] of controls()) {
      const caught = await runCase(browser, c, options);
      if (caught.length === 0) { console.error(`FAIL: ${name} was not caught`); status = 1; }
      else console.log(`ok: ${name} caught: ${caught[0]}`);
    }
  } else {
    for (const c of cases) {
      const failures = await runCase(browser, c, { screenshot: true });
      for (const f of failures) console.error("FAIL: " + f);
      if (failures.length > 0) status = 1;
      else console.log(`ok: ${c.label}, ${c.combinations.length} combinations`);
    }
    if (status === 0) console.log(`screenshot: ${join(outDir, "handout-page.png")}`);
  }
} finally {
  await browser.close();
  rmSync(work, { recursive: true, force: true });
}
console.log(`check_page: ${((Date.now() - started) / 1000).toFixed(1)} s`);
process.exit(status);
