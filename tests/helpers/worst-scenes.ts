/**
 * The worst scenes of the extreme tests, shared by them: long slivers through one
 * point, of random lengths on either side (centre, median and VVH kd-trees once
 * multiplied their references without end on these). As script text, to be run
 * in a child process (runIsolated) with a small heap.
 */
export const SLIVERS_SCRIPT = `
function slivers(n: number): { positions: Float64Array; indices: Uint32Array } {
  let seed = 7;
  const random = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
  const positions = new Float64Array(9 * n), c = [0.1, 0.2, 0.3];
  for (let i = 0; i < n; i++) {
    const d = [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1];
    const l = Math.hypot(d[0], d[1], d[2]);
    const a = random(), b = random();
    for (let k = 0; k < 3; k++) {
      positions[9 * i + k] = c[k] - a * d[k] / l;
      positions[9 * i + 3 + k] = c[k] + b * d[k] / l;
      positions[9 * i + 6 + k] = c[k] + b * d[k] / l + 1e-3 * d[(k + 1) % 3] / l;
    }
  }
  return { positions, indices: Uint32Array.from({ length: 3 * n }, (_, i) => i) };
}
`;

/** What an isolated build reports through catchToReport's attempt(). */
export interface Attempt { ok: boolean; name?: string; message?: string; value?: unknown }
