/**
 * Every string the widgets draw or show has a Russian form: the label tables
 * (src/views/<structure>/strings.ts, read in RU mode with sample arguments) and
 * the names of the drop-downs' choices. Canvas labels cannot be read off the
 * page, so this is where a label that is only in English fails.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { setLang } from '../../src/views/base/i18n';
import { CHOICE_NAMES, choiceName } from '../../src/views/base/choices';
import { KD_STRATEGIES } from '../../src/core/kdtree/options';
import { LAYOUT_NAMES } from '../../src/core/layout/layout';
import { PLANAR_LAYOUTS } from '../../src/core/layout/planar';
import { S as bih } from '../../src/views/bih/strings';
import { S as bvh } from '../../src/views/bvh/strings';
import { S as grid } from '../../src/views/grid/strings';
import { S as kdtree } from '../../src/views/kdtree/strings';
import { S as octree } from '../../src/views/octree/strings';
import { englishWords } from '../helpers/latin-words';

beforeAll(() => setLang('ru'));
afterAll(() => setLang('en'));

/** Every string a table gives: its {en, ru} pairs' Russian, and its functions called with sample arguments (both sides of a flag). */
function strings(table: unknown, path: string, out: { path: string; text: string }[] = []): { path: string; text: string }[] {
  if (typeof table === 'function') {
    const fn = table as (...args: unknown[]) => unknown;
    for (const sample of [1, 0, 'A']) {
      try {
        const text = fn(...Array.from({ length: Math.max(fn.length, 1) }, (_, i) => (typeof sample === 'number' ? sample + i : sample)));
        if (typeof text === 'string') out.push({ path, text });
      } catch {
        // An argument of another kind (an event object): the other samples or the e2e test cover it.
      }
    }
  } else if (table && typeof table === 'object') {
    const entry = table as Record<string, unknown>;
    if (typeof entry.ru === 'string') out.push({ path, text: entry.ru });
    else for (const [key, value] of Object.entries(entry)) strings(value, `${path}.${key}`, out);
  }
  return out;
}

describe('the label tables in Russian', () => {
  for (const [name, table] of Object.entries({ bih, bvh, grid, kdtree, octree })) {
    it(`${name}: no string is only in English`, () => {
      const all = strings(table, name);
      expect(all.length).toBeGreaterThan(20);
      const english = all.flatMap(({ path, text }) => englishWords(text).map((w) => `${path}: "${w}" in «${text}»`));
      expect(english).toEqual([]);
    });
  }
});

describe('the names of the choices', () => {
  it('every choice of the builds and layouts has a Russian name or is an identifier', () => {
    const values = [...KD_STRATEGIES, ...LAYOUT_NAMES, ...PLANAR_LAYOUTS, ...Object.keys(CHOICE_NAMES)];
    const english = values.flatMap((v) => englishWords(choiceName(v)).map((w) => `${v} → ${choiceName(v)} ("${w}")`));
    expect(english).toEqual([]);
  });

  it('a Russian name is not the English word again', () => {
    const same = Object.entries(CHOICE_NAMES).filter(([value, name]) => name.ru === value && englishWords(value).length > 0);
    expect(same).toEqual([]);
  });
});

describe('the checker', () => {
  it('finds English words and lets identifiers, abbreviations and names through', () => {
    expect(englishWords('Обход: tNear < tSplit, стек (B), BVH и SAH, Amanatides и Woo, tMax.x, src/core/kdtree/traverse.ts')).toEqual([]);
    expect(englishWords('seed: 5, front, узел root')).toEqual(['seed', 'front', 'root']);
  });
});
