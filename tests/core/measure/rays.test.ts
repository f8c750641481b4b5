/** The three ray sets and the camera the lab fits to a scene. */
import { describe, expect, it } from 'vitest';
import {
  cameraRays, defaultCamera, defaultLight, everyKth, fitCamera, orbitCamera, randomInsideRays, shadowRays, zoomCamera, checkCamera,
} from '../../../src/core/measure/rays';
import { prepareScene } from '../../../src/core/measure/measure';
import { closedSphere, sliversThroughPoint, offsetMesh } from '../../../src/core/measure/scenes';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { torusKnot } from '../../../src/scenes/meshes';
import { teapotInStadium } from '../../../src/scenes/stadium';
import { median, timingOf, spread } from '../../../src/core/measure/stats';

describe('lab rays', () => {
  for (const [name, mesh] of [
    ['torus knot', torusKnot(2000)], ['slivers through a point', sliversThroughPoint(200)],
    ['teapot in a stadium', teapotInStadium().mesh], ['sphere moved by 1e7', offsetMesh(closedSphere(2), 1e7)],
  ] as const) {
    it(`${name}: the fitted camera sees at least a third of its primary rays hit`, () => {
      const scene = prepareScene(name, mesh, { width: 24, height: 18 });
      expect(scene.hitFraction).toBeGreaterThanOrEqual(1 / 3);
    });
  }

  it('a tile of rows is the same rays as those rows of the whole image', () => {
    const camera = defaultCamera(meshBounds(closedSphere(1)));
    const whole = cameraRays(camera, 10, 8), tile = cameraRays(camera, 10, 8, 3, 5);
    expect(tile.count).toBe(20);
    expect(Array.from(tile.data)).toEqual(Array.from(whole.data.subarray(6 * 30, 6 * 50)));
  });

  it('shadow rays run from each point to the light, which they reach at t = 1', () => {
    const light = defaultLight(meshBounds(closedSphere(1)));
    const points = new Float64Array([0, 0, 0, 0.5, -0.25, 1]);
    const set = shadowRays(points, light);
    expect(set.count).toBe(2);
    for (let i = 0; i < 2; i++) {
      for (let a = 0; a < 3; a++) expect(set.data[6 * i + a] + set.data[6 * i + 3 + a]).toBeCloseTo(light[a], 12);
    }
    expect(set.tMax).toBeLessThan(1);
    expect(set.tMin).toBeGreaterThan(0);
  });

  it('random rays start inside the scene box, with unit directions, the same for the same seed', () => {
    const bounds = { min: [-1, 2, -3] as [number, number, number], max: [4, 5, 6] as [number, number, number] };
    const set = randomInsideRays(bounds, 500, 3);
    for (let i = 0; i < set.count; i++) {
      for (let a = 0; a < 3; a++) {
        expect(set.data[6 * i + a]).toBeGreaterThanOrEqual(bounds.min[a]);
        expect(set.data[6 * i + a]).toBeLessThanOrEqual(bounds.max[a]);
      }
      expect(Math.hypot(set.data[6 * i + 3], set.data[6 * i + 4], set.data[6 * i + 5])).toBeCloseTo(1, 12);
    }
    expect(Array.from(randomInsideRays(bounds, 500, 3).data)).toEqual(Array.from(set.data));
    expect(everyKth(set, 3).count).toBe(167);
  });

  it('orbit keeps the distance to the target; zoom scales it; a camera that looks nowhere is refused', () => {
    const c = defaultCamera(meshBounds(closedSphere(1)));
    const dist = (x: typeof c) => Math.hypot(x.eye[0] - x.target[0], x.eye[1] - x.target[1], x.eye[2] - x.target[2]);
    expect(dist(orbitCamera(c, 30, 10))).toBeCloseTo(dist(c), 10);
    expect(dist(zoomCamera(c, 0.5))).toBeCloseTo(dist(c) / 2, 10);
    expect(() => checkCamera({ ...c, eye: c.target })).toThrow(/camera\.eye and camera\.target are the same point/);
    expect(() => checkCamera({ ...c, fov: 200 })).toThrow(/fov must be between 0 and 180/);
    // fitCamera stops moving in as soon as enough rays hit.
    expect(fitCamera(meshBounds(closedSphere(1)), () => 0.5).camera).toEqual(c);
  });

  it('median, spread', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 2, 3])).toBe(2.5);
    const t = timingOf([10, 12, 11, 30]);
    expect(t).toEqual({ median: 11.5, min: 10, max: 30, runs: 4 });
    expect(spread(t)).toBeCloseTo(20 / 11.5, 12);
  });
});
