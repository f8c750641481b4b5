import { describe, expect, it } from 'vitest';
import { BSP_BUILD_STEPS, bspBuildSource, buildBsp } from '../../../src/core/bsp/build';
import { BSP_TRAVERSE_STEPS, bspTraverseSource, traverseFromEye } from '../../../src/core/bsp/traverse';
import { BSP_CULL_STEPS, bspCullSource, cullBsp, viewCone2 } from '../../../src/core/bsp/cull';
import { BSP_RAYCAST_STEPS, bspRaycastSource, raycastBsp } from '../../../src/core/bsp/raycast';
import { bspScene } from '../../../src/core/bsp/scenes';
import { record } from '../../../src/core/trace';
import { fileStepMarkers as markers } from '../../helpers/steps';

describe('every step name appears exactly once as a // @step marker in its source', () => {
  const tree = buildBsp(bspScene('lecture'), { splitter: 'first' });
  const cases: [string, readonly string[], string[]][] = [
    [bspBuildSource, BSP_BUILD_STEPS, record((t) => buildBsp(bspScene('lecture'), { splitter: 'first' }, t)).events.map((e) => e.step)],
    [bspTraverseSource, BSP_TRAVERSE_STEPS, record((t) => traverseFromEye(tree, [0.5, 0.5, 0], 'far-to-near', t)).events.map((e) => e.step)],
    [bspCullSource, BSP_CULL_STEPS, [
      ...record((t) => cullBsp(tree, [0.5, 0.5, 0], viewCone2([0.5, 0.5, 0], [1, 0.2, 0], 1.2, 0, 0.6), t)).events.map((e) => e.step),
      ...record((t) => cullBsp(tree, [0.5, 0.5, 0], viewCone2([0.5, 0.5, 0], [1, 0.2, 0], 3, 0, 10), t)).events.map((e) => e.step),
    ]],
    [bspRaycastSource, BSP_RAYCAST_STEPS, [
      ...record((t) => raycastBsp(tree, { origin: [0.5, 0.5, 0], direction: [1, -0.3, 0] }, t)).events.map((e) => e.step),
      ...record((t) => raycastBsp(tree, { origin: [0.05, 0.5, 0], direction: [1, 0.05, 0] }, t)).events.map((e) => e.step),
    ]],
  ];
  for (const [source, steps, emitted] of cases) {
    it(source, () => {
      const found = markers(source);
      for (const step of steps) expect(found.filter((m) => m === step), step).toHaveLength(1);
      expect([...found].sort()).toEqual([...steps].sort());
      // Everything emitted is a listed step, and every listed step is reached by these runs.
      expect(new Set(emitted)).toEqual(new Set(steps));
    });
  }
});
