/**
 * URL parameters with a schema. A page declares what it reads from the link
 * (`#/zorder?part=curve&order=3&step=12`); a missing parameter takes its default,
 * and a bad or stale one falls back to its default with a note the page shows,
 * so a link never leads to a blank page.
 */
import { t } from './i18n';

export type ParamSpec =
  | { kind: 'int'; default: number; min: number; max: number }
  /** `unset`: what a NaN default stands for in a note ("the default ray's ox"), instead of "NaN". */
  | { kind: 'number'; default: number; min: number; max: number; unset?: { en: string; ru: string } }
  | { kind: 'enum'; default: string; values: readonly string[] }
  | { kind: 'bool'; default: boolean };

export type ParamSchema = Record<string, ParamSpec>;

export type ParamValues<S extends ParamSchema> = {
  [K in keyof S]: S[K] extends { kind: 'int' | 'number' } ? number : S[K] extends { kind: 'bool' } ? boolean : string;
};

export interface ParsedParams<S extends ParamSchema> {
  values: ParamValues<S>;
  /** One sentence for each parameter that was ignored, for the page's notice bar. */
  notes: string[];
}

export function parseParams<S extends ParamSchema>(schema: S, raw: URLSearchParams): ParsedParams<S> {
  const values: Record<string, number | string | boolean> = {};
  const notes: string[] = [];
  for (const [name, spec] of Object.entries(schema)) {
    const text = raw.get(name);
    if (text === null) {
      values[name] = spec.default;
      continue;
    }
    const parsed = parseOne(spec, text);
    if (parsed.ok) {
      values[name] = parsed.value;
    } else {
      values[name] = spec.default;
      const link = `${name}=${JSON.stringify(text)}`;
      const used = usedInstead(spec);
      notes.push(t(`Link parameter ${link} ${parsed.why.en}; using ${used.en} instead.`,
        `Параметр ссылки ${link} ${parsed.why.ru}; вместо него ${used.ru}.`));
    }
  }
  for (const name of raw.keys()) {
    if (!(name in schema)) {
      notes.push(t(`Link parameter "${name}" is not used on this page and was ignored.`,
        `Параметр ссылки «${name}» на этой странице не используется и пропущен.`));
    }
  }
  return { values: values as ParamValues<S>, notes };
}

type Why = { en: string; ru: string };

/** The value a note says is used: the default, or what a NaN default stands for ("the default ray's ox"). */
function usedInstead(spec: ParamSpec): Why {
  if (spec.kind === 'number' && Number.isNaN(spec.default)) {
    return spec.unset ? { en: spec.unset.en, ru: `берётся ${spec.unset.ru}` } : { en: 'the page\'s default', ru: 'берётся значение страницы по умолчанию' };
  }
  const text = String(spec.default);
  return { en: text, ru: `берётся ${text}` };
}

function parseOne(spec: ParamSpec, text: string): { ok: true; value: number | string | boolean } | { ok: false; why: Why } {
  const outside = (min: number, max: number): Why => ({ en: `is outside ${min}..${max}`, ru: `вне диапазона ${min}..${max}` });
  switch (spec.kind) {
    case 'int': {
      if (!/^-?\d+$/.test(text.trim())) return { ok: false, why: { en: 'is not a whole number', ru: '— не целое число' } };
      const n = Number(text);
      if (n < spec.min || n > spec.max) return { ok: false, why: outside(spec.min, spec.max) };
      return { ok: true, value: n };
    }
    case 'number': {
      const n = Number(text);
      // "NaN", "abc" or "" are not numbers at all; "Infinity" is one, but not a finite one.
      if (text.trim() === '' || Number.isNaN(n)) return { ok: false, why: { en: 'is not a number', ru: '— не число' } };
      if (!Number.isFinite(n)) return { ok: false, why: { en: 'is not a finite number', ru: '— не конечное число' } };
      if (n < spec.min || n > spec.max) return { ok: false, why: outside(spec.min, spec.max) };
      return { ok: true, value: n };
    }
    case 'enum':
      return spec.values.includes(text) ? { ok: true, value: text }
        : { ok: false, why: { en: `is not one of ${spec.values.join(', ')}`, ru: `— не одно из ${spec.values.join(', ')}` } };
    case 'bool':
      if (text === '1' || text === 'true') return { ok: true, value: true };
      if (text === '0' || text === 'false') return { ok: true, value: false };
      return { ok: false, why: { en: 'is not 0 or 1', ru: '— не 0 и не 1' } };
  }
}

/** Serialises values, leaving out those equal to their default, so links stay short. */
export function serializeParams<S extends ParamSchema>(schema: S, values: Partial<ParamValues<S>>): string {
  const out = new URLSearchParams();
  for (const [name, spec] of Object.entries(schema)) {
    const v = (values as Record<string, unknown>)[name];
    if (v === undefined || v === spec.default) continue;
    // Rounded numbers keep links short (a dragged ray gives 17-digit coordinates).
    const text = typeof v === 'boolean' ? (v ? '1' : '0') : typeof v === 'number' && spec.kind === 'number' ? String(Number(v.toFixed(4))) : String(v);
    out.set(name, text);
  }
  return out.toString();
}
