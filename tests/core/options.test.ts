import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { registerSchema, resolveOptions, schemaRows, type OptionSchema } from '../../src/core/options';
import { optionsDoc } from '../tools/options-doc';
import { BIH_BUILD_SCHEMA, BIH_SCHEMA } from '../../src/core/bih/schema';
import { BRUTE_SCHEMA } from '../../src/core/brute/brute';
import { BVH_SCHEMA } from '../../src/core/bvh/schema';
import { GRID_SCHEMA } from '../../src/core/grid/schema';
import { VOXEL_WALK_SCHEMA } from '../../src/core/grid/voxelWalk';
import { KDTREE_SCHEMA } from '../../src/core/kdtree/schema';
import { CACHE_SCHEMA } from '../../src/core/layout/cache';
import { LAYOUT_SCHEMA } from '../../src/core/layout/layout';
import { LAZY_BVH_SCHEMA } from '../../src/core/lazy/schema';
import { OCTREE_SCHEMA } from '../../src/core/octree/schema';

const SCHEMA: OptionSchema = {
  leafSize: { type: 'integer', min: 1, max: 16, default: 4, doc: 'triangles a leaf', docRu: 'triangles a leaf' },
  maxLeafSize: { type: 'alias', of: 'leafSize', doc: 'the old name of leafSize', docRu: 'the old name of leafSize' },
  precision: { type: 'enum', values: ['float32', 'float64'], default: 'float32', doc: 'storage', docRu: 'storage' },
  lambda: { type: 'number', min: 0, minExclusive: true, max: Infinity, default: 4, doc: 'cells a triangle', docRu: 'cells a triangle' },
  maxDepth: { type: 'integer', min: 0, max: 60, default: undefined, defaultText: 'round(8 + 1.3 log2 N)', doc: 'depth limit', docRu: 'depth limit' },
  skip: { type: 'boolean', default: false, doc: 'a flag', docRu: 'a flag' },
};

describe('resolveOptions: one validator for every structure', () => {
  it('fills every default (undefined for a scene-dependent one) for undefined, null and {}', () => {
    const want = { leafSize: 4, precision: 'float32', lambda: 4, maxDepth: undefined, skip: false };
    for (const o of [undefined, null, {}]) expect(resolveOptions('test', SCHEMA, o)).toEqual(want);
    expect(resolveOptions('test', SCHEMA, { leafSize: undefined })).toEqual(want);
  });

  it('reads an alias as its option, and refuses both at once', () => {
    expect(resolveOptions('test', SCHEMA, { maxLeafSize: 8 }).leafSize).toBe(8);
    expect(() => resolveOptions('test', SCHEMA, { maxLeafSize: 8, leafSize: 2 })).toThrow(/are the same option/);
  });

  it('says what is wrong with a value: its kind (TypeError) or its range (RangeError)', () => {
    expect(() => resolveOptions('test', SCHEMA, { leafSize: '4' })).toThrow(TypeError);
    expect(() => resolveOptions('test', SCHEMA, { leafSize: 0 })).toThrow(/options\.leafSize of the test must be an integer from 1 to 16, got 0/);
    expect(() => resolveOptions('test', SCHEMA, { leafSize: 2.5 })).toThrow(RangeError);
    expect(() => resolveOptions('test', SCHEMA, { precision: 'float16' })).toThrow(/one of 'float32', 'float64', got "float16"/);
    expect(() => resolveOptions('test', SCHEMA, { precision: 32 })).toThrow(TypeError);
    expect(() => resolveOptions('test', SCHEMA, { lambda: 0 })).toThrow(/greater than 0, got 0/);
    expect(() => resolveOptions('test', SCHEMA, { lambda: NaN })).toThrow(RangeError);
    expect(() => resolveOptions('test', SCHEMA, { skip: 'yes' })).toThrow(/true or false/);
  });

  it('refuses what is not a plain object', () => {
    for (const bad of [5, 'x', [1], new Map(), () => 1]) expect(() => resolveOptions('test', SCHEMA, bad)).toThrow(TypeError);
    expect(resolveOptions('test', SCHEMA, Object.create(null)).leafSize).toBe(4);
  });

  it('names an unknown key, suggests a near name, or says whose option it is', () => {
    expect(() => resolveOptions('test', SCHEMA, { leafsize: 2 })).toThrow(/options\.leafsize is not a test option\. Did you mean leafSize\?/);
    expect(() => resolveOptions('test', SCHEMA, { presicion: 'float64' })).toThrow(/Did you mean precision\?/);
    registerSchema('other', { zebraStripes: { type: 'integer', min: 1, max: 4, default: 1, doc: 'stripes', docRu: 'stripes' } });
    expect(() => resolveOptions('test', SCHEMA, { zebraStripes: 2 })).toThrow(/\(it is an option of other\)/);
    expect(() => resolveOptions('test', SCHEMA, { zzz: 2 })).toThrow(/The test options are: leafSize, maxLeafSize, precision/);
  });

  it('gives rows for docs and pickers, aliases last', () => {
    const rows = schemaRows(SCHEMA);
    expect(rows.map((r) => r.name)).toEqual(['leafSize', 'precision', 'lambda', 'maxDepth', 'skip', 'maxLeafSize']);
    expect(rows.find((r) => r.name === 'maxDepth')?.default).toBe('round(8 + 1.3 log2 N)');
    expect(rows.find((r) => r.name === 'lambda')?.range).toBe('(0 .. Infinity]');
  });
});

describe('docs/options.md', () => {
  it('is what the schemas say (run npm run docs:options after changing one)', () => {
    expect(readFileSync('docs/options.md', 'utf8')).toBe(optionsDoc());
  });
});

describe('every option speaks Russian too', () => {
  // The lab shows docRu as the tooltip in RU mode and defaultTextRu as the placeholder:
  // an option added with English text only fails here, not in front of a Russian class.
  const schemas: Record<string, OptionSchema> = {
    bvh: BVH_SCHEMA, kdtree: KDTREE_SCHEMA, bih: BIH_SCHEMA, bih2d: BIH_BUILD_SCHEMA, grid: GRID_SCHEMA, voxelWalk: VOXEL_WALK_SCHEMA,
    octree: OCTREE_SCHEMA, lazy: LAZY_BVH_SCHEMA, brute: BRUTE_SCHEMA, cache: CACHE_SCHEMA, layout: LAYOUT_SCHEMA,
  };
  for (const [structure, schema] of Object.entries(schemas)) {
    it(`${structure}: docRu (and defaultTextRu) in Cyrillic for every option`, () => {
      for (const [name, spec] of Object.entries(schema)) {
        expect(spec.docRu, `${structure}.${name}.docRu`).toMatch(/[а-яё]/i);
        expect(spec.docRu, `${structure}.${name}.docRu`).not.toBe(spec.doc);
        if (spec.type !== 'alias' && spec.defaultText !== undefined) expect(spec.defaultTextRu, `${structure}.${name}.defaultTextRu`).toBeTruthy();
      }
    });
  }
});
