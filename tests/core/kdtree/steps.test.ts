import { describe, expect, it } from 'vitest';
import { record } from '../../../src/core/trace';
import {
  KD_BUILD_STEPS, KD_KNN_STEPS, KD_RADIUS_STEPS, KD_STRATEGIES, KD_TRAVERSE_STEPS, KdTreeAccelerator, buildKdPointTree,
  buildKdTree, kNearest, kdBuildSources, kdKnnSource, kdLectureExample, kdRadiusSource, kdTraverseSource, meshPrimitives,
  radiusSearch,
} from '../../../src/core/kdtree';
import { randomSoup } from '../../../src/core/scenes/soup';
import { randomPoints2 } from '../../../src/core/scenes/scenes2d';
import { fileStepMarkerCounts, fileStepMarkers } from '../../helpers/steps';

describe('kd-tree @step markers', () => {
  const algorithms: [string, readonly string[]][] = [
    [kdTraverseSource, KD_TRAVERSE_STEPS], [kdKnnSource, KD_KNN_STEPS], [kdRadiusSource, KD_RADIUS_STEPS],
    ...KD_STRATEGIES.map((s) => [kdBuildSources[s], KD_BUILD_STEPS] as [string, readonly string[]]),
  ];
  for (const [file, steps] of algorithms) {
    it(`${file}: each step has exactly one marker, and no other marker exists`, () => {
      const counts = fileStepMarkerCounts(file);
      for (const step of steps) expect(counts.get(step) ?? 0, step).toBe(1);
      for (const m of fileStepMarkers(file)) expect(steps).toContain(m);
    });
  }

  it('every step a recorded run emits is in its list (and so marked once)', () => {
    const mesh = randomSoup(60, 3, 0.3);
    for (const strategy of KD_STRATEGIES) {
      const { events } = record<{ step: string }, unknown>((trace) => buildKdTree(meshPrimitives(mesh), { strategy }, trace));
      const seen = new Set(events.map((e) => e.step));
      expect([...seen].sort()).toEqual([...KD_BUILD_STEPS].sort());
    }
    const acc = new KdTreeAccelerator(mesh);
    const seen = new Set<string>();
    for (let i = 0; i < 50; i++) {
      const ray = { origin: [-2, Math.sin(i), Math.cos(i * 1.3)] as [number, number, number], direction: [1, Math.sin(i * 7) * 0.3, 0.2] as [number, number, number] };
      record<{ step: string }, unknown>((trace) => acc.intersectTraced(ray, trace)).events.forEach((e) => seen.add(e.step));
      record<{ step: string }, unknown>((trace) => acc.occluded(ray, trace)).events.forEach((e) => seen.add(e.step));
    }
    const ex = kdLectureExample();
    record<{ step: string }, unknown>((trace) => ex.scene.intersect({ origin: [0.7, 0.1, 0], direction: [0.2, 1, 0] }, trace)).events.forEach((e) => seen.add(e.step));
    for (const s of seen) expect(KD_TRAVERSE_STEPS as readonly string[]).toContain(s);
    expect([...seen].sort()).toEqual([...KD_TRAVERSE_STEPS].sort());
    const pt = buildKdPointTree(randomPoints2(200, 4), { strategy: 'median', leafSize: 4 });
    const knn = new Set<string>(), rad = new Set<string>();
    for (const q of [[0.5, 0.5], [0.1, 0.9], [0.99, 0.01]]) {
      record<{ step: string }, unknown>((trace) => kNearest(pt, q, 5, trace)).events.forEach((e) => knn.add(e.step));
      record<{ step: string }, unknown>((trace) => radiusSearch(pt, q, 0.1, trace)).events.forEach((e) => rad.add(e.step));
    }
    expect([...knn].sort()).toEqual([...KD_KNN_STEPS].sort());
    expect([...rad].sort()).toEqual([...KD_RADIUS_STEPS].sort());
  });
});
