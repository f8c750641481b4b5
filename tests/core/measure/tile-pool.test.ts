/**
 * The frame tracer across workers (src/views/kit/tile-pool.ts driving Node
 * worker threads that run the page's own tile handler): the image from 1, 2
 * or 3 workers equals the single-thread image bit for bit, with the mesh and
 * the tree in shared memory and with copies, for the first hits and for the
 * lab's three pictures; the shared tree answers as the BVH that was packed.
 * (The threads are tests/bench/tile-threads.ts, which the bench's frame test uses too.)
 */
import { afterAll, describe, expect, it } from 'vitest';
import { TilePool } from '../../../src/views/kit/tile-pool';
import { traceHits, traceTile } from '../../../src/core/measure/frame';
import { packBvh, sharedMemory, SharedBvh, packableBvh, shareMesh, privateMemory } from '../../../src/core/measure/shared';
import { ExactReference } from '../../../src/core/measure/reference';
import { buildConfig, type LabConfig } from '../../../src/core/measure/configs';
import { defaultCamera, defaultLight, randomInsideRays, batchRay, emptyRay } from '../../../src/core/measure/rays';
import { closedSphere } from '../../../src/core/measure/scenes';
import { randomSoup } from '../../../src/core/scenes/soup';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { BVH } from '../../../src/core/bvh';
import { nodeTilePort } from '../../bench/tile-threads';

const mesh = randomSoup(3000, 5);
const bounds = meshBounds(mesh);
const camera = defaultCamera(bounds);
const W = 40, H = 30;
const bvh: LabConfig = { structure: 'bvh', options: {} };

/** The single-thread image: one call over all rows, on the main thread, with the BVH itself. */
function singleThread(config: LabConfig) {
  const triangle = new Int32Array(W * H), t = new Float64Array(W * H);
  const hits = traceHits(buildConfig(mesh, config), camera, W, H, 0, H, triangle, t);
  return { triangle, t, hits };
}

const bytes = (a: ArrayBufferView) => Buffer.from(a.buffer, a.byteOffset, a.byteLength);

describe('SharedBvh', () => {
  it('answers every ray exactly as the BVH it was packed from (nearest hit, t, u, v, occlusion and the work)', () => {
    const shared = shareMesh(mesh, sharedMemory);
    const original = new BVH(shared);
    expect(packableBvh(original)).toBe(original);
    expect(packableBvh(buildConfig(shared, { structure: 'bvh', options: {} }))).toBeInstanceOf(BVH);
    expect(packableBvh(buildConfig(shared, { structure: 'kdtree', options: {} }))).toBeNull();
    // An option SharedBvh does not repeat (the 4-wide walk, precomputed triangles): each worker builds its own.
    expect(packableBvh(new BVH(shared, { width: 4 }))).toBeNull();
    expect(packableBvh(new BVH(shared, { triangles: 'precomputed' }))).toBeNull();
    const copy = new SharedBvh(packBvh(original, sharedMemory), shared);
    const rays = randomInsideRays(bounds, 2000, 3);
    const ray = emptyRay();
    for (let i = 0; i < rays.count; i++) {
      batchRay(rays, i, ray);
      expect(copy.intersect(ray)).toEqual(original.intersect(ray));
      expect(copy.occluded(ray)).toBe(original.occluded(ray));
    }
    expect(copy.counters()).toEqual(original.counters());
    expect(copy.stats().bytes).toBe(original.stats().bytes);
  });

  it('refuses leaf arrays that do not match, with a RangeError', () => {
    const data = packBvh(new BVH(mesh), privateMemory);
    expect(() => new SharedBvh({ ...data, leafIndices: data.leafIndices.subarray(3) }, mesh)).toThrow(RangeError);
  });
});

describe('the tile pool', () => {
  const reference = singleThread(bvh);
  // Two pools for the whole file (a thread takes seconds to start): shared memory, and copies.
  const pools = { shared: new TilePool({ size: 3, shared: true, spawn: nodeTilePort }), copies: new TilePool({ size: 3, shared: false, spawn: nodeTilePort }) };
  afterAll(() => { pools.shared.dispose(); pools.copies.dispose(); });

  for (const mode of ['shared', 'copies'] as const) {
    it(`${mode === 'shared' ? 'shared memory' : 'copies'}: 1, 2 and 3 workers trace the single-thread image bit for bit`, async () => {
      const pool = pools[mode];
      expect(pool.shared).toBe(mode === 'shared');
      pool.useScene('soup', mesh);
      const prepared = await pool.prepare(bvh);
      // The BVH is built once and handed to the other two (shared or as a copy), not built three times.
      expect(prepared.sharedTree).toBe(true);
      // The adopted copies too: one worker alone from each place in the pool (firstWorker), then 2 from the last (wrapping).
      for (const [workers, firstWorker] of [[1, 0], [1, 1], [1, 2], [2, 2], [3, 0]]) {
        const frame = (await pool.traceHits(bvh, camera, W, H, { workers, rowsPerTile: 4, firstWorker }))!;
        expect(bytes(frame.triangle).equals(bytes(reference.triangle)), `${workers} worker(s) from ${firstWorker}: triangles`).toBe(true);
        expect(bytes(frame.t).equals(bytes(reference.t)), `${workers} worker(s) from ${firstWorker}: t`).toBe(true);
        expect(frame.hits).toBe(reference.hits);
        expect(frame.bands.reduce((a, b) => a + b, 0)).toBe(Math.ceil(H / 4));
        expect(frame.bands.length).toBe(workers);
      }
      expect(pool.started).toBe(3);
    });
  }

  it('a structure that is not a plain BVH is built by each worker, with the same image', async () => {
    const kd: LabConfig = { structure: 'kdtree', options: {} };
    const pool = pools.shared;
    pool.useScene('soup', mesh);
    expect((await pool.prepare(kd)).sharedTree).toBe(false);
    const frame = (await pool.traceHits(kd, camera, W, H, { rowsPerTile: 3 }))!;
    const single = singleThread(kd);
    expect(bytes(frame.triangle).equals(bytes(single.triangle))).toBe(true);
    expect(bytes(frame.t).equals(bytes(single.t))).toBe(true);
  });

  it('the lab\'s three pictures from 3 workers equal one traceTile over the whole frame', async () => {
    const sphere = closedSphere(3);
    const b = meshBounds(sphere), cam = defaultCamera(b), light = defaultLight(b);
    const whole = traceTile(new BVH(sphere), new ExactReference(sphere), sphere, { camera: cam, width: W, height: H, light, y0: 0, y1: H });
    const pool = pools.copies;
    pool.useScene('sphere', sphere);
    const shade = new Uint8ClampedArray(4 * W * H), nodes = new Uint32Array(W * H), errors = new Uint8Array(W * H);
    let tiles = 0;
    const complete = await pool.traceLab(bvh, cam, W, H, light, (tile) => {
      tiles++;
      shade.set(tile.shade, 4 * tile.y0 * W); nodes.set(tile.nodes, tile.y0 * W); errors.set(tile.errors, tile.y0 * W);
    }, 5);
    expect(complete).toBe(true);
    expect(tiles).toBe(Math.ceil(H / 5));
    expect(bytes(shade).equals(bytes(whole.shade))).toBe(true);
    expect(bytes(nodes).equals(bytes(whole.nodes))).toBe(true);
    expect(bytes(errors).equals(bytes(whole.errors))).toBe(true);
  });

  it('a newer frame stops the one in progress (it answers null), and a bad configuration is a readable error', async () => {
    const pool = pools.shared;
    pool.useScene('soup', mesh);
    const first = pool.traceHits(bvh, camera, W, H, { rowsPerTile: 1 });
    const second = pool.traceHits(bvh, camera, W, H, { rowsPerTile: 1 });
    expect(await first).toBeNull();
    expect((await second)!.hits).toBe(reference.hits);
    await expect(pool.traceHits({ structure: 'bvh', options: { leafSize: 99 } }, camera, W, H)).rejects.toThrow(/leafSize/);
  });
});
