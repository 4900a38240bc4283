// Checks which rotproof convention each of three.js's six Euler orders equals, against THREE.Euler itself.
// Usage: node check_threejs.mjs ROTPROOF THREE_PREFIX [STEP]
//   THREE_PREFIX is a folder with node_modules/three (npm install --no-save --prefix THREE_PREFIX three).
//
// For each three.js order O and each of rotproof's 12 Tait-Bryan conventions C (three.js has no
// proper Euler orders), every orientation of `rotproof table --convention C --step STEP` whose
// three canonical angles are non-zero is rebuilt with new THREE.Euler(x, y, z, O) and
// Matrix4.makeRotationFromEuler, at its canonical angles and at every grid combination reaching
// it. three.js takes the angles about x, y and z, not in sequence order: rotproof's angle k is
// about axis C.sequence[k], so it becomes three.js's argument for that axis. C matches O when
// every matrix agrees to 1e-12. Expected: intrinsic-O and, with the same angle about each axis,
// extrinsic-reverse(O) (intrinsic X-Y-Z equals extrinsic Z-Y-X), and nothing else; anything else
// is a FAIL (exit 1), so a check that matched everything, or nothing, would fail.
// Then, report only: whether Euler.setFromRotationMatrix(matrix, O) returns rotproof's canonical
// angles of intrinsic-O (the free angle at gimbal lock is a choice, so a difference is a fact to
// report, not an error; the decoded angles must rebuild the matrix, which is checked).
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [rotproof, prefix, step = '30'] = process.argv.slice(2);
if (!rotproof || !prefix) {
  console.error('usage: node check_threejs.mjs ROTPROOF THREE_PREFIX [STEP]');
  process.exit(2);
}
const threeModule = join(prefix, 'node_modules', 'three', 'build', 'three.module.js');
if (!existsSync(threeModule)) {
  console.error(`check_threejs: ${threeModule} not found (npm install --no-save --prefix ${prefix} three)`);
  process.exit(1);
}
const THREE = await import(pathToFileURL(threeModule).href);
const TOLERANCE = 1e-12;
const DEG = Math.PI / 180;

function rotproofJson(...args) {
  return JSON.parse(execFileSync(rotproof, args, { encoding: 'utf8', maxBuffer: 1 << 28 }));
}

// An exact value as rotproof prints it ("(sqrt(2) + sqrt(6))/4") as a double.
const exactCache = new Map();
function exactToNumber(text) {
  if (!exactCache.has(text)) {
    if (!/^[0-9sqrt()+\-*/ ]+$/.test(text)) throw new Error(`exactToNumber(): not an exact value: ${text}`);
    exactCache.set(text, Function('sqrt', `return (${text});`)(Math.sqrt));
  }
  return exactCache.get(text);
}

// rows[i][j] of a THREE.Matrix4's rotation part (elements are column-major).
function rows(m4) {
  const e = m4.elements;
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => e[j * 4 + i]));
}

function maxError(a, b) {
  let err = 0;
  for (let i = 0; i < 3; ++i) for (let j = 0; j < 3; ++j) err = Math.max(err, Math.abs(a[i][j] - b[i][j]));
  return err;
}

// The three.js matrix for angles (degrees) about sequence[k].
function threeMatrix(sequence, angles, order) {
  const about = { X: 0, Y: 0, Z: 0 };
  for (let k = 0; k < 3; ++k) about[sequence[k]] = angles[k] * DEG;
  const euler = new THREE.Euler(about.X, about.Y, about.Z, order);
  return rows(new THREE.Matrix4().makeRotationFromEuler(euler));
}

// Cases of one table: {sequence, orientations, triples: [{angles, matrix}], table}.
function cases(id) {
  const table = rotproofJson('table', '--convention', id, '--step', step, '--format', 'json');
  const names = table.convention.angles;
  const triples = [];
  let orientations = 0;
  for (const o of table.orientations) {
    const canonical = names.map((n) => o.angles[n]);
    if (canonical.some((a) => a === 0)) continue;
    ++orientations;
    const matrix = o.matrix.map((row) => row.map(exactToNumber));
    for (const angles of [canonical, ...o.combinations]) triples.push({ angles, matrix });
  }
  return { sequence: table.convention.sequence, orientations, triples, table };
}

const conventions = rotproofJson('conventions', '--format', 'json');
const taitBryan = conventions.filter((c) => new Set(c.sequence).size === 3);
const tables = new Map(taitBryan.map((c) => [c.id, cases(c.id)]));
const orders = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'];
let passed = 0;
let failed = 0;

console.log(`three.js r${THREE.REVISION}, rotproof table --step ${step}, ${taitBryan.length} Tait-Bryan conventions`);
for (const order of orders) {
  const matches = [];
  for (const c of taitBryan) {
    const t = tables.get(c.id);
    if (t.triples.every(({ angles, matrix }) => maxError(threeMatrix(t.sequence, angles, order), matrix) <= TOLERANCE))
      matches.push(`${c.id} (${t.orientations} orientations, ${t.triples.length} angle triples)`);
  }
  const expected = [`intrinsic-${order}`, `extrinsic-${[...order].reverse().join('')}`];
  const ok = matches.length === 2 && expected.every((id) => matches.some((m) => m.startsWith(`${id} `)));
  if (ok) ++passed;
  else ++failed;
  console.log(`${ok ? 'OK' : 'FAIL'} three.js '${order}' = ${matches.length ? matches.join(' = ') : 'no rotproof convention'}`);
}

// Report only: three.js's decoder against rotproof's canonical angles.
for (const order of orders) {
  const t = tables.get(`intrinsic-${order}`);
  const names = t.table.convention.angles;
  let same = 0;
  let singular = 0;
  let singularSame = 0;
  const differ = [];
  let rebuilt = true;
  for (const o of t.table.orientations) {
    const matrix = o.matrix.map((row) => row.map(exactToNumber));
    const m4 = new THREE.Matrix4().set(...matrix[0], 0, ...matrix[1], 0, ...matrix[2], 0, 0, 0, 0, 1);
    const e = new THREE.Euler().setFromRotationMatrix(m4, order);
    const about = { X: e.x / DEG, Y: e.y / DEG, Z: e.z / DEG };
    const decoded = [...order].map((axis) => about[axis]);
    if (maxError(threeMatrix(order, decoded, order), matrix) > 1e-9) {
      rebuilt = false;
      console.log(`FAIL three.js '${order}' decodes ${JSON.stringify(o.angles)} to ${decoded}, which does not rebuild the matrix`);
    }
    const canonical = names.map((n) => o.angles[n]);
    const agree = decoded.every((a, k) => Math.abs(a - canonical[k]) < 1e-9 || Math.abs(Math.abs(a - canonical[k]) - 360) < 1e-9);
    if (agree) ++same;
    else if (differ.length < 2) differ.push(`${canonical} -> ${decoded.map((a) => +a.toFixed(9))}`);
    if (o.singular) {
      ++singular;
      if (agree) ++singularSame;
    }
  }
  if (rebuilt) ++passed;
  else ++failed;
  console.log(`decoder: three.js '${order}' setFromRotationMatrix gives rotproof's canonical angles for ${same} of ` +
              `${t.table.orientations.length} orientations (${singularSame} of ${singular} singular)` +
              (differ.length ? `; e.g. ${differ.join(', ')}` : ''));
}
console.log(`three.js: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
