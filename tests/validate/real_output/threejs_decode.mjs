// Decodes rotproof stress vectors with three.js's Euler.setFromRotationMatrix for one order, writing a fixture CSV.
// Usage: node threejs_decode.mjs THREE_PREFIX ORDER < stress.csv > threejs-ORDER.csv
//   THREE_PREFIX holds node_modules/three; ORDER is one of XYZ YZX ZXY XZY YXZ ZYX, and stdin is
//   `rotproof vectors --stress --convention intrinsic-ORDER` (three.js order O is rotproof's
//   intrinsic-O). Output: family, the convention's three angle names, m00 ... m22; the angles are
//   what three.js returned (radians, 17 significant digits), the matrix is the input's text.
import { readFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [prefix, order] = process.argv.slice(2);
if (!prefix || !['XYZ', 'YZX', 'ZXY', 'XZY', 'YXZ', 'ZYX'].includes(order)) {
  console.error('usage: node threejs_decode.mjs THREE_PREFIX XYZ|YZX|ZXY|XZY|YXZ|ZYX < stress.csv');
  process.exit(2);
}
const threeModule = join(prefix, 'node_modules', 'three', 'build', 'three.module.js');
if (!existsSync(threeModule)) {
  console.error(`threejs_decode: ${threeModule} not found`);
  process.exit(1);
}
const THREE = await import(pathToFileURL(threeModule).href);

// A double as C's printf("%.17g") writes it (exact value, ties to even), so every fixture spells
// numbers the same way. toPrecision would round ties away from zero and switch to exponents elsewhere.
function g17(x) {
  if (Object.is(x, -0)) return '-0';
  if (x === 0) return '0';
  const sign = x < 0 ? '-' : '';
  // x = mantissa * 2^exp2 exactly, mantissa an integer below 2^53.
  const bits = new DataView(new ArrayBuffer(8));
  bits.setFloat64(0, Math.abs(x));
  const hi = bits.getUint32(0), lo = bits.getUint32(4);
  const biased = hi >>> 20;
  let mantissa = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  if (biased !== 0) mantissa |= 1n << 52n;
  const exp2 = (biased === 0 ? 1 : biased) - 1075;
  // Exact decimal: digits * 10^exp10.
  let digits, exp10;
  if (exp2 >= 0) [digits, exp10] = [(mantissa << BigInt(exp2)).toString(), 0];
  else [digits, exp10] = [(mantissa * 5n ** BigInt(-exp2)).toString(), exp2];
  // Round to 17 significant digits, ties to even.
  if (digits.length > 17) {
    const dropped = digits.length - 17;
    let kept = BigInt(digits.slice(0, 17));
    const rest = digits.slice(17);
    const half = '5' + '0'.repeat(rest.length - 1);
    if (rest > half || (rest === half && kept % 2n === 1n)) kept += 1n;
    digits = kept.toString();
    exp10 += dropped;
    if (digits.length > 17) [digits, exp10] = [digits.slice(0, 17), exp10 + 1];
  }
  const exponent = exp10 + digits.length - 1;  // of the leading digit
  const significant = digits.replace(/0+$/, '');
  if (exponent < -4 || exponent >= 17) {
    const m = significant.length > 1 ? `${significant[0]}.${significant.slice(1)}` : significant;
    return `${sign}${m}e${exponent < 0 ? '-' : '+'}${String(Math.abs(exponent)).padStart(2, '0')}`;
  }
  if (exponent < 0) return `${sign}0.${'0'.repeat(-exponent - 1)}${significant}`;
  if (significant.length <= exponent + 1) return sign + significant + '0'.repeat(exponent + 1 - significant.length);
  return `${sign}${significant.slice(0, exponent + 1)}.${significant.slice(exponent + 1)}`;
}

const lines = readFileSync(0, 'utf8').split('\n').filter((l) => l.length > 0);
const header = lines[0].split(',');
const matrixNames = ['m00', 'm01', 'm02', 'm10', 'm11', 'm12', 'm20', 'm21', 'm22'];
const skip = new Set(['family', ...matrixNames, 'qw', 'qx', 'qy', 'qz', 'axis_x', 'axis_y', 'axis_z', 'angle']);
const angleNames = header.filter((name) => !skip.has(name));
const familyAt = header.indexOf('family');
const matrixAt = matrixNames.map((name) => header.indexOf(name));
if (angleNames.length !== 3 || familyAt < 0 || matrixAt.includes(-1)) {
  console.error(`threejs_decode: unexpected header: ${lines[0]}`);
  process.exit(1);
}

const out = [['family', ...angleNames, ...matrixNames].join(',')];
const m4 = new THREE.Matrix4();
const euler = new THREE.Euler();
for (const line of lines.slice(1)) {
  const fields = line.split(',');
  const text = matrixAt.map((i) => fields[i]);
  const m = text.map(Number);
  // Matrix4.set takes the entries row by row; the fourth row and column make it homogeneous.
  m4.set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
  euler.setFromRotationMatrix(m4, order);
  // three.js keeps the angle about each axis in .x/.y/.z; rotproof's angle k is about order[k].
  const angles = [...order].map((axis) => euler[axis.toLowerCase()]);
  out.push([fields[familyAt], ...angles.map(g17), ...text].join(','));
}
process.stdout.write(out.join('\n') + '\n');
