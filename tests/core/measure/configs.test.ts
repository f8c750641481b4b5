/**
 * Configurations come from the schemas: every preset validates, a link's
 * configuration reads back as written, and a bad one says what is wrong.
 */
import { describe, expect, it } from 'vitest';
import {
  LAB_STRUCTURES, LAB_STRUCTURE_NAMES, configKey, configLabel, labPresets, normalizeConfig, optionSpecs, parseConfigKey,
} from '../../../src/core/measure/configs';
import { acceleratorNames } from '../../../src/core/accelerators';
import { resolveOptions } from '../../../src/core/options';

describe('lab configurations', () => {
  it('the lab offers every structure of the registry, and the on-demand BVH', () => {
    for (const name of acceleratorNames) expect(LAB_STRUCTURE_NAMES).toContain(name);
    expect(LAB_STRUCTURE_NAMES).toContain('bvh-lazy');
  });

  it('every preset configuration is valid for its schema, and its key reads back to itself', () => {
    const presets = labPresets();
    expect(presets.map((p) => p.id)).toContain('all');
    for (const preset of presets) {
      expect(preset.configs.length, preset.id).toBeGreaterThan(0);
      for (const config of preset.configs) {
        expect(() => resolveOptions(config.structure, LAB_STRUCTURES[config.structure].schema, config.options)).not.toThrow();
        expect(parseConfigKey(configKey(config))).toEqual(config);
        // Only URL-safe characters: the key goes into links unchanged.
        expect(encodeURIComponent(configKey(config)).replace(/%2A/g, '*')).toBe(configKey(config));
      }
    }
  });

  it('the presets follow the schemas: watertight against fast for exactly the structures that have triangleTest, float32 against float64 for those with precision', () => {
    const presets = new Map(labPresets().map((p) => [p.id, p]));
    for (const [option, id] of [['triangleTest', 'triangle-test'], ['precision', 'precision']] as const) {
      const owners = LAB_STRUCTURE_NAMES.filter((s) => optionSpecs(s).some(([n]) => n === option));
      expect(owners.length, option).toBeGreaterThan(0);
      const preset = presets.get(id)!;
      expect([...new Set(preset.configs.map((c) => c.structure))].sort()).toEqual(owners.sort());
      for (const s of owners) {
        const spec = LAB_STRUCTURES[s].schema[option];
        if (spec.type !== 'enum') throw new Error(`${s}.${option} is not an enum`);
        expect(preset.configs.filter((c) => c.structure === s)).toHaveLength(spec.values.length);
      }
    }
    // "All structures": each at its defaults.
    expect(presets.get('all')!.configs).toEqual(LAB_STRUCTURE_NAMES.map((structure) => ({ structure, options: {} })));
  });

  it('defaults are dropped, values typed by the schema, labels read as the API is called', () => {
    expect(normalizeConfig({ structure: 'bvh-lazy', options: { leafSize: 4, triangleTest: 'fast' } })).toEqual({ structure: 'bvh-lazy', options: { triangleTest: 'fast' } });
    const config = parseConfigKey('bvh-lazy*leafSize-8*eager-true');
    expect(config).toEqual({ structure: 'bvh-lazy', options: { leafSize: 8, eager: true } });
    expect(configLabel(config)).toBe('bvh-lazy eager=true leafSize=8');
    expect(configKey(config)).toBe('bvh-lazy*eager-true*leafSize-8');
  });

  it('a bad configuration in a link says what is wrong', () => {
    expect(() => parseConfigKey('bhv')).toThrow(/"bhv" is not a structure of the lab; the structures are: .*bvh/);
    expect(() => parseConfigKey('bvh-lazy*leafsize-8')).toThrow(/Did you mean leafSize\?/);
    expect(() => parseConfigKey('bvh-lazy*leafSize-999')).toThrow(/options\.leafSize of the bvh-lazy must be an integer from 1 to 64, got 999/);
    expect(() => parseConfigKey('bvh-lazy*leafSize-big')).toThrow(/must be a number, got "big"/);
    expect(() => parseConfigKey('bvh-lazy*eager-yes')).toThrow(/must be true or false, got "yes"/);
    expect(() => parseConfigKey('bvh-lazy*leafSize')).toThrow(/is not option-value/);
  });
});
