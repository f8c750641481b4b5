/**
 * A BVH built on demand: model only what the rays ask for. The constructor
 * computes each triangle's box and centre and the root's box, and nothing
 * else. A node is split into its two children the first time a ray enters
 * it; a node no ray reaches is never split, so a view of part of a large
 * scene builds part of the tree (Wald, Boulos, Shirley 2007 build on demand
 * the same way for animated scenes; the lecture's "a structure should model
 * only what the scene requires", taken one step further: only what the
 * rays require).
 *
 * A node's split depends only on the triangles it holds, and each node
 * partitions only its own range of the triangle order, so the tree that
 * grows ray by ray is exactly the tree that `eager: true` (or `buildAll()`)
 * makes at once: same nodes, same leaves, same answers. The tests check that.
 *
 * Node layout (structure of arrays, grown by doubling): bounds (six float64),
 * start and count (the node's range of `order`), child (the left child; the
 * right one is child + 1, the lecture's right = left + 1) and state
 * (unbuilt, inner, leaf). Splits are the binned surface area heuristic on
 * the centres (Wald 2007), with a split by count when every centre is one
 * point. Ties at equal t go to the lower triangle index, as in every structure.
 */
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh } from '../types';
import { validateMesh } from '../geometry/validate';
import { boxEntry, emptyPreparedRay, prepareRay } from '../geometry/ray';
import { emptyTriangleHit, triangleTestOf, type TriangleTest } from '../geometry/triangle';
import { boxArea } from '../geometry/mesh';
import { resolveOptions } from '../options';
import { Budget } from '../budget';
import { LAZY_BVH_SCHEMA } from './schema';

const UNBUILT = 0, INNER = 1, LEAF = 2;

/** Bytes a node: six float64 bounds, start, count and child (uint32), depth (uint32), state (uint8). */
export const LAZY_NODE_BYTES = 6 * 8 + 4 * 4 + 1;

/**
 * How far past the closest hit a box may start and still be entered (as the
 * BVH's traverseStack.ts, where the value was measured): a box holding a
 * triangle at exactly the closest t may compute its entry an ulp beyond it.
 */
const CULL_SLACK = 2 ** -32;

export interface OnDemandBvhOptions {
  leafSize?: number;
  bins?: number;
  eager?: boolean;
  triangleTest?: 'watertight' | 'fast';
  maxBytes?: number;
}

export class OnDemandBvh implements RayAccelerator {
  readonly leafSize: number;
  readonly bins: number;
  readonly triangleTest: 'watertight' | 'fast';
  private readonly positions: Float32Array | Float64Array;
  private readonly indices: Uint32Array;
  private readonly triangleCount: number;
  /** Per triangle: its box (six numbers) and its centre (three): all a split needs. */
  private readonly boxes: Float64Array;
  private readonly centres: Float64Array;
  /** The triangles, each node's own range of it partitioned in place when the node is split. */
  private readonly order: Uint32Array;
  private readonly budget: Budget;
  private readonly test: TriangleTest;

  // The nodes, structure of arrays with room for `capacity` of them.
  private capacity = 0;
  private nodeCount = 0;
  private bounds = new Float64Array(0);
  private start = new Uint32Array(0);
  private count = new Uint32Array(0);
  private child = new Uint32Array(0);
  private state = new Uint8Array(0);
  private depth = new Uint32Array(0);

  // What the build on demand has done so far.
  private leaves = 0;
  private deepest = 0;
  private splits = 0;
  private trianglesSorted = 0;
  private expandMs = 0;

  // The bins' scratch: count and box of each bin on one axis, and the sweep's right-side boxes.
  private readonly binCount: Uint32Array;
  private readonly binBox: Float64Array;
  private readonly rightBox: Float64Array;

  private stack = new Uint32Array(64);
  private tStack = new Float64Array(64);
  private readonly scratchRay = emptyPreparedRay();
  private readonly scratchHit = emptyTriangleHit();
  private readonly work: QueryCounters = { nodesVisited: 0, boxesTested: 0, trianglesTested: 0 };

  constructor(mesh: TriangleMesh, options?: OnDemandBvhOptions | Record<string, unknown> | null) {
    validateMesh(mesh);
    const o = resolveOptions('bvh-lazy', LAZY_BVH_SCHEMA, options);
    this.leafSize = o.leafSize as number;
    this.bins = o.bins as number;
    this.triangleTest = o.triangleTest as 'watertight' | 'fast';
    this.test = triangleTestOf(this.triangleTest);
    this.budget = new Budget('bvh-lazy', o.maxBytes as number, 'raise options.leafSize');
    this.positions = mesh.positions;
    this.indices = mesh.indices;
    const n = this.triangleCount = mesh.indices.length / 3;
    this.budget.take(76 * n, `the boxes, centres and order of ${n} triangles`);
    this.boxes = new Float64Array(6 * n);
    this.centres = new Float64Array(3 * n);
    this.order = new Uint32Array(n);
    const p = mesh.positions, ix = mesh.indices;
    for (let t = 0; t < n; t++) {
      const a = 3 * ix[3 * t], b = 3 * ix[3 * t + 1], c = 3 * ix[3 * t + 2];
      for (let k = 0; k < 3; k++) {
        const lo = Math.min(p[a + k], p[b + k], p[c + k]), hi = Math.max(p[a + k], p[b + k], p[c + k]);
        this.boxes[6 * t + k] = lo;
        this.boxes[6 * t + 3 + k] = hi;
        // The box's centre, not the vertices' mean: the same value whichever vertex order.
        this.centres[3 * t + k] = lo / 2 + hi / 2;
      }
      this.order[t] = t;
    }
    this.binCount = new Uint32Array(this.bins);
    this.binBox = new Float64Array(6 * this.bins);
    this.rightBox = new Float64Array(6 * this.bins);
    if (n > 0) {
      const root = this.addNodes(1);
      this.setRange(root, 0, n, 0);
    }
    if (o.eager) this.buildAll();
  }

  /** Splits every node that is still unbuilt: the full tree (the one a ray-by-ray build converges to). */
  buildAll(): void {
    // Children are appended after their parent, so one pass in index order reaches every node.
    for (let node = 0; node < this.nodeCount; node++) if (this.state[node] === UNBUILT) this.expand(node);
  }

  /** Room for `k` more nodes (doubling, counted against maxBytes); returns the first new index. */
  private addNodes(k: number): number {
    const first = this.nodeCount;
    if (first + k > this.capacity) {
      const capacity = Math.max(16, 2 * this.capacity, first + k);
      this.budget.take((capacity - this.capacity) * LAZY_NODE_BYTES, `the node arrays, grown to ${capacity} nodes`);
      const grow = <T extends Float64Array | Uint32Array | Uint8Array>(old: T, make: (n: number) => T, width: number): T => {
        const next = make(capacity * width);
        next.set(old);
        return next;
      };
      this.bounds = grow(this.bounds, (m) => new Float64Array(m), 6);
      this.start = grow(this.start, (m) => new Uint32Array(m), 1);
      this.count = grow(this.count, (m) => new Uint32Array(m), 1);
      this.child = grow(this.child, (m) => new Uint32Array(m), 1);
      this.state = grow(this.state, (m) => new Uint8Array(m), 1);
      this.depth = grow(this.depth, (m) => new Uint32Array(m), 1);
      this.capacity = capacity;
    }
    this.nodeCount += k;
    return first;
  }

  /** Makes `node` the unbuilt holder of order[start .. start + count), with the box of those triangles. */
  private setRange(node: number, start: number, count: number, depth: number): void {
    this.start[node] = start;
    this.count[node] = count;
    this.state[node] = UNBUILT;
    this.depth[node] = depth;
    if (depth > this.deepest) this.deepest = depth;
    const f = 6 * node, b = this.bounds, boxes = this.boxes, order = this.order;
    b[f] = b[f + 1] = b[f + 2] = Infinity;
    b[f + 3] = b[f + 4] = b[f + 5] = -Infinity;
    for (let i = start; i < start + count; i++) {
      const g = 6 * order[i];
      for (let k = 0; k < 3; k++) {
        if (boxes[g + k] < b[f + k]) b[f + k] = boxes[g + k];
        if (boxes[g + 3 + k] > b[f + 3 + k]) b[f + 3 + k] = boxes[g + 3 + k];
      }
    }
  }

  /** The first ray to enter `node` builds it: a leaf if it is small, else two children. */
  private expand(node: number): void {
    const began = performance.now();
    const s = this.start[node], c = this.count[node], d = this.depth[node];
    if (c <= this.leafSize) {
      this.state[node] = LEAF;
      this.leaves++;
      this.expandMs += performance.now() - began;
      return;
    }
    const mid = this.partition(s, c);
    const left = this.addNodes(2);
    this.setRange(left, s, mid - s, d + 1);
    this.setRange(left + 1, mid, s + c - mid, d + 1);
    this.child[node] = left;
    this.state[node] = INNER;
    this.splits++;
    this.trianglesSorted += c;
    this.expandMs += performance.now() - began;
  }

  /**
   * Reorders order[s .. s + c) so that the left child's triangles come first
   * and returns where the right child's begin: the binned SAH plane with the
   * lowest cost over the three axes, or the middle of the range when all
   * centres coincide (nothing else can separate them).
   */
  private partition(s: number, c: number): number {
    const order = this.order, centres = this.centres, B = this.bins;
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = s; i < s + c; i++) {
      const g = 3 * order[i];
      for (let k = 0; k < 3; k++) {
        if (centres[g + k] < lo[k]) lo[k] = centres[g + k];
        if (centres[g + k] > hi[k]) hi[k] = centres[g + k];
      }
    }
    let bestCost = Infinity, bestAxis = -1, bestBin = -1;
    for (let axis = 0; axis < 3; axis++) {
      const extent = hi[axis] - lo[axis];
      const scale = B / extent;
      if (!(extent > 0) || !Number.isFinite(scale)) continue;
      this.fillBins(s, c, axis, lo[axis], scale);
      // Sweep from the right: the box and count right of each plane.
      const rb = this.rightBox, bb = this.binBox, counts = this.binCount;
      const acc = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
      for (let b = B - 1; b > 0; b--) {
        for (let k = 0; k < 3; k++) {
          acc[k] = Math.min(acc[k], bb[6 * b + k]);
          acc[3 + k] = Math.max(acc[3 + k], bb[6 * b + 3 + k]);
        }
        for (let k = 0; k < 6; k++) rb[6 * b + k] = acc[k];
      }
      // Then from the left: cost of the plane after bin b = area x count on each side.
      const left = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
      let leftCount = 0;
      for (let b = 0; b < B - 1; b++) {
        leftCount += counts[b];
        for (let k = 0; k < 3; k++) {
          left[k] = Math.min(left[k], bb[6 * b + k]);
          left[3 + k] = Math.max(left[3 + k], bb[6 * b + 3 + k]);
        }
        const rightCount = c - leftCount;
        if (leftCount === 0 || rightCount === 0) continue;
        const f = 6 * (b + 1);
        const cost = leftCount * boxArea(left[0], left[1], left[2], left[3], left[4], left[5])
          + rightCount * boxArea(rb[f], rb[f + 1], rb[f + 2], rb[f + 3], rb[f + 4], rb[f + 5]);
        // Strictly lower only: the first axis and the first plane win ties, so every run splits alike.
        if (cost < bestCost) { bestCost = cost; bestAxis = axis; bestBin = b; }
      }
    }
    if (bestAxis < 0) return s + (c >> 1); // all centres at one point: split by count
    // Partition in place: bins 0..bestBin to the left.
    const scale = B / (hi[bestAxis] - lo[bestAxis]);
    let i = s, j = s + c - 1;
    while (i <= j) {
      if (this.binOf(centres[3 * order[i] + bestAxis], lo[bestAxis], scale) <= bestBin) i++;
      else { const tmp = order[i]; order[i] = order[j]; order[j] = tmp; j--; }
    }
    return i;
  }

  private binOf(x: number, lo: number, scale: number): number {
    const b = Math.floor((x - lo) * scale);
    return b >= this.bins ? this.bins - 1 : b >= 0 ? b : 0;
  }

  private fillBins(s: number, c: number, axis: number, lo: number, scale: number): void {
    const counts = this.binCount, bb = this.binBox, order = this.order, boxes = this.boxes, centres = this.centres;
    counts.fill(0);
    for (let b = 0; b < this.bins; b++) {
      bb[6 * b] = bb[6 * b + 1] = bb[6 * b + 2] = Infinity;
      bb[6 * b + 3] = bb[6 * b + 4] = bb[6 * b + 5] = -Infinity;
    }
    for (let i = s; i < s + c; i++) {
      const t = order[i];
      const b = this.binOf(centres[3 * t + axis], lo, scale);
      counts[b]++;
      const f = 6 * b, g = 6 * t;
      for (let k = 0; k < 3; k++) {
        if (boxes[g + k] < bb[f + k]) bb[f + k] = boxes[g + k];
        if (boxes[g + 3 + k] > bb[f + 3 + k]) bb[f + 3 + k] = boxes[g + 3 + k];
      }
    }
  }

  intersect(ray: Ray, out?: Hit): Hit | null {
    return this.walk(ray, false, out);
  }

  occluded(ray: Ray): boolean {
    return this.walk(ray, true) !== null;
  }

  /** The ordered stack traversal (as the BVH's traverseStack.ts), building each node the first time it is entered. */
  private walk(ray: Ray, anyHit: boolean, out?: Hit): Hit | null {
    const r = prepareRay(ray, this.scratchRay);
    const hit = this.scratchHit, test = this.test, positions = this.positions, indices = this.indices, order = this.order;
    const ox = r.ox, oy = r.oy, oz = r.oz, ix = r.invDx, iy = r.invDy, iz = r.invDz, nx = r.nearX, ny = r.nearY, nz = r.nearZ;
    const tMin = r.tMin;
    let tClosest = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
    let tCull = tClosest >= 0 ? tClosest * (1 + CULL_SLACK) : tClosest * (1 - CULL_SLACK);
    // Re-read after every split: growing the node arrays replaces them.
    let b = this.bounds;
    let boxes = 1, entered = 0, tested = 0, sp = 0;
    let node = this.nodeCount > 0 && boxEntry(b, 0, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull) !== Infinity ? 0 : -1;
    if (this.nodeCount === 0) boxes = 0;
    while (node >= 0) {
      entered++;
      if (this.state[node] === UNBUILT) { this.expand(node); b = this.bounds; }
      if (this.state[node] === INNER) {
        const left = this.child[node], right = left + 1;
        const tLeft = boxEntry(b, 6 * left, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull);
        const tRight = boxEntry(b, 6 * right, ox, oy, oz, ix, iy, iz, nx, ny, nz, tMin, tCull);
        boxes += 2;
        if (tLeft !== Infinity && tRight !== Infinity) {
          // Nearer child next, the farther one kept with its entry t (equal entries: left first).
          const leftFirst = tLeft <= tRight;
          if (sp === this.stack.length) this.growStack();
          this.stack[sp] = leftFirst ? right : left;
          this.tStack[sp++] = leftFirst ? tRight : tLeft;
          node = leftFirst ? left : right;
          continue;
        }
        if (tLeft !== Infinity) { node = left; continue; }
        if (tRight !== Infinity) { node = right; continue; }
      } else {
        const first = this.start[node], end = first + this.count[node];
        for (let i = first; i < end; i++) {
          const tri = order[i];
          tested++;
          // Hits are searched up to tClosest inclusive; at an equal t the lower index wins.
          if (test(r, positions, indices, tri, tMin, tClosest, hit) && (bestTri < 0 || hit.t < tClosest || tri < bestTri)) {
            tClosest = hit.t; bestTri = tri; bestU = hit.u; bestV = hit.v;
            tCull = tClosest >= 0 ? tClosest * (1 + CULL_SLACK) : tClosest * (1 - CULL_SLACK);
            if (anyHit) break;
          }
        }
        if (anyHit && bestTri >= 0) break;
      }
      // The next pending node that starts no later than the closest hit.
      node = -1;
      while (sp > 0) {
        sp--;
        if (this.tStack[sp] <= tCull) { node = this.stack[sp]; break; }
      }
    }
    this.work.nodesVisited += entered; this.work.boxesTested += boxes; this.work.trianglesTested += tested;
    if (bestTri < 0) return null;
    const result = out ?? { t: 0, triangle: 0, u: 0, v: 0 };
    result.t = tClosest; result.triangle = bestTri; result.u = bestU; result.v = bestV;
    return result;
  }

  private growStack(): void {
    const stack = new Uint32Array(2 * this.stack.length), tStack = new Float64Array(2 * this.tStack.length);
    stack.set(this.stack); tStack.set(this.tStack);
    this.stack = stack; this.tStack = tStack;
  }

  /**
   * bytes: the per-triangle arrays and the node arrays as allocated; nodes,
   * leaves and maxDepth: of the tree built so far. splits, trianglesSorted
   * and expandMs say how much building the rays have caused.
   */
  stats(): StructureStats {
    return {
      bytes: 76 * this.triangleCount + this.capacity * LAZY_NODE_BYTES,
      nodes: this.nodeCount, leaves: this.leaves, maxDepth: this.deepest,
      triangles: this.triangleCount, splits: this.splits, unbuilt: this.nodeCount - this.splits - this.leaves,
      trianglesSorted: this.trianglesSorted, expandMs: this.expandMs,
    };
  }

  counters(): QueryCounters {
    return { ...this.work };
  }

  resetCounters(): void {
    this.work.nodesVisited = 0; this.work.boxesTested = 0; this.work.trianglesTested = 0;
  }
}
