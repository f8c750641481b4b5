/** Frames traced in tiles: the tiles make the whole picture, costs come from the counters, errors from the reference. */
import { describe, expect, it } from 'vitest';
import { traceTile, PIXEL_SAME, PIXEL_MISSED, PIXEL_EXTRA, PIXEL_WRONG, PIXEL_T } from '../../../src/core/measure/frame';
import { ExactReference } from '../../../src/core/measure/reference';
import { closedSphere } from '../../../src/core/measure/scenes';
import { defaultCamera, defaultLight } from '../../../src/core/measure/rays';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { OnDemandBvh } from '../../../src/core/lazy/onDemandBvh';
import type { Hit, Ray, RayAccelerator } from '../../../src/core/types';

const mesh = closedSphere(3);
const bounds = meshBounds(mesh);
const ref = new ExactReference(mesh);
const req = { camera: defaultCamera(bounds), width: 24, height: 18, light: defaultLight(bounds) };

describe('traceTile', () => {
  it('two tiles make the same picture as one, pixel for pixel', () => {
    const whole = traceTile(new OnDemandBvh(mesh), ref, mesh, { ...req, y0: 0, y1: 18 });
    const top = traceTile(new OnDemandBvh(mesh), ref, mesh, { ...req, y0: 0, y1: 7 });
    const bottom = traceTile(new OnDemandBvh(mesh), ref, mesh, { ...req, y0: 7, y1: 18 });
    expect([...top.shade, ...bottom.shade]).toEqual([...whole.shade]);
    expect([...top.nodes, ...bottom.nodes]).toEqual([...whole.nodes]);
    expect([...top.errors, ...bottom.errors]).toEqual([...whole.errors]);
  });

  it('a watertight structure differs from the reference nowhere; the cost is the counters of each ray', () => {
    const tree = new OnDemandBvh(mesh);
    const tile = traceTile(tree, ref, mesh, { ...req, y0: 0, y1: 18 });
    expect(tile.errors.every((e) => e === PIXEL_SAME)).toBe(true);
    const sum = tile.triangles.reduce((a, b) => a + b, 0);
    // The counters also count the shadow rays, which the heatmap leaves out.
    expect(sum).toBeGreaterThan(0);
    expect(sum).toBeLessThan(tree.counters().trianglesTested);
    expect(tile.nodes.some((n) => n > 0)).toBe(true);
  });

  it('marks missed, extra, wrong-triangle and t-off pixels', () => {
    const inner = new OnDemandBvh(mesh);
    let call = 0;
    // A configuration that misses every 4th primary ray, shifts t on every 4th + 1, says triangle 0 on every 4th + 2.
    const faulty: RayAccelerator = {
      intersect(ray: Ray, out?: Hit) {
        const k = call++ % 4;
        const hit = inner.intersect(ray, out);
        if (!hit) return k === 3 ? Object.assign(out ?? { t: 0, triangle: 0, u: 0, v: 0 }, { t: 1, triangle: 0 }) : null;
        if (k === 0) return null;
        if (k === 1) { hit.t *= 1 + 1e-6; return hit; }
        if (k === 2 && hit.triangle !== 0) { hit.triangle = 0; return hit; }
        return hit;
      },
      occluded: (ray) => inner.occluded(ray), stats: () => inner.stats(), counters: () => inner.counters(), resetCounters: () => inner.resetCounters(),
    };
    const tile = traceTile(faulty, ref, mesh, { ...req, y0: 0, y1: 18 });
    for (const kind of [PIXEL_MISSED, PIXEL_EXTRA, PIXEL_WRONG, PIXEL_T]) expect(tile.errors.includes(kind), `class ${kind}`).toBe(true);
  });
});
