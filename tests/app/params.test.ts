import { describe, expect, it } from 'vitest';
import { parseParams, serializeParams } from '../../src/views/base/params';

const schema = {
  part: { kind: 'enum', default: 'riddle', values: ['riddle', 'curves'] },
  order: { kind: 'int', default: 3, min: 1, max: 6 },
  big: { kind: 'bool', default: false },
} as const;

describe('link parameters', () => {
  it('take defaults when missing and values when valid', () => {
    expect(parseParams(schema, new URLSearchParams('')).values).toEqual({ part: 'riddle', order: 3, big: false });
    expect(parseParams(schema, new URLSearchParams('part=curves&order=5&big=1'))).toEqual({ values: { part: 'curves', order: 5, big: true }, notes: [] });
  });

  it('fall back to the default with a note for bad or stale values', () => {
    const { values, notes } = parseParams(schema, new URLSearchParams('part=bogus&order=9&big=maybe&old=1'));
    expect(values).toEqual({ part: 'riddle', order: 3, big: false });
    expect(notes).toEqual([
      'Link parameter part="bogus" is not one of riddle, curves; using riddle instead.',
      'Link parameter order="9" is outside 1..6; using 3 instead.',
      'Link parameter big="maybe" is not 0 or 1; using false instead.',
      'Link parameter "old" is not used on this page and was ignored.',
    ]);
    expect(parseParams(schema, new URLSearchParams('order=2.5')).notes[0]).toMatch(/not a whole number/);
  });

  it('serialise only what differs from the defaults, and round-trip', () => {
    expect(serializeParams(schema, { part: 'riddle', order: 4, big: true })).toBe('order=4&big=1');
    const text = serializeParams(schema, { part: 'curves', order: 6, big: false });
    expect(parseParams(schema, new URLSearchParams(text)).values).toEqual({ part: 'curves', order: 6, big: false });
  });
});

describe('a number whose default stands for "not given" (NaN)', () => {
  const ray = { ox: { kind: 'number', default: NaN, min: -10, max: 10, unset: { en: "the default ray's ox", ru: 'ox луча по умолчанию' } } } as const;
  it('says the value is not a number and what is used instead, never "using NaN"', () => {
    const { values, notes } = parseParams(ray, new URLSearchParams('ox=NaN'));
    expect(values.ox).toBeNaN();
    expect(notes).toEqual(['Link parameter ox="NaN" is not a number; using the default ray\'s ox instead.']);
  });
});

describe('number parameters', () => {
  const s = { ox: { kind: 'number', default: 0.5, min: -10, max: 10 } } as const;
  it('accept finite numbers in range and round them in links', () => {
    expect(parseParams(s, new URLSearchParams('ox=-1.25')).values.ox).toBe(-1.25);
    expect(parseParams(s, new URLSearchParams('ox=NaN')).notes[0]).toBe('Link parameter ox="NaN" is not a number; using 0.5 instead.');
    expect(parseParams(s, new URLSearchParams('ox=Infinity')).notes[0]).toMatch(/not a finite number/);
    expect(parseParams(s, new URLSearchParams('ox=11')).notes[0]).toMatch(/outside -10..10/);
    expect(serializeParams(s, { ox: 0.123456789 })).toBe('ox=0.1235');
  });
});
