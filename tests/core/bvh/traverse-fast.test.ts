/**
 * traverseFast.ts is traverseStack.ts written for speed: the two must answer
 * alike bit for bit (the nearest hit's triangle, t, u and v, the any-hit
 * answer, and the counters) on every kind of ray, and BVH.intersect must run
 * the fast walk exactly for the default tree.
 */
import { describe, expect, it } from 'vitest';
import type { Hit, QueryCounters, Ray, TriangleMesh } from '../../../src/core/types';
import { BVH, type BvhOptions } from '../../../src/core/bvh/bvh';
import { traverseStack } from '../../../src/core/bvh/traverseStack';
import { traverseStackFast } from '../../../src/core/bvh/traverseFast';
import { mulberry32 } from '../../../src/core/random';
import { mergeMeshes, randomSoup } from '../../../src/core/scenes/soup';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { cameraRays, batchRay, defaultCamera, emptyRay, randomInsideRays } from '../../../src/core/measure/rays';

/** A closed box room (12 triangles) with a copy of its floor: hits tie at equal t, and rays graze shared edges. */
function room(): TriangleMesh {
  const v = [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]];
  const faces = [[0, 1, 2], [0, 2, 3], [4, 6, 5], [4, 7, 6], [0, 4, 5], [0, 5, 1], [3, 2, 6], [3, 6, 7], [0, 3, 7], [0, 7, 4], [1, 5, 6], [1, 6, 2], [0, 1, 2]];
  return { positions: new Float64Array(v.flat()), indices: Uint32Array.from(faces.flat()) };
}

/** A grid of quads in the plane z = 0 (vertices shared), so rays hit edges and vertices exactly. */
function grid(n: number): TriangleMesh {
  const positions: number[] = [], indices: number[] = [];
  for (let y = 0; y <= n; y++) for (let x = 0; x <= n; x++) positions.push(x, y, 0);
  for (let y = 0; y < n; y++) {
    for (let x = 0; x < n; x++) {
      const a = y * (n + 1) + x;
      indices.push(a, a + 1, a + n + 2, a, a + n + 2, a + n + 1);
    }
  }
  return { positions: new Float32Array(positions), indices: Uint32Array.from(indices) };
}

/**
 * Rays of every kind: random from inside the box, a camera's, from lattice points (on box planes,
 * through grid vertices and edges) along the axes and not, with tMin < 0 and short tMax.
 */
function rays(mesh: TriangleMesh, count: number, seed: number): Ray[] {
  const bounds = meshBounds(mesh), random = mulberry32(seed);
  const out: Ray[] = [];
  const copy = (r: Ray): Ray => ({ origin: [...r.origin], direction: [...r.direction], tMin: r.tMin, tMax: r.tMax });
  const inside = randomInsideRays(bounds, count, seed), ray = emptyRay();
  for (let i = 0; i < inside.count; i++) out.push(copy(batchRay(inside, i, ray)));
  const camera = cameraRays(defaultCamera(bounds), 24, 24);
  for (let i = 0; i < camera.count; i++) out.push(copy(batchRay(camera, i, ray)));
  for (let i = 0; i < count; i++) {
    // Lattice points and axis directions: exact ties, zero direction components, origins on box planes.
    const p = () => Math.round((bounds.min[0] + random() * (bounds.max[0] - bounds.min[0])) * 2) / 2;
    const axis = Math.floor(random() * 3), sign = random() < 0.5 ? -1 : 1;
    const direction: [number, number, number] = [0, 0, 0];
    direction[axis] = sign;
    if (random() < 0.5) direction[(axis + 1) % 3] = random() - 0.5;
    const tMin = random() < 0.2 ? -2 : 0, tMax = random() < 0.2 ? random() * 2 : Infinity;
    out.push({ origin: [p(), p(), p()], direction, tMin, tMax });
    // From the same lattice with no zero component (the fast box test's own path): origins on box planes, hits on shared edges.
    const s = () => (random() < 0.5 ? -1 : 1) * (1 + Math.floor(random() * 4)) / 4;
    out.push({ origin: [p(), p(), p()], direction: [s(), s(), s()], tMax: random() < 0.2 ? random() * 2 : Infinity });
  }
  return out;
}

const counters = (): QueryCounters => ({ nodesVisited: 0, boxesTested: 0, trianglesTested: 0 });

function expectSameWalks(mesh: TriangleMesh, options: BvhOptions, seed: number): number {
  const bvh = new BVH(mesh, options);
  let hits = 0;
  for (const anyHit of [false, true]) {
    const slow = counters(), fast = counters();
    for (const ray of rays(mesh, 300, seed)) {
      const a = traverseStack(bvh, ray, anyHit, undefined, slow);
      const b: Hit = { t: -1, triangle: -2, u: -3, v: -4 };
      const got = traverseStackFast(bvh, ray, anyHit, fast, b);
      if (a === null) expect(got, JSON.stringify(ray)).toBeNull();
      else {
        hits++;
        // toEqual on numbers is Object.is: bit for bit (and -0 apart from 0).
        expect(got, JSON.stringify(ray)).toEqual(a);
        expect(traverseStackFast(bvh, ray, anyHit)).toEqual(a);
      }
    }
    expect(fast).toEqual(slow);
  }
  return hits;
}

describe('traverseStackFast answers as traverseStack, bit for bit', () => {
  it('on a knot-like soup, every builder and leaf size', () => {
    const soup = randomSoup(1500, 7, 0.2);
    for (const builder of ['median', 'binned', 'sweep', 'lbvh'] as const) {
      for (const leafSize of [1, 4, 16]) expect(expectSameWalks(soup, { builder, leafSize }, 3)).toBeGreaterThan(100);
    }
  });

  it('on a closed room with a doubled floor (ties at equal t go to the lower triangle)', () => {
    expect(expectSameWalks(room(), {}, 5)).toBeGreaterThan(100);
    expect(expectSameWalks(room(), { leafSize: 1, builder: 'median' }, 6)).toBeGreaterThan(100);
  });

  it('on a grid of shared edges and vertices, in float32 and float64 node bounds', () => {
    for (const precision of ['float32', 'float64'] as const) expect(expectSameWalks(grid(12), { precision }, 9)).toBeGreaterThan(50);
  });

  it('on float64 vertices far from the origin, with a room merged in', () => {
    const soup = randomSoup(800, 2, 0.3);
    const far = { positions: Float64Array.from(soup.positions, (x) => x * 10 + 3e4), indices: soup.indices };
    expect(expectSameWalks(far, { precision: 'float64' }, 11)).toBeGreaterThan(50);
    expect(expectSameWalks(mergeMeshes([soup, room()]), {}, 12)).toBeGreaterThan(50);
  });

  it('with precomputed triangles (options.triangles): every builder, float32 and float64, far from the origin, ties', () => {
    const soup = randomSoup(1200, 5, 0.2);
    for (const builder of ['median', 'binned', 'lbvh'] as const) expect(expectSameWalks(soup, { builder, triangles: 'precomputed' }, 21)).toBeGreaterThan(100);
    const far = { positions: Float64Array.from(soup.positions, (x) => x * 10 + 3e4), indices: soup.indices };
    expect(expectSameWalks(far, { precision: 'float64', triangles: 'precomputed' }, 22)).toBeGreaterThan(50);
    expect(expectSameWalks(room(), { triangles: 'precomputed', leafSize: 1 }, 23)).toBeGreaterThan(100);
    expect(expectSameWalks(grid(12), { triangles: 'precomputed' }, 24)).toBeGreaterThan(50);
  });

  it('on an empty mesh: no hit, no work counted', () => {
    const c = counters();
    const bvh = new BVH({ positions: new Float32Array(0), indices: new Uint32Array(0) });
    expect(traverseStackFast(bvh, { origin: [0, 0, 0], direction: [1, 0, 0] }, false, c)).toBeNull();
    expect(c).toEqual(counters());
  });

  it('checks the ray as traverseStack does (a typed error a student can read)', () => {
    const bvh = new BVH(room());
    expect(() => traverseStackFast(bvh, { origin: [0, 0, 0], direction: [0, 0, 0] })).toThrow(RangeError);
    expect(() => traverseStackFast(bvh, { origin: [0, 0], direction: [1, 0, 0] } as unknown as Ray)).toThrow(TypeError);
  });
});

describe('BVH.intersect takes the fast walk for width 2, the stack walk, and the watertight or precomputed test', () => {
  // The counters tell the walks apart only through their answers, which are equal: so the
  // source is read instead, and the answers of every option are checked against traverseStack.
  it('the default tree answers as traverseStack; stack, skip, fast and precomputed options still answer', () => {
    const soup = randomSoup(2000, 4, 0.2);
    for (const options of [{}, { traversal: 'skip' }, { triangleTest: 'fast' }, { triangles: 'precomputed' }, { width: 4 }] as BvhOptions[]) {
      const bvh = new BVH(soup, options), reference = new BVH(soup, { ...options, width: 2, traversal: 'stack', triangles: 'indexed' });
      let hits = 0;
      for (const ray of rays(soup, 100, 13)) {
        const got = bvh.intersect(ray), expected = options.width ? null : traverseStack(options.triangles ? bvh : reference, ray);
        if (got) hits++;
        if (!options.width) expect(got).toEqual(expected);
        expect(bvh.occluded(ray)).toBe(got !== null);
      }
      expect(hits).toBeGreaterThan(100);
    }
  });
});
