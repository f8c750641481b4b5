/**
 * Unit tests of the BVH: the node layout and skip links of a tree small enough
 * to work out by hand, the exact event sequences of both traversals, of
 * culling and of the builds, and every step's `// @step` marker.
 */
import { describe, expect, it } from 'vitest';
import { record } from '../../../src/core/trace';
import { fileStepMarkers } from '../../helpers/steps';
import type { Ray, TriangleMesh } from '../../../src/core/types';
import { BVH } from '../../../src/core/bvh/bvh';
import { BVH_BUILD_STEPS, bvhBuildSource, meshBoxes, type BvhBuildEvent, type BvhBuilder } from '../../../src/core/bvh/build';
import { BVH_MEDIAN_STEPS, bvhMedianSource } from '../../../src/core/bvh/buildMedian';
import { BIN_SAMPLE, BVH_BINNED_STEPS, POOR_SPLIT, bvhBinnedSource } from '../../../src/core/bvh/buildBinned';
import { BVH_SWEEP_STEPS, bvhSweepSource } from '../../../src/core/bvh/buildSweep';
import { BVH_LBVH_STEPS, bvhLbvhSource } from '../../../src/core/bvh/buildLbvh';
import { BVH_STACK_STEPS, bvhStackSource, traverseStack, type BvhStackEvent } from '../../../src/core/bvh/traverseStack';
import { BVH_SKIP_STEPS, bvhSkipSource, traverseSkip, type BvhSkipEvent } from '../../../src/core/bvh/traverseSkip';
import { SPHERE_STEPS, sphereTreeSource, buildSphereTree, traverseSphereTree, sphereTreeTightness, type SphereEvent } from '../../../src/core/bvh/sphereTree';
import { FRUSTUM_STEPS, frustumSource, cullFrustum, frustumFromCamera, type FrustumEvent } from '../../../src/core/bvh/frustum';
import { buildBvh2D, nodeBox2, nodeCircle2 } from '../../../src/core/bvh/bvh2d';
import {
  BYTES_PER_NODE_F32, BYTES_PER_NODE_F64, isLeaf, leafTriangles, rightChild, roundDownF32, roundUpF32, skipLinkOf, splitAxis,
  type BvhNodes,
} from '../../../src/core/bvh/layout';
import { accelerators } from '../../../src/core/accelerators';
import { randomBoxes2 } from '../../../src/core/scenes/scenes2d';
import { randomSoup } from '../../../src/core/scenes/soup';

/** Four triangles facing the x axis at x = 0, 2, 4, 6 (triangle i at x = 2i). */
function row(): TriangleMesh {
  const positions: number[] = [];
  for (let i = 0; i < 4; i++) positions.push(2 * i, 0, 0, 2 * i, 1, 0, 2 * i, 0, 1);
  return { positions: new Float64Array(positions), indices: Uint32Array.from({ length: 12 }, (_, i) => i) };
}

const along = (x: number, dx: number): Ray => ({ origin: [x, 0.25, 0.25], direction: [dx, 0, 0] });

describe('node layout (median split, one triangle a leaf)', () => {
  const bvh = new BVH(row(), { builder: 'median', leafSize: 1 });
  const n = bvh.nodes;

  it('writes 7 nodes depth-first: the left child is the next node', () => {
    expect(n.nodeCount).toBe(7);
    expect(n.buffer.byteLength).toBe(7 * BYTES_PER_NODE_F32);
    const leaves = [0, 1, 2, 3, 4, 5, 6].filter((i) => isLeaf(n, i));
    expect(leaves).toEqual([2, 3, 5, 6]);
    expect(rightChild(n, 0)).toBe(4);
    expect(rightChild(n, 1)).toBe(3);
    expect(rightChild(n, 4)).toBe(6);
    expect(splitAxis(n, 0)).toBe(0);
    expect(leaves.map((i) => leafTriangles(n, i))).toEqual([[0], [1], [2], [3]]);
  });

  it('links every node to the first node after its subtree ("to the right"), the end being nodeCount', () => {
    expect([0, 1, 2, 3, 4, 5, 6].map((i) => skipLinkOf(n, i))).toEqual([7, 4, 3, 4, 7, 6, 7]);
  });

  it('float64 nodes are 56 bytes, with the same tree', () => {
    const f64 = new BVH(row(), { builder: 'median', leafSize: 1, precision: 'float64' });
    expect(f64.nodes.buffer.byteLength).toBe(7 * BYTES_PER_NODE_F64);
    expect([0, 1, 2, 3, 4, 5, 6].map((i) => skipLinkOf(f64.nodes, i))).toEqual([7, 4, 3, 4, 7, 6, 7]);
  });

  it('reports stats: bytes of its arrays, nodes, leaves, depth and SAH cost', () => {
    const s = bvh.stats();
    expect(s).toMatchObject({ nodes: 7, leaves: 4, maxDepth: 2, triangles: 4 });
    expect(s.bytes).toBe(7 * 32 + 4 * 4 + 12 * 4 + bvh.stack.byteLength);
    expect(s.sahCost).toBeGreaterThan(0);
  });

  it('rounds float32 bounds outward', () => {
    for (const x of [0.1, -0.1, 1 / 3, 1e-40, -1e-40, 123456.789]) {
      expect(roundDownF32(x)).toBeLessThanOrEqual(x);
      expect(roundUpF32(x)).toBeGreaterThanOrEqual(x);
      expect(Math.fround(roundDownF32(x))).toBe(roundDownF32(x));
      expect(Math.fround(roundUpF32(x))).toBe(roundUpF32(x));
    }
  });
});

describe('stack traversal: nearer child first, far children culled on pop', () => {
  const bvh = new BVH(row(), { builder: 'median', leafSize: 1 });

  it('along +x: hits triangle 0, pushes 4 then 3, drops both', () => {
    const { result, events } = record<BvhStackEvent, unknown>((trace) => traverseStack(bvh, along(-1, 1), false, trace));
    expect(result).toMatchObject({ t: 1, triangle: 0 });
    expect(events.map((e) => e.step)).toEqual(['root', 'visit', 'push', 'visit', 'push', 'leaf-test', 'hit', 'pop', 'pop', 'done']);
    expect(events[1]).toEqual({ step: 'visit', node: 0, left: 1, right: 4, tLeft: 1, tRight: 5, stack: [] });
    expect(events[2]).toMatchObject({ step: 'push', node: 1, far: 4, stack: [4] });
    expect(events[4]).toMatchObject({ step: 'push', node: 2, far: 3, stack: [4, 3] });
    expect(events[7]).toMatchObject({ step: 'pop', node: 3, tEntry: 3, culled: true, stack: [4] });
    expect(events[8]).toMatchObject({ step: 'pop', node: 4, tEntry: 5, culled: true, stack: [] });
  });

  it('along -x: the right subtree is nearer and is visited first', () => {
    const { result, events } = record<BvhStackEvent, unknown>((trace) => traverseStack(bvh, along(7, -1), false, trace));
    expect(result).toMatchObject({ t: 1, triangle: 3 });
    const pushes = events.filter((e) => e.step === 'push');
    expect(pushes).toMatchObject([{ node: 4, far: 1 }, { node: 6, far: 5 }]);
  });

  it('a ray that misses the root box stops at once', () => {
    const { result, events } = record<BvhStackEvent, unknown>((trace) => traverseStack(bvh, { origin: [-1, 5, 5], direction: [1, 0, 0] }, false, trace));
    expect(result).toBeNull();
    expect(events.map((e) => e.step)).toEqual(['root', 'done']);
  });

  it('any hit stops at the first triangle hit', () => {
    const { result, events } = record<BvhStackEvent, unknown>((trace) => traverseStack(bvh, along(-1, 1), true, trace));
    expect(result).not.toBeNull();
    expect(events.at(-2)?.step).toBe('hit');
    expect(bvh.occluded(along(-1, 1))).toBe(true);
    expect(bvh.occluded({ origin: [-1, 0.25, 0.25], direction: [1, 0, 0], tMax: 0.5 })).toBe(false);
  });
});

describe('skip-link traversal: strictly left to right, misses follow the skip link', () => {
  const bvh = new BVH(row(), { builder: 'median', leafSize: 1, traversal: 'skip' });

  it('along +x visits 0, 1, 2 (hit), then misses 3 and 4 by their boxes and ends', () => {
    const { result, events } = record<BvhSkipEvent, unknown>((trace) => traverseSkip(bvh, along(-1, 1), false, trace));
    expect(result).toMatchObject({ t: 1, triangle: 0 });
    expect(events.map((e) => [e.step, 'node' in e ? e.node : -1])).toEqual([
      ['box-hit', 0], ['box-hit', 1], ['box-hit', 2], ['leaf-test', 2], ['hit', 2], ['box-miss', 3], ['box-miss', 4], ['done', -1],
    ]);
    expect(events[0]).toMatchObject({ next: 1, leaf: false });
    expect(events[2]).toMatchObject({ next: 3, leaf: true });
    expect(events[5]).toMatchObject({ next: 4 });
    expect(events[6]).toMatchObject({ next: 7 });
  });

  it('along -x must walk the whole row left to right: no ordering without a stack', () => {
    const { result, events } = record<BvhSkipEvent, unknown>((trace) => traverseSkip(bvh, along(7, -1), false, trace));
    expect(result).toMatchObject({ t: 1, triangle: 3 });
    expect(events.filter((e) => e.step === 'leaf-test').map((e) => (e as { triangle: number }).triangle)).toEqual([0, 1, 2, 3]);
  });
});

describe('sphere tree on the same partition', () => {
  const mesh = randomSoup(300, 4, 0.2);
  const bvh = new BVH(mesh, { builder: 'binned' });
  const tree = buildSphereTree(bvh);

  it('every node sphere holds every vertex of its subtree', () => {
    const { nodes, spheres } = tree;
    for (let node = 0; node < nodes.nodeCount; node++) {
      const end = skipLinkOf(nodes, node);
      for (let leaf = node; leaf < end; leaf++) {
        if (!isLeaf(nodes, leaf)) continue;
        for (const tri of leafTriangles(nodes, leaf)) {
          for (let k = 0; k < 3; k++) {
            const v = 3 * mesh.indices[3 * tri + k];
            const d = Math.hypot(mesh.positions[v] - spheres[4 * node], mesh.positions[v + 1] - spheres[4 * node + 1], mesh.positions[v + 2] - spheres[4 * node + 2]);
            expect(d).toBeLessThanOrEqual(spheres[4 * node + 3]);
          }
        }
      }
    }
  });

  it('finds the same hits as the box tree, and reports its tightness', () => {
    const ray: Ray = { origin: [-2, 0.1, 0.05], direction: [1, 0.02, 0.01] };
    const { result, events } = record<SphereEvent, unknown>((trace) => traverseSphereTree(tree, bvh, ray, false, trace));
    expect(result).toEqual(bvh.intersect(ray));
    expect(events[0].step).toBe('root');
    const t = sphereTreeTightness(tree);
    expect(t.sphereVolume).toBeGreaterThan(0);
    expect(t.boxArea).toBeGreaterThan(0);
  });
});

describe('frustum culling', () => {
  const bvh = new BVH(row(), { builder: 'median', leafSize: 1 });

  it('builds six unit planes; the eye looks down +x', () => {
    const planes = frustumFromCamera({ position: [-5, 0.25, 0.25], target: [0, 0.25, 0.25], up: [0, 1, 0], fov: 60, aspect: 1, near: 1, far: 100 });
    expect(planes).toHaveLength(6);
    for (const p of planes) expect(Math.hypot(p[0], p[1], p[2])).toBeCloseTo(1, 12);
    // The near plane faces +x and sits at x = -4; the far plane at x = 95.
    expect(planes[4][0]).toBeCloseTo(1, 12);
    expect(-planes[4][3] / planes[4][0]).toBeCloseTo(-4, 12);
    expect(planes[5][3] / -planes[5][0]).toBeCloseTo(95, 12);
  });

  it('accepts the whole row at the root when it is inside, and culls the root when the camera looks away', () => {
    const inside = frustumFromCamera({ position: [-5, 0.25, 0.25], target: [0, 0.25, 0.25], up: [0, 1, 0], fov: 90, aspect: 1, near: 1, far: 100 });
    const { result, events } = record<FrustumEvent, ReturnType<typeof cullFrustum>>((trace) => cullFrustum(bvh, inside, trace));
    expect(Array.from(result.triangles)).toEqual([0, 1, 2, 3]);
    expect(events.map((e) => e.step)).toEqual(['inside', 'done']);
    const away = frustumFromCamera({ position: [-5, 0.25, 0.25], target: [-10, 0.25, 0.25], up: [0, 1, 0], fov: 60, aspect: 1, near: 1, far: 100 });
    const culled = cullFrustum(bvh, away);
    expect(culled).toMatchObject({ nodesTested: 1, nodesCulled: 1 });
    expect(culled.triangles.length).toBe(0);
  });

  it('a far plane between x = 2 and x = 4 keeps triangles 0 and 1 and culls the right subtree', () => {
    const planes = frustumFromCamera({ position: [-5, 0.25, 0.25], target: [0, 0.25, 0.25], up: [0, 1, 0], fov: 90, aspect: 1, near: 1, far: 8 });
    const { result, events } = record<FrustumEvent, ReturnType<typeof cullFrustum>>((trace) => cullFrustum(bvh, planes, trace));
    expect(Array.from(result.triangles)).toEqual([0, 1]);
    expect(events.map((e) => [e.step, 'node' in e ? e.node : -1])).toEqual([['intersecting', 0], ['inside', 1], ['outside', 4], ['done', -1]]);
  });
});

describe('builds', () => {
  it('median build events name each split with its bounds, axis and position, and each leaf', () => {
    const { events } = record<BvhBuildEvent, BVH>((trace) => new BVH(row(), { builder: 'median', leafSize: 1 }, trace));
    const splits = events.filter((e) => e.step === 'split');
    expect(splits.map((e) => (e as { node: number }).node)).toEqual([0, 1, 4]);
    expect(splits[0]).toMatchObject({ axis: 0, position: 4, leftCount: 2, count: 4, bounds: [0, 0, 0, 6, 1, 1] });
    expect(events.filter((e) => e.step === 'leaf')).toMatchObject([
      { node: 2, first: 0, count: 1 }, { node: 3, first: 1, count: 1 }, { node: 5, first: 2, count: 1 }, { node: 6, first: 3, count: 1 },
    ]);
  });

  it('binned SAH reports the cost of the plane after each bin on each axis', () => {
    const { events } = record<BvhBuildEvent, BVH>((trace) => new BVH(row(), { builder: 'binned', bins: 8, binAxes: 'all', leafSize: 1 }, trace));
    const costs = events.filter((e) => e.step === 'bin-costs');
    // The root: 4 triangles, so 4 bins; only x separates the centroids.
    expect(costs[0]).toMatchObject({ node: 0, axis: 0, bins: 4 });
    expect((costs[0] as { costs: number[] }).costs).toHaveLength(3);
    const best = events.find((e) => e.step === 'bin-best');
    expect(best).toMatchObject({ node: 0, axis: 0 });
  });

  it("binAxes 'adaptive' bins the other axes only where the longest axis's best plane is poor", () => {
    // Eight triangles in two rows (y = 0 and y = 3), centres 1.5 apart along x; each spans `half` either side of its centre.
    const rows = (half: number): TriangleMesh => {
      const positions: number[] = [];
      for (let i = 0; i < 8; i++) {
        const c = 1.5 * i, y = 3 * (i % 2);
        positions.push(c - half, y, 0, c + half, y, 0, c, y, 1);
      }
      return { positions: new Float64Array(positions), indices: Uint32Array.from({ length: 24 }, (_, i) => i) };
    };
    const rootAxes = (mesh: TriangleMesh, binAxes: 'longest' | 'adaptive') => {
      const { events } = record<BvhBuildEvent, BVH>((trace) => new BVH(mesh, { builder: 'binned', binAxes, leafSize: 1 }, trace));
      const root = events.filter((e) => 'node' in e && e.node === 0);
      return {
        binned: root.filter((e) => e.step === 'bin-costs').map((e) => (e as { axis: number }).axis),
        best: (root.find((e) => e.step === 'bin-best') as { axis: number; cost: number; leafCost: number }),
      };
    };
    // Short triangles: splitting x (the longest centroid extent) halves the box, a good plane: x only.
    const short = rootAxes(rows(0.2), 'adaptive');
    expect(short.binned).toEqual([0]);
    expect(short.best.cost - 1).toBeLessThan(POOR_SPLIT * short.best.leafCost);
    // Triangles 40 long: both halves along x are nearly the whole box, a poor plane; y (z is flat) is binned as
    // well and wins: the rows apart.
    const long = rootAxes(rows(20), 'adaptive');
    expect(long.binned).toEqual([0, 1]);
    expect(long.best.axis).toBe(1);
    // 'longest' never looks at y.
    expect(rootAxes(rows(20), 'longest')).toMatchObject({ binned: [0], best: { axis: 0 } });
  });

  it("binAxes 'longest' is the default: one bin-costs event a node, on the longest axis of its centroid bounds", () => {
    const mesh = randomSoup(300, 9, 0.2);
    const { events, result } = record<BvhBuildEvent, BVH>((trace) => new BVH(mesh, {}, trace));
    expect(result.options.binAxes).toBe('longest');
    const perNode = new Map<number, number>();
    for (const e of events) if (e.step === 'bin-costs') perNode.set(e.node, (perNode.get(e.node) ?? 0) + 1);
    expect(perNode.size).toBeGreaterThan(20);
    expect([...perNode.values()].every((k) => k === 1)).toBe(true);
  });

  it('every node box is the exact union of its triangles\' boxes, whether the children were measured from the bins or by a pass', () => {
    // Over BIN_SAMPLE triangles, so the top nodes bin a sample (their children are measured by a pass)
    // and the nodes below bin every triangle (one-axis modes: their children are unions of bins).
    const mesh = randomSoup(3 * BIN_SAMPLE, 4, 0.1);
    for (const precision of ['float32', 'float64'] as const) {
      const boxes = meshBoxes(mesh, precision);
      for (const binAxes of ['longest', 'adaptive', 'all'] as const) {
        const nodes = new BVH(mesh, { builder: 'binned', binAxes, precision }).nodes;
        expect(unionMismatches(nodes, boxes), `${binAxes} ${precision}`).toBe(0);
      }
    }
  });

  it('LBVH sorts by Morton code and splits at the highest differing bit', () => {
    const { events } = record<BvhBuildEvent, BVH>((trace) => new BVH(row(), { builder: 'lbvh', leafSize: 1 }, trace));
    const morton = events.find((e) => e.step === 'morton') as { codes: number[] };
    expect([...morton.codes].sort((a, b) => a - b)).toEqual(morton.codes);
    const first = events.find((e) => e.step === 'radix-split');
    expect(first).toMatchObject({ node: 0, axis: 0, mid: 2 });
  });

  it('every builder is registered through accelerators.bvh and answers like the default', () => {
    const mesh = randomSoup(200, 2, 0.3);
    const ray: Ray = { origin: [-2, 0, 0], direction: [1, 0.01, 0.02] };
    const reference = accelerators.bvh(mesh).intersect(ray);
    for (const builder of ['median', 'binned', 'sweep', 'lbvh'] as BvhBuilder[]) {
      expect(accelerators.bvh(mesh, { builder }).intersect(ray)).toEqual(reference);
    }
  });
});

/**
 * How many nodes' stored bounds differ from the union of their triangles' boxes
 * (`boxes` as the build saw them: meshBoxes in the tree's precision), children
 * before parents (pre-order backwards).
 */
function unionMismatches(nodes: BvhNodes, boxes: ArrayLike<number>): number {
  const union = new Float64Array(6 * nodes.nodeCount);
  let bad = 0;
  for (let n = nodes.nodeCount - 1; n >= 0; n--) {
    const u = union.subarray(6 * n, 6 * n + 6);
    u.fill(Infinity, 0, 3); u.fill(-Infinity, 3, 6);
    const grow = (b: ArrayLike<number>, o: number) => {
      for (let k = 0; k < 3; k++) { u[k] = Math.min(u[k], b[o + k]); u[k + 3] = Math.max(u[k + 3], b[o + k + 3]); }
    };
    if (isLeaf(nodes, n)) for (const t of leafTriangles(nodes, n)) grow(boxes, 6 * t);
    else { grow(union, 6 * (n + 1)); grow(union, 6 * rightChild(nodes, n)); }
    const f = n * nodes.floatStride;
    for (let k = 0; k < 6; k++) if (nodes.bounds[f + k] !== u[k]) { bad++; break; }
  }
  return bad;
}

describe('2D entry', () => {
  it('builds nested boxes in z = 0 with a circle a node that holds its items', () => {
    const boxes = randomBoxes2(30, 3);
    const tree = buildBvh2D(boxes, { builder: 'binned', leafSize: 2 });
    expect(tree.kind).toBe('boxes');
    const root = nodeBox2(tree, 0);
    for (const b of boxes) {
      expect(b.min[0]).toBeGreaterThanOrEqual(root.min[0]);
      expect(b.max[1]).toBeLessThanOrEqual(root.max[1]);
    }
    const c = nodeCircle2(tree, 0);
    for (const b of boxes) {
      for (const [x, y] of [[b.min[0], b.min[1]], [b.max[0], b.max[1]], [b.min[0], b.max[1]], [b.max[0], b.min[1]]]) {
        expect(Math.hypot(x - c.centre[0], y - c.centre[1])).toBeLessThanOrEqual(c.radius * (1 + 1e-12));
      }
    }
    expect(tree.nodes.bounds[2]).toBe(0);
    expect(tree.nodes.bounds[5]).toBe(0);
  });

  it('builds over circles', () => {
    const circles = [{ centre: [0, 0] as [number, number], radius: 1 }, { centre: [5, 0] as [number, number], radius: 0.5 }, { centre: [2, 3] as [number, number], radius: 0.25 }];
    const tree = buildBvh2D(circles, { leafSize: 1 });
    expect(tree.kind).toBe('circles');
    expect(nodeBox2(tree, 0)).toEqual({ min: [-1, -1], max: [5.5, 3.25] });
    const c = nodeCircle2(tree, 0);
    for (const k of circles) expect(Math.hypot(k.centre[0] - c.centre[0], k.centre[1] - c.centre[1]) + k.radius).toBeLessThanOrEqual(c.radius);
  });
});

describe('@step markers: each step of each traced algorithm appears exactly once in its source', () => {
  const files: [string, readonly string[]][] = [
    [bvhBuildSource, BVH_BUILD_STEPS], [bvhMedianSource, BVH_MEDIAN_STEPS], [bvhBinnedSource, BVH_BINNED_STEPS],
    [bvhSweepSource, BVH_SWEEP_STEPS], [bvhLbvhSource, BVH_LBVH_STEPS], [bvhStackSource, BVH_STACK_STEPS],
    [bvhSkipSource, BVH_SKIP_STEPS], [sphereTreeSource, SPHERE_STEPS], [frustumSource, FRUSTUM_STEPS],
  ];
  for (const [file, steps] of files) {
    it(file, () => {
      const marked = fileStepMarkers(file);
      expect([...marked].sort()).toEqual([...steps].sort());
    });
  }

  it('recorded runs emit only listed steps, and use them all', () => {
    const mesh = randomSoup(200, 9, 0.3);
    const seen = new Map<readonly string[], Set<string>>();
    const note = (steps: readonly string[]) => (e: { step: string }) => {
      if (!seen.has(steps)) seen.set(steps, new Set());
      seen.get(steps)!.add(e.step);
    };
    const buildSteps = [...BVH_BUILD_STEPS, ...BVH_MEDIAN_STEPS, ...BVH_BINNED_STEPS, ...BVH_SWEEP_STEPS, ...BVH_LBVH_STEPS];
    const builds = (['median', 'binned', 'sweep', 'lbvh'] as BvhBuilder[]).map((builder) => new BVH(mesh, { builder }, note(buildSteps)));
    // Identical triangles force a count split.
    new BVH({ positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array(30).map((_, i) => i % 3) }, { leafSize: 2 }, note(buildSteps));
    const tree = buildSphereTree(builds[1]);
    for (let i = 0; i < 40; i++) {
      const ray: Ray = { origin: [-3, (i % 7) / 7 - 0.5, (i % 5) / 5 - 0.5], direction: [1, 0.01 * i, -0.02], tMax: i % 3 === 0 ? 1 : Infinity };
      traverseStack(builds[1], ray, i % 2 === 0, note(BVH_STACK_STEPS));
      traverseSkip(builds[1], ray, i % 2 === 0, note(BVH_SKIP_STEPS));
      traverseSphereTree(tree, builds[1], ray, i % 2 === 0, note(SPHERE_STEPS));
    }
    traverseStack(builds[1], { origin: [9, 9, 9], direction: [1, 0, 0] }, false, note(BVH_STACK_STEPS));
    const planes = frustumFromCamera({ position: [-3, 0, 0], target: [0, 0, 0], up: [0, 1, 0], fov: 40, aspect: 1.5, near: 0.5, far: 3.5 });
    cullFrustum(builds[1], planes, note(FRUSTUM_STEPS));
    for (const [steps, names] of seen) {
      for (const name of names) expect(steps).toContain(name);
    }
    expect([...seen.get(buildSteps)!].sort()).toEqual([...buildSteps].sort());
    expect([...seen.get(BVH_STACK_STEPS)!].sort()).toEqual([...BVH_STACK_STEPS].sort());
    expect([...seen.get(BVH_SKIP_STEPS)!].sort()).toEqual([...BVH_SKIP_STEPS].sort());
    expect([...seen.get(SPHERE_STEPS)!].sort()).toEqual([...SPHERE_STEPS].sort());
    expect([...seen.get(FRUSTUM_STEPS)!].sort()).toEqual([...FRUSTUM_STEPS].sort());
  });
});
