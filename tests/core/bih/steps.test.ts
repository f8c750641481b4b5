import { describe, expect, it } from 'vitest';
import { BIH_BUILD_STEPS, bihBuildSource, buildBih } from '../../../src/core/bih/build';
import { BIH_TRAVERSE_STEPS, bihTraverseSource } from '../../../src/core/bih/traverse';
import { Bih2 } from '../../../src/core/bih/bih';
import { record } from '../../../src/core/trace';
import { fileStepMarkers as markers } from '../../helpers/steps';

describe('every step name appears exactly once as a // @step marker in its source', () => {
  it(bihBuildSource, () => {
    // Two clusters far apart (an empty-space cut and a shrink) and a spread of boxes (splits and leaves).
    const boxes = new Float64Array([0, 0, 0, 0.1, 0.1, 0, 0.05, 0.02, 0, 0.12, 0.08, 0, 0.9, 0.9, 0, 1, 1, 0, 0.5, 0.1, 0, 0.55, 0.2, 0]);
    const emitted = new Set(record((t) => buildBih(boxes, { axes: 2, maxLeafSize: 1 }, t)).events.map((e) => e.step));
    const found = markers(bihBuildSource);
    for (const step of BIH_BUILD_STEPS) expect(found.filter((m) => m === step), step).toHaveLength(1);
    expect([...found].sort()).toEqual([...BIH_BUILD_STEPS].sort());
    const clustered = new Float64Array([0, 0, 0, 0.01, 0.01, 0, 0.02, 0.02, 0, 0.03, 0.03, 0, 0.04, 0, 0, 0.05, 0.01, 0, 1, 1, 0, 1, 1, 0]);
    for (const e of record((t) => buildBih(clustered, { axes: 2, maxLeafSize: 1 }, t)).events) emitted.add(e.step);
    expect(emitted).toEqual(new Set(BIH_BUILD_STEPS));
  });

  it(bihTraverseSource, () => {
    const found = markers(bihTraverseSource);
    for (const step of BIH_TRAVERSE_STEPS) expect(found.filter((m) => m === step), step).toHaveLength(1);
    expect([...found].sort()).toEqual([...BIH_TRAVERSE_STEPS].sort());
    const bih = new Bih2({ boxes: [{ min: [0, 0], max: [0.2, 1] }, { min: [0.8, 0], max: [1, 1] }] }, { maxLeafSize: 1 });
    const emitted = record((t) => bih.intersect({ origin: [-1, 0.5, 0], direction: [1, 0, 0] }, t)).events.map((e) => e.step);
    expect(new Set(emitted)).toEqual(new Set(BIH_TRAVERSE_STEPS));
  });
});
