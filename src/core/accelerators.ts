/**
 * The one registry of ray accelerators. The lab, the benchmarks and the
 * property tests iterate over it, so a structure registered here is compared
 * with brute force and with every other structure automatically.
 *
 * Each structure adds one entry: its title, its option schema (declared once,
 * in its own folder: what the UI's pickers, the lab and docs/options.md are
 * made from) and how to build it. Every factory of `accelerators`:
 * - validates the options against the schema (unknown keys refused by name);
 * - rescales a scene outside 2^±32 by a power of two, and each ray alike, so
 *   the answers are exact across the whole float64 range (rangeSafe.ts);
 * - returns a structure with one contract: intersect(ray, out?), occluded(ray),
 *   stats(), counters() and resetCounters().
 */
import type { AcceleratorFactory, RayAccelerator, TriangleMesh } from './types';
import { registerSchema, resolveOptions, type OptionSchema } from './options';
import { RangeSafeAccelerator } from './rangeSafe';
import { BruteForce, BRUTE_SCHEMA } from './brute/brute';
import { BVH } from './bvh/bvh';
import { BVH_SCHEMA } from './bvh/schema';
import { Bih } from './bih/bih';
import { BIH_SCHEMA } from './bih/schema';
import { UniformGrid } from './grid/grid';
import { GRID_SCHEMA } from './grid/schema';
import { Octree } from './octree/octree';
import { OCTREE_SCHEMA } from './octree/schema';
import { KdTreeAccelerator } from './kdtree/accelerator';
import { KDTREE_SCHEMA } from './kdtree/schema';

export interface AcceleratorEntry {
  /** The structure's name as a student reads it, in English and Russian. */
  title: { en: string; ru: string };
  /** The options, each with its type, default, range and meaning. */
  schema: OptionSchema;
  /** Builds the structure on a scene already in range, with validated options. */
  build: (mesh: TriangleMesh, options: Record<string, unknown>) => RayAccelerator;
}

const entries = {
  brute: { title: { en: 'Brute force', ru: 'Полный перебор' }, schema: BRUTE_SCHEMA, build: (mesh, o) => new BruteForce(mesh, o) },
  bvh: { title: { en: 'BVH', ru: 'BVH' }, schema: BVH_SCHEMA, build: (mesh, o) => new BVH(mesh, o) },
  bih: { title: { en: 'BIH', ru: 'BIH' }, schema: BIH_SCHEMA, build: (mesh, o) => new Bih(mesh, o) },
  grid: { title: { en: 'Regular grid', ru: 'Регулярная сетка' }, schema: GRID_SCHEMA, build: (mesh, o) => new UniformGrid(mesh, o) },
  octree: { title: { en: 'Octree', ru: 'Восьмеричное дерево' }, schema: OCTREE_SCHEMA, build: (mesh, o) => new Octree(mesh, o) },
  kdtree: { title: { en: 'kd-tree', ru: 'kd-дерево' }, schema: KDTREE_SCHEMA, build: (mesh, o) => new KdTreeAccelerator(mesh, o) },
} satisfies Record<string, AcceleratorEntry>;

export type AcceleratorName = keyof typeof entries;
export const acceleratorEntries: Record<AcceleratorName, AcceleratorEntry> = entries;
export const acceleratorNames = Object.keys(acceleratorEntries) as AcceleratorName[];

for (const name of acceleratorNames) registerSchema(name, acceleratorEntries[name].schema);

/** Every structure's options schema, by registry name (for pickers, the lab and the docs). */
export const acceleratorSchemas: Record<AcceleratorName, OptionSchema> = Object.fromEntries(
  acceleratorNames.map((name) => [name, acceleratorEntries[name].schema]),
) as Record<AcceleratorName, OptionSchema>;

function factory(name: AcceleratorName): AcceleratorFactory {
  const entry: AcceleratorEntry = acceleratorEntries[name];
  return (mesh, options) => {
    // Checked here once, before the scene is copied, so a wrong key fails fast with its name.
    resolveOptions(name, entry.schema, options);
    const given = (options ?? {}) as Record<string, unknown>;
    return new RangeSafeAccelerator(mesh, (m) => entry.build(m, given));
  };
}

export const accelerators: Record<string, AcceleratorFactory> = Object.fromEntries(
  acceleratorNames.map((name) => [name, factory(name)]),
) as Record<string, AcceleratorFactory>;
