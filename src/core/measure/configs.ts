/**
 * What the lab measures: configurations (a structure of the registry and
 * options from its schema), their names in links and tables, and the presets
 * for the usual questions. Everything here is read from the schemas, never
 * typed per structure: a structure or option added to the registry appears
 * in the pickers and presets by itself.
 *
 * The lab adds one structure to the registry's: `bvh-lazy`, the BVH built on
 * demand (src/core/lazy), built through the same wrapper as the registry's.
 */
import type { RayAccelerator, TriangleMesh } from '../types';
import { acceleratorEntries, accelerators, type AcceleratorEntry } from '../accelerators';
import { registerSchema, resolveOptions, type OptionSchema, type OptionSpec } from '../options';
import { RangeSafeAccelerator } from '../rangeSafe';
import { OnDemandBvh } from '../lazy/onDemandBvh';
import { LAZY_BVH_SCHEMA } from '../lazy/schema';

export interface LabConfig {
  structure: string;
  /** Only the options that differ from the schema's defaults. */
  options: Record<string, string | number | boolean>;
}

const registry = acceleratorEntries as Record<string, AcceleratorEntry>;

/** The registry's structures and the lab's own, by name. */
export const LAB_STRUCTURES: Record<string, AcceleratorEntry> = {
  ...registry,
  ...('bvh-lazy' in registry ? {} : {
    'bvh-lazy': {
      title: { en: 'BVH built on demand', ru: 'BVH, строящаяся по требованию' },
      schema: LAZY_BVH_SCHEMA,
      build: (mesh: TriangleMesh, options: Record<string, unknown>) => new OnDemandBvh(mesh, options),
    },
  }),
};
registerSchema('bvh-lazy', LAB_STRUCTURES['bvh-lazy'].schema);

export const LAB_STRUCTURE_NAMES = Object.keys(LAB_STRUCTURES);

/** The options of a structure that can be chosen (aliases left out: they repeat another option). */
export function optionSpecs(structure: string): [string, OptionSpec][] {
  const schema: OptionSchema = LAB_STRUCTURES[structure]?.schema ?? {};
  return Object.entries(schema).filter((e): e is [string, OptionSpec] => e[1].type !== 'alias');
}

function requireStructure(structure: string): AcceleratorEntry {
  const entry = LAB_STRUCTURES[structure];
  if (!entry) throw new TypeError(`"${structure}" is not a structure of the lab; the structures are: ${LAB_STRUCTURE_NAMES.join(', ')}`);
  return entry;
}

/** Builds a configuration: validated options, scenes out of range rescaled (the registry's factory, or the same wrapper). */
export function buildConfig(mesh: TriangleMesh, config: LabConfig): RayAccelerator {
  return labBuild(config.structure)(mesh, config.options);
}

export function labBuild(structure: string): (mesh: TriangleMesh, options: Record<string, unknown>) => RayAccelerator {
  const entry = requireStructure(structure);
  const registered = accelerators[structure];
  if (registered) return (mesh, options) => registered(mesh, options);
  return (mesh, options) => {
    resolveOptions(structure, entry.schema, options);
    return new RangeSafeAccelerator(mesh, (m) => entry.build(m, options));
  };
}

/** Drops the options equal to their defaults and checks the rest against the schema (throws a readable error). */
export function normalizeConfig(config: LabConfig): LabConfig {
  const entry = requireStructure(config.structure);
  resolveOptions(config.structure, entry.schema, config.options);
  const options: Record<string, string | number | boolean> = {};
  for (const [key, value] of Object.entries(config.options)) {
    const spec = entry.schema[key];
    if (spec && spec.type !== 'alias' && spec.default === value) continue;
    options[key] = value;
  }
  return { structure: config.structure, options };
}

/**
 * The configuration in a link: `bvh*builder-sweep*leafSize-2` (the structure,
 * then option-value pairs, sorted): only characters a URL keeps as they are.
 */
export function configKey(config: LabConfig): string {
  const pairs = Object.keys(config.options).sort().map((k) => `${k}-${String(config.options[k])}`);
  return [config.structure, ...pairs].join('*');
}

/** The configuration as the tables and plots name it: `bvh builder=sweep leafSize=2`. */
export function configLabel(config: LabConfig): string {
  const pairs = Object.keys(config.options).sort().map((k) => `${k}=${String(config.options[k])}`);
  return [config.structure, ...pairs].join(' ');
}

/** Reads a configKey back, with each value typed by the schema; throws a readable error for anything wrong. */
export function parseConfigKey(text: string): LabConfig {
  const [structure, ...pairs] = text.split('*');
  const entry = requireStructure(structure);
  const options: Record<string, string | number | boolean> = {};
  for (const pair of pairs) {
    const dash = pair.indexOf('-');
    if (dash <= 0) throw new TypeError(`"${pair}" in the configuration "${text}" is not option-value`);
    const key = pair.slice(0, dash), raw = pair.slice(dash + 1);
    const spec = entry.schema[key];
    const target = spec?.type === 'alias' ? entry.schema[spec.of] : spec;
    if (!target || target.type === 'alias') {
      options[key] = raw; // resolveOptions names the unknown key and suggests the nearest
      continue;
    }
    if (target.type === 'boolean') {
      if (raw !== 'true' && raw !== 'false') throw new TypeError(`options.${key} of the ${structure} must be true or false, got "${raw}"`);
      options[key] = raw === 'true';
    } else if (target.type === 'integer' || target.type === 'number') {
      const value = Number(raw);
      if (raw.trim() === '' || Number.isNaN(value)) throw new TypeError(`options.${key} of the ${structure} must be a number, got "${raw}"`);
      options[key] = value;
    } else options[key] = raw;
  }
  return normalizeConfig({ structure, options });
}

export interface Preset {
  id: string;
  title: { en: string; ru: string };
  configs: LabConfig[];
}

/** Values of an integer or number option for a sweep: powers of two within its range, at most seven. */
function sweepValues(spec: OptionSpec): (number | string | boolean)[] {
  if (spec.type === 'enum') return [...spec.values];
  if (spec.type === 'boolean') return [false, true];
  const candidates = spec.type === 'integer' ? [1, 2, 4, 8, 16, 32, 64] : [0.25, 0.5, 1, 2, 4, 8, 16];
  return candidates.filter((v) => (spec.type === 'number' && spec.minExclusive ? v > spec.min : v >= spec.min) && v <= spec.max);
}

function sweep(structure: string, option: string): LabConfig[] {
  const spec = LAB_STRUCTURES[structure].schema[option] as OptionSpec;
  return sweepValues(spec).map((value) => normalizeConfig({ structure, options: { [option]: value } }));
}

/**
 * The presets, generated from the schemas: all structures at their defaults;
 * the builders of each structure that has a builder (or strategy) option;
 * float32 against float64 and watertight against fast for every structure
 * with a `precision` or `triangleTest` option; leaf size and lambda sweeps;
 * the on-demand BVH against its full tree.
 */
export function labPresets(): Preset[] {
  const presets: Preset[] = [{
    id: 'all', title: { en: 'All structures at their defaults', ru: 'Все структуры по умолчанию' },
    configs: LAB_STRUCTURE_NAMES.map((structure) => ({ structure, options: {} })),
  }];
  const title = (s: string) => LAB_STRUCTURES[s].title;
  for (const s of LAB_STRUCTURE_NAMES) {
    for (const [name, spec] of optionSpecs(s)) {
      if (spec.type === 'enum' && (name === 'builder' || name === 'strategy')) {
        presets.push({ id: `builders-${s}`, title: { en: `Builders of the ${title(s).en} (${name})`, ru: `Способы построения: ${title(s).ru} (${name})` }, configs: sweep(s, name) });
      }
    }
  }
  const across = (option: string) => LAB_STRUCTURE_NAMES.filter((s) => optionSpecs(s).some(([n]) => n === option)).flatMap((s) => sweep(s, option));
  const precision = across('precision');
  if (precision.length) presets.push({ id: 'precision', title: { en: 'float32 against float64 (every structure with precision)', ru: 'float32 против float64 (все структуры с precision)' }, configs: precision });
  const test = across('triangleTest');
  if (test.length) presets.push({ id: 'triangle-test', title: { en: 'Watertight against fast triangle test', ru: 'Водонепроницаемый тест треугольника против быстрого' }, configs: test });
  for (const s of LAB_STRUCTURE_NAMES) {
    for (const [name, spec] of optionSpecs(s)) {
      if (name === 'leafSize' && spec.type === 'integer') {
        presets.push({ id: `leaf-${s}`, title: { en: `Leaf size sweep: ${title(s).en}`, ru: `Размер листа: ${title(s).ru}` }, configs: sweep(s, name) });
      }
      if (name === 'lambda' && spec.type === 'number') {
        presets.push({ id: `lambda-${s}`, title: { en: `λ sweep: ${title(s).en}`, ru: `Перебор λ: ${title(s).ru}` }, configs: sweep(s, name) });
      }
    }
  }
  const onDemand: LabConfig[] = [{ structure: 'bvh-lazy', options: {} }, normalizeConfig({ structure: 'bvh-lazy', options: { eager: true } })];
  if (LAB_STRUCTURES.bvh) onDemand.push({ structure: 'bvh', options: {} });
  presets.push({ id: 'on-demand', title: { en: 'Built on demand against the full tree', ru: 'По требованию против полного дерева' }, configs: onDemand });
  return presets;
}
