/** Every benchmark suite, in the order `npm run bench` runs them. Each structure adds one line. */
import type { BenchSuite } from '../harness';
import { zorderSuite } from './zorder';
import { bvhSuite } from './bvh';
import { gridSuite } from './grid';
import { octreeSuite } from './octree';
import { bihSuite } from './bih';
import { bspSuite } from './bsp';
import { kdtreeSuite } from './kdtree';
import { framesSuite, labAllSuite, labSuite } from './lab';
import { layoutsSuite } from './layouts';
import { rangeSuite } from './range';
import { uiSuite } from './ui';

export const suites: BenchSuite[] = [
  zorderSuite,
  bvhSuite,
  gridSuite,
  octreeSuite,
  bihSuite,
  bspSuite,
  kdtreeSuite,
  labSuite,
  framesSuite,
  labAllSuite,
  layoutsSuite,
  rangeSuite,
  uiSuite,
];
