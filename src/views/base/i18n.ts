/**
 * The interface language (English or Russian), remembered in localStorage.
 * Labels are written inline as t('English', 'Русский') so each string and its
 * translation stay side by side in the code.
 */
export type Lang = 'en' | 'ru';

const KEY = 'spl.lang';
const listeners = new Set<(lang: Lang) => void>();

function stored(): Lang {
  try {
    return localStorage.getItem(KEY) === 'ru' ? 'ru' : 'en';
  } catch {
    return 'en';
  }
}

let current: Lang = typeof localStorage === 'undefined' ? 'en' : stored();

export function lang(): Lang {
  return current;
}

export function setLang(next: Lang): void {
  if (next === current) return;
  current = next;
  try {
    localStorage.setItem(KEY, next);
  } catch {
    // Private mode: the choice lasts for this page only.
  }
  // (No document in the unit tests, which read the label tables in both languages.)
  if (typeof document !== 'undefined') document.documentElement.lang = next;
  for (const fn of listeners) fn(next);
}

/** Calls fn on every language change; returns the unsubscribe function. */
export function onLangChange(fn: (lang: Lang) => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

export function t(en: string, ru: string): string {
  return current === 'ru' ? ru : en;
}

const formats = new Map<string, Intl.NumberFormat>();

/**
 * A measured number as a reader of the interface language writes it: in
 * Russian the decimal comma and a thin space between thousands (0,25; 12 345),
 * in English the point and commas (0.25; 12,345). `digits` fixes the number of
 * decimals, as toFixed does. Values that stand for code (t, coordinates in the
 * state panels) keep toFixed: they match what the code prints.
 */
export function formatNumber(x: number, digits = 0): string {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? '—' : x > 0 ? '∞' : '−∞';
  const key = `${current}:${digits}`;
  let format = formats.get(key);
  if (!format) {
    format = new Intl.NumberFormat(current === 'ru' ? 'ru-RU' : 'en-US', { minimumFractionDigits: digits, maximumFractionDigits: digits });
    formats.set(key, format);
  }
  return format.format(x);
}
