/**
 * The shell: reads the hash, mounts one page, and disposes it on the next
 * route change (freeing timers, listeners and WebGL contexts).
 */
import 'katex/dist/katex.min.css';
import 'highlight.js/styles/github-dark.css';
import './styles.css';
import { el } from '../views/base/dom';
import { lang, onLangChange, setLang, t } from '../views/base/i18n';
import { parseHash } from './router';
import { homePage } from './pages/home';
import { STRUCTURES } from './pages/structures';
import { deckIndexPage, deckPage } from './lessons/deck';
import { labPage } from './pages/lab';
import type { Page } from './pages/page';

const app = document.getElementById('app')!;
const noticeBox = document.getElementById('notices')!;
let current: Page | null = null;

function notice(text: string): void {
  const close = el('button', { type: 'button', 'aria-label': t('Dismiss', 'Закрыть') }, '×');
  const item = el('div', { class: 'notice', 'data-testid': 'notice' }, el('span', {}, text), close);
  close.addEventListener('click', () => item.remove());
  noticeBox.append(item);
}

function route(): void {
  current?.dispose();
  current = null;
  noticeBox.replaceChildren();
  const { segments, params } = parseHash(window.location.hash);
  try {
    current = pageFor(segments, params);
  } catch (error) {
    // A page that cannot start says why and leaves the app usable.
    console.warn(error);
    notice(t(`This page could not open: ${(error as Error).message}`, `Страница не открылась: ${(error as Error).message}`));
    current = homePage();
  }
  app.replaceChildren(current.element);
  renderNav(segments[0] ?? '');
  window.scrollTo(0, 0);
}

function pageFor(segments: string[], params: URLSearchParams): Page {
  const [first, ...rest] = segments;
  if (first === undefined) return homePage();
  if (first === 'lab') return labPage(params, notice);
  if (first === 'lessons') {
    if (rest.length === 0) return deckIndexPage();
    return deckPage(rest[0], rest[1] ?? '00-applications', rest[2], notice);
  }
  const structure = STRUCTURES.find((s) => s.id === first);
  if (structure?.page) return structure.page(params, notice);
  if (structure) {
    notice(t(`The ${structure.title.en} page is coming; here is what is ready.`, `Страница «${structure.title.ru}» скоро появится; вот что уже готово.`));
  } else {
    notice(t(`There is no page "${first}"; here is the home page.`, `Страницы «${first}» нет; вот главная.`));
  }
  return homePage();
}

function renderNav(active: string): void {
  const nav = document.getElementById('nav')!;
  nav.replaceChildren(
    ...STRUCTURES.filter((s) => s.page).map((s) => el('a', { href: `#/${s.id}`, class: s.id === active ? 'active' : '' }, s.title[lang()])),
    el('a', { href: '#/lab', class: active === 'lab' ? 'active' : '', 'data-testid': 'nav-lab' }, t('Lab', 'Лаборатория')),
    el('a', { href: '#/lessons', class: active === 'lessons' ? 'active' : '' }, t('Lessons', 'Лекция')));
  const switcher = document.getElementById('lang-switch')!;
  switcher.replaceChildren(...(['en', 'ru'] as const).map((code) => {
    const b = el('button', { type: 'button', class: code === lang() ? 'active' : '', 'aria-pressed': code === lang() ? 'true' : 'false', 'data-testid': `lang-${code}` }, code.toUpperCase());
    b.addEventListener('click', () => setLang(code));
    return b;
  }));
}

document.documentElement.lang = lang();
window.addEventListener('hashchange', route);
// A language change re-renders the page (the deck moves itself to the other language's slide).
onLangChange(() => { if (!window.location.hash.startsWith('#/lessons/')) route(); else renderNav('lessons'); });
route();
