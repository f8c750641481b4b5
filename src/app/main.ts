/**
 * The shell: reads the hash, mounts one page, and disposes it on the next
 * route change (freeing timers, listeners and WebGL contexts). Only the home
 * page is in the first chunk: every other page, the deck and the widgets a
 * slide shows are loaded when opened (one chunk a page), so a 2D page never
 * downloads three.js and the first picture comes sooner.
 */
import 'katex/dist/katex.min.css';
import 'highlight.js/styles/github-dark.css';
import './styles.css';
import { el } from '../views/base/dom';
import { lang, onLangChange, setLang, t } from '../views/base/i18n';
import { parseHash } from './router';
import { homePage } from './pages/home';
import { STRUCTURES } from './pages/structures';
import { hasOwnChunk, loadWidgets } from '../views/widget';
import type { Page } from './pages/page';

const app = document.getElementById('app')!;
const noticeBox = document.getElementById('notices')!;
// The first tab stop: past the dozen links of the bar straight to the page (a hash link would be a route).
const skipLink = el('a', { class: 'skip-link', href: '#app', 'data-testid': 'skip-link' });
skipLink.addEventListener('click', (event) => { event.preventDefault(); app.tabIndex = -1; app.focus(); });
document.body.prepend(skipLink);
let current: Page | null = null;
/** Counts route changes: a page that finishes loading after the next change is thrown away. */
let routeNumber = 0;

function notice(text: string): void {
  const close = el('button', { type: 'button', 'aria-label': t('Dismiss', 'Закрыть') }, '×');
  const item = el('div', { class: 'notice', 'data-testid': 'notice' }, el('span', {}, text), close);
  close.addEventListener('click', () => item.remove());
  noticeBox.append(item);
}

async function route(): Promise<void> {
  const mine = ++routeNumber;
  current?.dispose();
  current = null;
  noticeBox.replaceChildren();
  const { segments, params } = parseHash(window.location.hash);
  renderNav(segments[0] ?? '');
  // The old page goes at once; a page still loading says so (in its language).
  app.replaceChildren(el('p', { class: 'page-loading', role: 'status' }, t('Loading…', 'Загрузка…')));
  let page: Page;
  try {
    page = await pageFor(segments, params);
  } catch (error) {
    // A page that cannot start (or whose chunk cannot load) says why and leaves the app usable.
    console.warn(error);
    if (mine !== routeNumber) return;
    notice(t(`This page could not open: ${(error as Error).message}`, `Страница не открылась: ${(error as Error).message}`));
    page = homePage();
  }
  if (mine !== routeNumber) {
    page.dispose();
    return;
  }
  current = page;
  app.replaceChildren(page.element);
  window.scrollTo(0, 0);
}

async function pageFor(segments: string[], params: URLSearchParams): Promise<Page> {
  const [first, ...rest] = segments;
  if (first === undefined) return homePage();
  if (first === 'lab') return (await import('./pages/lab')).labPage(params, notice);
  if (first === 'lessons') {
    const [{ deckIndexPage, deckPage }, { lesson }] = await Promise.all([import('./lessons/deck'), import('./lessons/catalog')]);
    if (rest.length === 0) return deckIndexPage();
    // The widgets of every slide of this lesson, so turning a slide never waits; but those that
    // need three.js (a chunk of their own) only for the slide shown, so a 2D slide never loads it.
    const lessonHere = lesson(rest[0] === 'ru' ? 'ru' : 'en', rest[1] ?? '00-applications');
    const slides = lessonHere?.slides ?? [];
    const shown = slides[Number(rest[2]) - 1] ?? slides[0];
    await loadWidgets([...slides.flatMap((s) => s.widgets.map((w) => w.name)).filter((name) => !hasOwnChunk(name)),
      ...(shown?.widgets.map((w) => w.name) ?? [])]);
    return deckPage(rest[0], rest[1] ?? '00-applications', rest[2], notice);
  }
  const structure = STRUCTURES.find((s) => s.id === first);
  if (structure?.load) return (await structure.load())(params, notice);
  if (structure) {
    notice(t(`The ${structure.title.en} page is coming; here is what is ready.`, `Страница «${structure.title.ru}» скоро появится; вот что уже готово.`));
  } else {
    notice(t(`There is no page "${first}"; here is the home page.`, `Страницы «${first}» нет; вот главная.`));
  }
  return homePage();
}

function renderNav(active: string): void {
  skipLink.textContent = t('Skip to content', 'К содержанию');
  const nav = document.getElementById('nav')!;
  nav.replaceChildren(
    ...STRUCTURES.filter((s) => s.load).map((s) => el('a', { href: `#/${s.id}`, class: s.id === active ? 'active' : '' }, s.title[lang()])),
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
window.addEventListener('hashchange', () => void route());
// A language change re-renders the page (the deck moves itself to the other language's slide).
onLangChange(() => { if (!window.location.hash.startsWith('#/lessons/')) void route(); else renderNav('lessons'); });
void route();
