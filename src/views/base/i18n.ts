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
