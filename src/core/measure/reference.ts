/**
 * The lab's exact reference: what a perfect ray tracer answers, against which
 * every configuration's answers are counted (accuracy.ts).
 *
 * Exact, and fast enough to run on every ray of the lab:
 * 1. Candidates: a plain bounding-box tree over the triangles whose boxes are
 *    padded and whose slab intervals are widened, so that it can only ever
 *    return too many triangles, never too few.
 * 2. A filter in float64: Cramer's rule with an error bound (the permanent of
 *    each determinant, Shewchuk's idea for exact predicates). Each subtraction
 *    of two doubles is exactly rounded and the determinant adds a few roundings
 *    more, so the true value lies within 1e-12 x permanent of the computed one
 *    (about a thousand times the worst case). When a sign is clear by that
 *    margin, float64 decides.
 * 3. Otherwise, and for the t of the nearest hit, BigInt arithmetic decides
 *    (exact.ts), and the tie at an exactly equal t goes to the lower index.
 *
 * The answer's t is the exact t rounded to the nearest double.
 */
import type { Ray, TriangleMesh } from '../types';
import { compareExact, exactToNumber, exactTriangleT, type ExactT } from './exact';

export interface ReferenceHit {
  triangle: number;
  /** The exact t, rounded to a double. */
  t: number;
  /** Other triangles hit at exactly the same t (ascending), or null: any of them is as right as `triangle`. */
  ties: number[] | null;
}

/** The filter's verdict on one candidate: a sure miss, a sure hit at t (relative error below errT), or "ask BigInt". */
const MISS = 0, HIT = 1, UNSURE = 2;
/** The filter's margin, relative to a determinant's permanent. */
const MARGIN = 1e-12;
/** Below this a permanent's products may have lost digits to underflow: ask BigInt. */
const TINY = 1e-280;
/** Padding of the candidate tree's boxes and slab intervals, relative. */
const PAD = 1e-9;

const exponent = (x: number): number => (x === 0 ? 0 : Math.floor(Math.log2(x)));

export class ExactReference {
  readonly triangleCount: number;
  /** Tests the float64 filter decided, and tests that went to BigInt: how often exactness costs. */
  filtered = 0;
  exact = 0;
  private readonly positions: Float32Array | Float64Array;
  private readonly indices: Uint32Array;
  // The candidate tree: padded bounds, and for each node either a triangle range or two children.
  private readonly nodeBounds: Float64Array;
  private readonly nodeFirst: Uint32Array;
  private readonly nodeCount: Uint32Array;
  private readonly nodeLeft: Int32Array;
  private readonly order: Uint32Array;
  private nodes = 0;
  private tFilter = 0;
  private errFilter = 0;

  constructor(mesh: TriangleMesh) {
    this.positions = mesh.positions;
    this.indices = mesh.indices;
    const n = this.triangleCount = mesh.indices.length / 3;
    const boxes = new Float64Array(6 * n), centres = new Float64Array(3 * n);
    const p = mesh.positions, ix = mesh.indices;
    for (let t = 0; t < n; t++) {
      for (let k = 0; k < 3; k++) {
        const a = p[3 * ix[3 * t] + k], b = p[3 * ix[3 * t + 1] + k], c = p[3 * ix[3 * t + 2] + k];
        boxes[6 * t + k] = Math.min(a, b, c);
        boxes[6 * t + 3 + k] = Math.max(a, b, c);
        centres[3 * t + k] = boxes[6 * t + k] / 2 + boxes[6 * t + 3 + k] / 2;
      }
    }
    const capacity = Math.max(1, 2 * n);
    this.nodeBounds = new Float64Array(6 * capacity);
    this.nodeFirst = new Uint32Array(capacity);
    this.nodeCount = new Uint32Array(capacity);
    this.nodeLeft = new Int32Array(capacity).fill(-1);
    this.order = Uint32Array.from({ length: n }, (_, i) => i);
    if (n > 0) this.build(boxes, centres);
  }

  /** Splits at the middle of the centres' box on its longest side (by count when the centres coincide), leaves of at most 4. */
  private build(boxes: Float64Array, centres: Float64Array): void {
    const order = this.order;
    const pending: number[] = [this.addNode(0, this.triangleCount, boxes)];
    while (pending.length > 0) {
      const node = pending.pop()!;
      const first = this.nodeFirst[node], count = this.nodeCount[node];
      if (count <= 4) continue;
      const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      for (let i = first; i < first + count; i++) {
        for (let k = 0; k < 3; k++) {
          const c = centres[3 * order[i] + k];
          if (c < lo[k]) lo[k] = c;
          if (c > hi[k]) hi[k] = c;
        }
      }
      const axis = hi[0] - lo[0] >= hi[1] - lo[1] ? (hi[0] - lo[0] >= hi[2] - lo[2] ? 0 : 2) : (hi[1] - lo[1] >= hi[2] - lo[2] ? 1 : 2);
      const plane = lo[axis] / 2 + hi[axis] / 2;
      let i = first, j = first + count - 1;
      while (i <= j) {
        if (centres[3 * order[i] + axis] <= plane) i++;
        else { const tmp = order[i]; order[i] = order[j]; order[j] = tmp; j--; }
      }
      let mid = i;
      if (mid === first || mid === first + count) mid = first + (count >> 1);
      const left = this.addNode(first, mid - first, boxes);
      this.addNode(mid, first + count - mid, boxes);
      this.nodeLeft[node] = left;
      pending.push(left, left + 1);
    }
  }

  private addNode(first: number, count: number, boxes: Float64Array): number {
    const node = this.nodes++;
    this.nodeFirst[node] = first;
    this.nodeCount[node] = count;
    const b = this.nodeBounds, f = 6 * node;
    for (let k = 0; k < 3; k++) { b[f + k] = Infinity; b[f + 3 + k] = -Infinity; }
    for (let i = first; i < first + count; i++) {
      const g = 6 * this.order[i];
      for (let k = 0; k < 3; k++) {
        if (boxes[g + k] < b[f + k]) b[f + k] = boxes[g + k];
        if (boxes[g + 3 + k] > b[f + 3 + k]) b[f + 3 + k] = boxes[g + 3 + k];
      }
    }
    // Padded by a hair of the box's size and distance from the origin: the tree may return too much, never too little.
    for (let k = 0; k < 3; k++) {
      const pad = PAD * (Math.abs(b[f + k]) + Math.abs(b[f + 3 + k]) + (b[f + 3 + k] - b[f + k])) + Number.MIN_VALUE;
      b[f + k] -= pad;
      b[f + 3 + k] += pad;
    }
    return node;
  }

  /** The widened slab test: the entry t, or Infinity on a sure miss. */
  private entry(node: number, o: readonly number[], d: readonly number[], tMin: number, tMax: number): number {
    const b = this.nodeBounds, f = 6 * node;
    let t0 = tMin - PAD * Math.abs(tMin), t1 = tMax + PAD * Math.abs(tMax);
    for (let k = 0; k < 3; k++) {
      if (d[k] === 0) {
        if (o[k] < b[f + k] || o[k] > b[f + 3 + k]) return Infinity;
        continue;
      }
      let a = (b[f + k] - o[k]) / d[k], c = (b[f + 3 + k] - o[k]) / d[k];
      if (a > c) { const tmp = a; a = c; c = tmp; }
      a -= PAD * Math.abs(a);
      c += PAD * Math.abs(c);
      // NaN (a subnormal d) leaves the interval as it is: conservative.
      if (a > t0) t0 = a;
      if (c < t1) t1 = c;
      if (t0 > t1) return Infinity;
    }
    return t0;
  }

  /**
   * The float64 filter: MISS, HIT (then this.tFilter and this.errFilter hold
   * t and a bound of its relative error) or UNSURE.
   */
  private filter(tri: number, o: readonly number[], d: readonly number[], tMin: number, tMax: number): number {
    const p = this.positions, ix = this.indices;
    const a = 3 * ix[3 * tri], b = 3 * ix[3 * tri + 1], c = 3 * ix[3 * tri + 2];
    let e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
    let e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
    let sx = o[0] - p[a], sy = o[1] - p[a + 1], sz = o[2] - p[a + 2];
    let dx = -d[0], dy = -d[1], dz = -d[2];
    // Bring lengths and the direction near 1 by powers of two (exact), so products neither overflow nor underflow.
    const k = exponent(Math.max(Math.abs(e1x), Math.abs(e1y), Math.abs(e1z), Math.abs(e2x), Math.abs(e2y), Math.abs(e2z), Math.abs(sx), Math.abs(sy), Math.abs(sz)));
    const j = exponent(Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz)));
    if (!Number.isFinite(k) || !Number.isFinite(j)) return UNSURE;
    const ks = 2 ** -k, js = 2 ** -j;
    if (ks === 0 || js === 0 || !Number.isFinite(ks) || !Number.isFinite(js)) return UNSURE;
    e1x *= ks; e1y *= ks; e1z *= ks; e2x *= ks; e2y *= ks; e2z *= ks; sx *= ks; sy *= ks; sz *= ks;
    dx *= js; dy *= js; dz *= js;
    // The four determinants of Cramer's rule (columns), each with its permanent.
    const m1 = e2y * dz - e2z * dy, m1p = Math.abs(e2y * dz) + Math.abs(e2z * dy);
    const m2 = e2x * dz - e2z * dx, m2p = Math.abs(e2x * dz) + Math.abs(e2z * dx);
    const m3 = e2x * dy - e2y * dx, m3p = Math.abs(e2x * dy) + Math.abs(e2y * dx);
    const det = e1x * m1 - e1y * m2 + e1z * m3;
    const detP = Math.abs(e1x) * m1p + Math.abs(e1y) * m2p + Math.abs(e1z) * m3p;
    const du = sx * m1 - sy * m2 + sz * m3;
    const duP = Math.abs(sx) * m1p + Math.abs(sy) * m2p + Math.abs(sz) * m3p;
    const n1 = sy * dz - sz * dy, n1p = Math.abs(sy * dz) + Math.abs(sz * dy);
    const n2 = sx * dz - sz * dx, n2p = Math.abs(sx * dz) + Math.abs(sz * dx);
    const n3 = sx * dy - sy * dx, n3p = Math.abs(sx * dy) + Math.abs(sy * dx);
    const dv = e1x * n1 - e1y * n2 + e1z * n3;
    const dvP = Math.abs(e1x) * n1p + Math.abs(e1y) * n2p + Math.abs(e1z) * n3p;
    const q1 = e2y * sz - e2z * sy, q1p = Math.abs(e2y * sz) + Math.abs(e2z * sy);
    const q2 = e2x * sz - e2z * sx, q2p = Math.abs(e2x * sz) + Math.abs(e2z * sx);
    const q3 = e2x * sy - e2y * sx, q3p = Math.abs(e2x * sy) + Math.abs(e2y * sx);
    const dt = e1x * q1 - e1y * q2 + e1z * q3;
    const dtP = Math.abs(e1x) * q1p + Math.abs(e1y) * q2p + Math.abs(e1z) * q3p;
    if (!(detP > TINY) || !Number.isFinite(detP + duP + dvP + dtP)) return UNSURE;
    const eDet = MARGIN * detP, eU = MARGIN * duP, eV = MARGIN * dvP, eT = MARGIN * dtP;
    if (Math.abs(det) <= eDet) return UNSURE;
    const sign = det > 0 ? 1 : -1;
    const U = sign * du, V = sign * dv, D = sign * det, W = D - U - V, eW = eDet + eU + eV;
    if (U < -eU || V < -eV || W < -eW) return MISS;
    if (U <= eU || V <= eV || W <= eW) return UNSURE;
    // t = dt / det in the scaled frame, times 2^(k - j) back in the scene's.
    const t = (dt / det) * 2 ** (k - j);
    const err = (dtP > TINY ? eT / Math.abs(dt) : Infinity) + eDet / Math.abs(det);
    if (!Number.isFinite(t) || !(err < 1e-6)) return UNSURE;
    const slack = err * Math.abs(t);
    if (t + slack < tMin || t - slack > tMax) return MISS;
    if (t - slack < tMin || t + slack > tMax) return UNSURE;
    this.tFilter = t;
    this.errFilter = slack;
    return HIT;
  }

  /** The nearest hit of the ray, exactly, or null. */
  nearest(ray: Ray): ReferenceHit | null {
    const o = ray.origin, d = ray.direction, tMin = ray.tMin ?? 0, tMax = ray.tMax ?? Infinity;
    if (this.triangleCount === 0) return null;
    // Candidates that hit, each with t and the bound of its error (exact ones: error 0).
    const hits: { tri: number; t: number; err: number; exact: ExactT | null }[] = [];
    let bound = tMax; // the nearest hit's t plus its error: nothing beyond it can win
    const stack = [0];
    while (stack.length > 0) {
      const node = stack.pop()!;
      if (this.entry(node, o, d, tMin, bound) === Infinity) continue;
      const left = this.nodeLeft[node];
      if (left >= 0) { stack.push(left + 1, left); continue; }
      const first = this.nodeFirst[node], end = first + this.nodeCount[node];
      for (let i = first; i < end; i++) {
        const tri = this.order[i];
        const verdict = this.filter(tri, o, d, tMin, tMax);
        if (verdict === MISS) { this.filtered++; continue; }
        if (verdict === HIT) {
          this.filtered++;
          hits.push({ tri, t: this.tFilter, err: this.errFilter, exact: null });
          if (this.tFilter + this.errFilter < bound) bound = this.tFilter + this.errFilter;
          continue;
        }
        this.exact++;
        const exact = exactTriangleT(this.positions, this.indices, tri, o, d, tMin, tMax);
        if (exact === null) continue;
        const t = exactToNumber(exact);
        hits.push({ tri, t, err: Math.abs(t) * 2 ** -50, exact });
        if (t + Math.abs(t) * 2 ** -50 < bound) bound = t + Math.abs(t) * 2 ** -50;
      }
    }
    if (hits.length === 0) return null;
    // The contenders: every hit whose interval reaches below the nearest upper bound.
    let upper = Infinity;
    for (const h of hits) upper = Math.min(upper, h.t + h.err);
    const contenders = hits.filter((h) => h.t - h.err <= upper);
    for (const h of contenders) {
      if (h.exact === null) { this.exact++; h.exact = exactTriangleT(this.positions, this.indices, h.tri, o, d, tMin, tMax); }
    }
    const sure = contenders.filter((h) => h.exact !== null) as { tri: number; exact: ExactT }[];
    // (A filter HIT is a sure hit, so `sure` is never empty; the check keeps a wrong filter from hiding.)
    if (sure.length === 0) throw new Error('exact reference: the float64 filter and BigInt disagree');
    sure.sort((a, b) => compareExact(a.exact, b.exact) || a.tri - b.tri);
    const best = sure[0];
    const ties = sure.slice(1).filter((h) => compareExact(h.exact, best.exact) === 0).map((h) => h.tri);
    return { triangle: best.tri, t: exactToNumber(best.exact), ties: ties.length > 0 ? ties : null };
  }

  /** Whether any triangle is hit in [tMin, tMax], exactly. */
  occluded(ray: Ray): boolean {
    const o = ray.origin, d = ray.direction, tMin = ray.tMin ?? 0, tMax = ray.tMax ?? Infinity;
    if (this.triangleCount === 0) return false;
    const stack = [0];
    while (stack.length > 0) {
      const node = stack.pop()!;
      if (this.entry(node, o, d, tMin, tMax) === Infinity) continue;
      const left = this.nodeLeft[node];
      if (left >= 0) { stack.push(left + 1, left); continue; }
      const first = this.nodeFirst[node], end = first + this.nodeCount[node];
      for (let i = first; i < end; i++) {
        const tri = this.order[i];
        const verdict = this.filter(tri, o, d, tMin, tMax);
        if (verdict === HIT) { this.filtered++; return true; }
        if (verdict === MISS) { this.filtered++; continue; }
        this.exact++;
        if (exactTriangleT(this.positions, this.indices, tri, o, d, tMin, tMax) !== null) return true;
      }
    }
    return false;
  }
}
