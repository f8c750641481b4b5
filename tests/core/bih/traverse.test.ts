import { describe, expect, it } from 'vitest';
import { Bih, Bih2 } from '../../../src/core/bih/bih';
import type { BihTraverseEvent } from '../../../src/core/bih/traverse';
import { float32Down, float32Up } from '../../../src/core/bih/tree';
import { BruteForce } from '../../../src/core/brute/brute';
import { randomSoup } from '../../../src/core/scenes/soup';
import { randomRays, rayAt } from '../../../src/core/scenes/rays';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { record } from '../../../src/core/trace';
import { SLAB_FAR_SCALE } from '../../../src/core/geometry/ray';
import type { Ray } from '../../../src/core/types';

// Two boxes with a gap between them: A = [0, 0.2] x [0, 1] (item 0) and B = [0.8, 1] x [0, 1] (item 1).
// The root splits x at 0.5: left child 1 holds A (clipL = 0.2), right child 2 holds B (clipR = 0.8).
const twoBoxes = new Bih2({ boxes: [{ min: [0, 0], max: [0.2, 1] }, { min: [0.8, 0], max: [1, 1] }] }, { maxLeafSize: 1 });
const clipL = float32Up(0.2), clipR = float32Down(0.8);

describe('the traced BIH traversal, worked by hand', () => {
  it('a ray along +x: the left child is near, the right one is pushed, then dropped after the hit', () => {
    const { result, events } = record<BihTraverseEvent, unknown>((t) => twoBoxes.intersect({ origin: [-1, 0.5, 0], direction: [1, 0, 0] }, t));
    expect(result).toEqual({ item: 0, t: 1 });
    expect(events.map((e) => e.step)).toEqual(['visit', 'push', 'leaf-test', 'hit', 'pop']);
    // The ray is inside the scene box from x = 0 to x = 1 (t = 1 to 2, the exit widened by the slab test's rounding slack);
    // it is left of clipL until t = 1 + clipL and right of clipR from t = 1 + clipR.
    const exit = 2 * SLAB_FAR_SCALE;
    expect(events[0]).toEqual({ step: 'visit', node: 0, axis: 0, clipL, clipR, gap: clipR - clipL, tNear: 1, tFar: exit, stack: [] });
    expect(events[1]).toMatchObject({ step: 'push', node: 2, tFar: exit });
    const push = events[1] as Extract<BihTraverseEvent, { step: 'push' }>;
    expect(push.tNear).toBeCloseTo(1 + clipR, 12);
    expect(push.stack).toEqual([{ node: 2, tNear: push.tNear, tFar: exit }]);
    const leaf = events[2] as Extract<BihTraverseEvent, { step: 'leaf-test' }>;
    expect(leaf).toMatchObject({ step: 'leaf-test', node: 1, items: [0], tNear: 1 });
    expect(leaf.tFar).toBeCloseTo(1 + clipL, 12);
    expect(events[3]).toEqual({ step: 'hit', node: 1, item: 0, t: 1 });
    expect(events[4]).toEqual({ step: 'pop', node: 2, tNear: push.tNear, tFar: exit, skipped: true, stack: [] });
  });

  it('a ray along -x: the right child is near', () => {
    const { result, events } = record<BihTraverseEvent, unknown>((t) => twoBoxes.intersect({ origin: [2, 0.5, 0], direction: [-1, 0, 0] }, t));
    expect(result).toEqual({ item: 1, t: 1 });
    expect(events.map((e) => [e.step, 'node' in e ? e.node : -1])).toEqual([['visit', 0], ['push', 1], ['leaf-test', 2], ['hit', 2], ['pop', 1]]);
  });

  it('a ray through the gap between the planes visits neither child', () => {
    const { result, events } = record<BihTraverseEvent, unknown>((t) => twoBoxes.intersect({ origin: [0.5, -1, 0], direction: [0, 1, 0] }, t));
    expect(result).toBeNull();
    // Inside the box from y = 0 to y = 1: t from 1 to 2 (widened).
    expect(events).toEqual([{ step: 'visit', node: 0, axis: 0, clipL, clipR, gap: clipR - clipL, tNear: 1, tFar: 2 * SLAB_FAR_SCALE, stack: [] }]);
  });

  it('a ray that misses the scene box emits nothing', () => {
    const { result, events } = record<BihTraverseEvent, unknown>((t) => twoBoxes.intersect({ origin: [-1, 2, 0], direction: [1, 0, 0] }, t));
    expect(result).toBeNull();
    expect(events).toEqual([]);
  });

  it('2D rays must lie in z = 0', () => {
    expect(() => twoBoxes.intersect({ origin: [0, 0, 1], direction: [1, 0, 0] })).toThrow(/z = 0/);
    expect(() => new Bih2({ segments: [{ a: [0, NaN], b: [1, 1] }] })).toThrow(/segments\[0\].*non-finite/);
  });
});

describe('traced 3D traversals are consistent with their results', () => {
  const mesh = randomSoup(1500, 8, 0.1);
  const bih = new Bih(mesh), brute = new BruteForce(mesh);
  const rays = randomRays(meshBounds(mesh), 200, 3);
  const ray: Ray = { origin: [0, 0, 0], direction: [0, 0, 1] };

  it('the stack in the events follows push and pop; the last hit is the result; visited intervals are non-empty', () => {
    let hits = 0;
    for (let i = 0; i < rays.count; i++) {
      rayAt(rays, i, ray);
      const { result, events } = record<BihTraverseEvent, ReturnType<Bih['intersect']>>((t) => bih.intersectTraced(ray, t));
      expect(result).toEqual(brute.intersect(ray));
      let depth = 0;
      for (const e of events) {
        if (e.step === 'push') { depth++; expect(e.stack.length).toBe(depth); expect(e.stack.at(-1)).toEqual({ node: e.node, tNear: e.tNear, tFar: e.tFar }); }
        if (e.step === 'pop') { depth--; expect(e.stack.length).toBe(depth); }
        if (e.step === 'visit') { expect(e.stack.length).toBe(depth); expect(e.tNear).toBeLessThanOrEqual(e.tFar); }
      }
      const hitEvents = events.filter((e) => e.step === 'hit');
      if (result) { hits++; expect(hitEvents.at(-1)).toMatchObject({ item: result.triangle, t: result.t }); }
      else expect(hitEvents).toEqual([]);
      // Untraced runs give the same answer.
      expect(bih.intersect(ray)).toEqual(result);
    }
    expect(hits).toBeGreaterThan(20);
  });
});
