/**
 * One contract for every structure's options: each structure declares its
 * options once, as a schema (name, type, default, range, what it means), and
 * one validator applies it. The registry exposes the schemas, so the UI's
 * pickers, the lab and the docs are generated from the same table the build
 * checks against.
 *
 * The validator's rules, the same for all structures:
 * - `undefined` or `null` means "all defaults"; anything else that is not a
 *   plain object is a TypeError.
 * - An unknown key is a TypeError that names it, suggests the nearest known
 *   name (a typo), and says which other structure has an option of that name.
 * - A value of the wrong kind (a string for a number) is a TypeError; a value
 *   out of range is a RangeError naming the option, the value and the range.
 * - An alias (BIH's historical `maxLeafSize`) is read as its option; giving
 *   both is an error.
 */
import { describe } from './errors';

interface SpecBase {
  /** What the option means, in one line, in English (docs/options.md, the lab's tooltips). */
  doc: string;
  /** The same in Russian: the lab shows it in RU mode (tests/core/options.test.ts checks every option has one). */
  docRu: string;
  /** How the default reads in docs and pickers: how a scene-dependent default is computed (pbrt's depth rule), or a unit. */
  defaultText?: string;
  /** defaultText in Russian; required wherever defaultText is given (checked by the same test). */
  defaultTextRu?: string;
}

export interface EnumSpec extends SpecBase {
  type: 'enum';
  values: readonly string[];
  default: string;
}

export interface IntegerSpec extends SpecBase {
  type: 'integer';
  min: number;
  max: number;
  /** undefined: the builder picks it from the scene (see defaultText). */
  default: number | undefined;
  /** Only these integers of [min, max] are allowed (the BVH's width: 2 or 4). */
  values?: readonly number[];
}

export interface NumberSpec extends SpecBase {
  type: 'number';
  min: number;
  max: number;
  /** Whether min itself is excluded (a positive number: min 0, exclusive). */
  minExclusive?: boolean;
  default: number | undefined;
}

export interface BooleanSpec extends SpecBase {
  type: 'boolean';
  default: boolean;
}

export interface AliasSpec {
  type: 'alias';
  /** The option this name stands for. */
  of: string;
  doc: string;
  docRu: string;
}

export type OptionSpec = EnumSpec | IntegerSpec | NumberSpec | BooleanSpec;
export type OptionSchema = Readonly<Record<string, OptionSpec | AliasSpec>>;

/** The options after validation: every option of the schema, defaults filled in (undefined: scene-dependent). */
export type ResolvedOptions = Record<string, string | number | boolean | undefined>;

/** Every registered structure's schema, for "did you mean" across structures. Filled by the registry. */
const knownSchemas = new Map<string, OptionSchema>();

/** Makes `schema` known under `structure`, so other structures' validators can point to it. */
export function registerSchema(structure: string, schema: OptionSchema): void {
  knownSchemas.set(structure, schema);
}

/** Levenshtein distance, for the typo suggestion (names are short: the quadratic table is fine). */
function editDistance(a: string, b: string): number {
  const row = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    let diagonal = row[0];
    row[0] = i;
    for (let j = 1; j <= b.length; j++) {
      const above = row[j];
      row[j] = Math.min(row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] === b[j - 1] ? 0 : 1));
      diagonal = above;
    }
  }
  return row[b.length];
}

function unknownOption(structure: string, schema: OptionSchema, key: string): TypeError {
  const names = Object.keys(schema);
  let message = `options.${key} is not a ${structure} option`;
  // A typo: the nearest name, if it is close (case differences count as nothing).
  let best = '', bestDistance = Infinity;
  for (const name of names) {
    const d = editDistance(key.toLowerCase(), name.toLowerCase());
    if (d < bestDistance) { best = name; bestDistance = d; }
  }
  if (bestDistance <= Math.max(1, Math.floor(key.length / 4))) message += `. Did you mean ${best}?`;
  else {
    // Another structure's name for something: say whose it is.
    const owners = [...knownSchemas].filter(([name, s]) => name !== structure && key in s).map(([name]) => name);
    if (owners.length > 0) message += ` (it is an option of ${owners.join(', ')})`;
  }
  return new TypeError(`${message}. The ${structure} options are: ${names.join(', ')}`);
}

function checkValue(structure: string, name: string, spec: OptionSpec, value: unknown): string | number | boolean {
  const arg = `options.${name}`;
  switch (spec.type) {
    case 'enum':
      if (typeof value !== 'string' || !spec.values.includes(value)) {
        const err = typeof value === 'string' ? RangeError : TypeError;
        throw new err(`${arg} of the ${structure} must be one of ${spec.values.map((v) => `'${v}'`).join(', ')}, got ${describe(value)}`);
      }
      return value;
    case 'boolean':
      if (typeof value !== 'boolean') throw new TypeError(`${arg} of the ${structure} must be true or false, got ${describe(value)}`);
      return value;
    case 'integer':
      if (typeof value !== 'number') throw new TypeError(`${arg} of the ${structure} must be a number, got ${describe(value)}`);
      if (!Number.isInteger(value) || value < spec.min || value > spec.max) {
        throw new RangeError(`${arg} of the ${structure} must be an integer from ${spec.min} to ${spec.max}, got ${describe(value)}`);
      }
      if (spec.values && !spec.values.includes(value)) {
        throw new RangeError(`${arg} of the ${structure} must be ${spec.values.join(' or ')}, got ${describe(value)}`);
      }
      return value;
    case 'number': {
      if (typeof value !== 'number') throw new TypeError(`${arg} of the ${structure} must be a number, got ${describe(value)}`);
      const low = spec.minExclusive ? value <= spec.min : value < spec.min;
      if (Number.isNaN(value) || low || value > spec.max) {
        const range = `${spec.minExclusive ? 'greater than' : 'from'} ${spec.min}${spec.max === Infinity ? '' : ` ${spec.minExclusive ? 'and at most' : 'to'} ${spec.max}`}`;
        throw new RangeError(`${arg} of the ${structure} must be a number ${range}, got ${describe(value)}`);
      }
      return value;
    }
  }
}

/**
 * Validates `options` against `schema` and returns every option with its
 * default filled in. `structure` names the structure in messages ("bvh").
 */
export function resolveOptions(structure: string, schema: OptionSchema, options: unknown): ResolvedOptions {
  if (options !== undefined && options !== null) {
    const proto = typeof options === 'object' ? Object.getPrototypeOf(options) : undefined;
    if (typeof options !== 'object' || Array.isArray(options) || (proto !== Object.prototype && proto !== null)) {
      throw new TypeError(`options of the ${structure} must be a plain object such as { leafSize: 4 }, got ${Array.isArray(options) ? 'an array' : describe(options)}`);
    }
  }
  const given = (options ?? {}) as Record<string, unknown>;
  const out: ResolvedOptions = {};
  const seen = new Map<string, string>();
  for (const key of Object.keys(given)) {
    const spec = schema[key];
    if (spec === undefined) throw unknownOption(structure, schema, key);
    if (given[key] === undefined) continue; // { leafSize: undefined } is the default, as in a spread of optional fields
    const name = spec.type === 'alias' ? spec.of : key;
    const target = schema[name];
    if (target === undefined || target.type === 'alias') throw new Error(`schema of ${structure}: ${key} is an alias of the unknown option ${name}`);
    if (seen.has(name)) throw new TypeError(`options.${key} and options.${seen.get(name)} of the ${structure} are the same option: give one`);
    seen.set(name, key);
    out[name] = checkValue(structure, key, target, given[key]);
  }
  for (const [name, spec] of Object.entries(schema)) {
    if (spec.type !== 'alias' && !(name in out)) out[name] = spec.default;
  }
  return out;
}

/** The schema as rows for docs and pickers: name, type, default, range, meaning (aliases last). */
export function schemaRows(schema: OptionSchema): { name: string; type: string; default: string; range: string; doc: string }[] {
  const rows = Object.entries(schema).map(([name, spec]) => {
    if (spec.type === 'alias') return { name, type: 'alias', default: '', range: `same as ${spec.of}`, doc: spec.doc };
    const def = spec.defaultText ?? (spec.default === undefined ? 'from the scene' : typeof spec.default === 'string' ? `'${spec.default}'` : String(spec.default));
    const range = spec.type === 'enum' ? spec.values.map((v) => `'${v}'`).join(' \\| ')
      : spec.type === 'boolean' ? 'true \\| false'
        : spec.type === 'integer' && spec.values ? spec.values.join(' \\| ')
        : `${spec.type === 'number' && spec.minExclusive ? '(' : '['}${spec.min} .. ${spec.max}]`;
    return { name, type: spec.type, default: def, range, doc: spec.doc };
  });
  return rows.sort((a, b) => Number(a.type === 'alias') - Number(b.type === 'alias'));
}

/** The default build budget of every structure: 256 MiB. */
export const DEFAULT_MAX_BYTES = 256 * 1024 * 1024;

/** The `maxBytes` option as every structure declares it. */
export const MAX_BYTES_SPEC: NumberSpec = {
  type: 'number', min: 0, minExclusive: true, max: Infinity, default: DEFAULT_MAX_BYTES, defaultText: '256 MiB', defaultTextRu: '256 МиБ',
  doc: 'the build budget in bytes: everything the build allocates (the structure, its queues and temporaries); past it the build stops with a RangeError',
  docRu: 'бюджет построения в байтах: всё, что выделяет построение (сама структура, её очереди и временные массивы); сверх него построение останавливается с RangeError',
};

/** The `precision` option of the structures that store boxes or planes. */
export const PRECISION_SPEC: EnumSpec = {
  type: 'enum', values: ['float32', 'float64'], default: 'float32',
  doc: "storage of node bounds or planes: 'float32' (half the memory, rounded outwards) or 'float64'",
  docRu: "хранение границ узлов или плоскостей: 'float32' (вдвое меньше памяти, округление наружу) или 'float64'",
};

/** The `triangleTest` option of every structure: the trade of exactness against speed that the lab measures. */
export const TRIANGLE_TEST_SPEC: EnumSpec = {
  type: 'enum', values: ['watertight', 'fast'], default: 'watertight',
  doc: "the ray/triangle test: 'watertight' (Woop, Benthin, Wald 2013: a ray through a shared edge never slips between two triangles) or 'fast' (Möller & Trumbore 1997: cheaper, but rays through edges can pass through a closed mesh)",
  docRu: "тест луча с треугольником: 'watertight' (Woop, Benthin, Wald 2013: луч через общее ребро никогда не проскочит между двумя треугольниками) или 'fast' (Möller & Trumbore 1997: дешевле, но лучи через рёбра могут пройти сквозь замкнутую сетку)",
};
