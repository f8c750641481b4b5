/**
 * `npm run bench -- range`: the dynamic range each structure supports, per
 * precision, measured rather than typed: a small scene scaled by 2^k for k
 * across the whole float64 range, rays scaled alike, and each structure's
 * answers compared with its answers at scale 1 (which the property tests
 * compare with brute force). Built directly and through the registry (which
 * rescales). Writes the table to docs/range.md.
 */
import { writeFileSync } from 'node:fs';
import type { BenchSuite, BenchTable } from '../harness';
import type { Hit, Ray, RayAccelerator, TriangleMesh, Vec3 } from '../../../src/core/types';
import { acceleratorEntries, acceleratorNames, accelerators } from '../../../src/core/accelerators';
import { randomSoup } from '../../../src/core/scenes/soup';
import { mulberry32 } from '../../../src/core/random';
import { RAW_EXPONENT_LIMIT, FLOAT32_EXPONENT_LIMIT, RESCALE_EXPONENT_LIMIT } from '../../../src/core/geometry/range';

type Outcome = 'exact' | 'refused' | 'wrong' | 'unrepresentable';

function scaleBy(x: number, k: number): number {
  let v = x, rest = k;
  while (rest > 1000) { v *= 2 ** 1000; rest -= 1000; }
  while (rest < -1000) { v *= 2 ** -1000; rest += 1000; }
  return v * 2 ** rest;
}

function baseScene(): { mesh: TriangleMesh; rays: Ray[] } {
  const soup = randomSoup(60, 11, 0.4);
  const mesh = { positions: Float64Array.from(soup.positions, (x) => (Math.abs(x) < 2 ** -8 ? 2 ** -8 : x)), indices: soup.indices };
  const random = mulberry32(5), rays: Ray[] = [];
  const p = mesh.positions, ix = mesh.indices;
  for (let i = 0; i < 24; i++) {
    const origin: Vec3 = [random() * 4 - 2, random() * 4 - 2, 3];
    const tri = i % (ix.length / 3), u = 0.3, v = 0.3;
    const target = [0, 1, 2].map((c) => (1 - u - v) * p[3 * ix[3 * tri] + c] + u * p[3 * ix[3 * tri + 1] + c] + v * p[3 * ix[3 * tri + 2] + c]);
    rays.push({ origin, direction: target.map((x, c) => x - origin[c]) as Vec3 });
  }
  return { mesh, rays };
}

function probe(build: (m: TriangleMesh) => RayAccelerator, mesh: TriangleMesh, rays: Ray[], want: (Hit | null)[], k: number): Outcome {
  const positions = Float64Array.from(mesh.positions, (x) => scaleBy(x, k));
  // Below about 2^-1000 the scaled coordinates (of the scene or of the rays) lose bits (subnormals): no exact answer to compare with.
  const exact = (x: number) => scaleBy(scaleBy(x, k), -k) === x;
  if (!mesh.positions.every(exact) || !rays.every((r) => r.origin.every(exact) && r.direction.every(exact))) return 'unrepresentable';
  let structure: RayAccelerator;
  try { structure = build({ positions, indices: mesh.indices }); } catch (e) { return e instanceof RangeError ? 'refused' : 'wrong'; }
  try {
    for (let i = 0; i < rays.length; i++) {
      const r = rays[i];
      const got = structure.intersect({ origin: r.origin.map((x) => scaleBy(x, k)) as Vec3, direction: r.direction.map((x) => scaleBy(x, k)) as Vec3 });
      const w = want[i];
      if ((got === null) !== (w === null)) return 'wrong';
      if (got && w && (got.triangle !== w.triangle || got.t !== w.t || got.u !== w.u || got.v !== w.v)) return 'wrong';
    }
  } catch (e) {
    return e instanceof RangeError ? 'refused' : 'wrong';
  }
  return 'exact';
}

/** "2^-200 .. 2^199" for the runs of k with the given outcome. */
function runs(ks: number[], outcomes: Outcome[], wanted: Outcome): string {
  const parts: string[] = [];
  let start: number | null = null;
  for (let i = 0; i <= ks.length; i++) {
    const hit = i < ks.length && outcomes[i] === wanted;
    if (hit && start === null) start = ks[i];
    if (!hit && start !== null) { parts.push(`2^${start} .. 2^${ks[i - 1]}`); start = null; }
  }
  return parts.length ? parts.join(', ') : '—';
}

export const rangeSuite: BenchSuite = {
  name: 'range',
  description: 'the float64 range each structure answers exactly, per precision, built directly and through the registry (writes docs/range.md)',
  run({ quick, log }) {
    const { mesh, rays } = baseScene();
    const step = quick ? 40 : 10;
    const ks: number[] = [];
    for (let k = -1070; k <= 1020; k += step) ks.push(k);
    if (!ks.includes(0)) ks.push(0);
    ks.sort((a, b) => a - b);
    const rows: (string | number)[][] = [];
    let wrongCount = 0;
    for (const name of acceleratorNames) {
      const entry = acceleratorEntries[name];
      const precision = entry.schema.precision;
      const precisions = precision && precision.type === 'enum' ? precision.values : ['float64'];
      for (const p of precisions) {
        const options = precision ? { precision: p } : {};
        const direct = (m: TriangleMesh) => entry.build(m, options);
        const registry = (m: TriangleMesh) => accelerators[name](m, options);
        const want = rays.map((r) => registry(mesh).intersect(r));
        const d = ks.map((k) => probe(direct, mesh, rays, want, k));
        const r = ks.map((k) => probe(registry, mesh, rays, want, k));
        const wrong = [...d, ...r].filter((o) => o === 'wrong').length;
        wrongCount += wrong;
        rows.push([name, precision ? p : '(float64 only)', runs(ks, d, 'exact'), runs(ks, d, 'refused'), runs(ks, r, 'exact'), runs(ks, r, 'refused'),
          wrong === 0 ? 'none' : `${runs(ks, d, 'wrong')} / ${runs(ks, r, 'wrong')}`]);
        log(`${name} ${p}: ${wrong} wrong`);
      }
    }
    const table: BenchTable = {
      title: 'Supported range: where each structure answers exactly (scene and rays scaled by 2^k)',
      columns: ['structure', 'precision', 'built directly: exact', 'built directly: refused', 'registry: exact', 'registry: refused', 'wrong answers'],
      rows,
      notes: [
        `k from ${ks[0]} to ${ks[ks.length - 1]} in steps of ${step}: a soup of 60 triangles with coordinates from 2^-8 to 2 scaled by 2^k, and 24 rays aimed at triangles scaled alike.`,
        '"exact": every hit equal (triangle, t, u, v) to the answer at scale 1; "refused": a RangeError that names the extent and the supported range.',
        `Built directly, a structure takes scenes within 2^±${RAW_EXPONENT_LIMIT} (float32 storage within 2^±${FLOAT32_EXPONENT_LIMIT}); the registry rescales scenes outside 2^±${RESCALE_EXPONENT_LIMIT} by a power of two, which is exact.`,
        'Below about 2^-1000 the scaled scene or rays are no longer exact themselves (their coordinates become subnormal numbers and lose bits), so those scales are not judged.',
        wrongCount === 0 ? 'No structure gave a wrong answer anywhere: each either answered exactly or refused.' : `WRONG ANSWERS: ${wrongCount} probes.`,
      ],
    };
    const doc = [
      '# Supported dynamic range',
      '',
      'Generated by `npm run bench -- range` (tests/bench/suites/range.ts); do not edit by hand.',
      'Why and how: src/core/geometry/range.ts and src/core/rangeSafe.ts.',
      '',
      `| ${table.columns.join(' | ')} |`,
      `|${table.columns.map(() => '---').join('|')}|`,
      ...rows.map((row) => `| ${row.join(' | ')} |`),
      '',
      ...table.notes!.map((n) => `- ${n}`),
      '',
    ].join('\n');
    if (!quick) writeFileSync('docs/range.md', doc);
    return [table];
  },
};
