/**
 * The lesson deck: `#/lessons` lists the sections, `#/lessons/<lang>/<id>/<n>`
 * shows slide n, fitted to the screen (fit.ts) with its widgets in a compact
 * layout: picture, stepper and caption; the code and state panels fold behind
 * the "Code" toggle.
 *
 * Two windows, as with reveal.js: the projected one (what the class sees) and
 * the presenter's, opened with S (`?presenter=1`), which shows the notes, the
 * next slide and a timer beside the same slide. They follow each other's slides
 * and widget steps over a BroadcastChannel (sync.ts). Notes are never on the
 * projected window.
 *
 * Keys: → / PageDown / space and ← / PageUp turn slides, Home / End; a click in
 * a widget gives it the arrows and its jump letters until Esc (keys.ts); S opens
 * the presenter window; C toggles class mode (`?class=1`), which hides the answers
 * on a slide (a widget marked `spoiler`, a paragraph starting "Answer:") behind
 * "Reveal". S, N and C stay the deck's while a widget has the keys: in a deck the
 * widgets jump to the next node, split and cell with E, T and G (kit/events.ts).
 * The EN/RU switch keeps the slide number.
 */
import { el } from '../../views/base/dom';
import { lang, setLang, t, onLangChange } from '../../views/base/i18n';
import { createWidget, type Widget } from '../../views/widget';
import { enterDeck } from '../../views/kit/events';
import { formatHash, parseHash, replaceHash } from '../router';
import { lesson, LECTURE_SECTIONS } from './catalog';
import { fitSlide } from './fit';
import { takeKeysOnClick } from './keys';
import { renderMarkdown } from './render';
import { splitDeckWords, widgetParams, type Slide } from './slides';
import { aimWidget, arrivedByMessage, DeckChannel, follow, rayOf, seekWidget, slideKey, type DeckMessage, type RayLink } from './sync';
import type { Page } from '../pages/page';

export function deckIndexPage(): Page {
  const list = el('ol', { class: 'deck-index' });
  const render = () => {
    list.replaceChildren(...LECTURE_SECTIONS.map((section) => {
      const l = lesson(lang(), section.id);
      const title = lang() === 'ru' ? section.ru : section.en;
      return l
        ? el('li', {}, el('a', { href: formatHash(['lessons', lang(), section.id, '1']) }, title), el('span', { class: 'muted' }, ` — ${l.slides.length} ${t('slides', 'слайдов')}`))
        : el('li', { class: 'coming' }, title, el('span', { class: 'badge' }, t('coming', 'скоро')));
    }));
  };
  render();
  const off = onLangChange(render);
  const element = el('section', { class: 'page deck-home' },
    el('h1', {}, t('Lessons', 'Лекция')),
    el('p', {}, t('The lecture "Spatial partitioning structures" (V. A. Frolov, Graphics & Media Lab, MSU), section by section, with live widgets where the lecture had pictures.',
      'Лекция «Структуры пространственного разбиения» (В. А. Фролов, лаборатория компьютерной графики и мультимедиа ВМК МГУ) по разделам, с живыми виджетами вместо картинок.')),
    el('p', { 'data-testid': 'deck-help' }, t(
      '← → turn the slides. Click a widget to give it the arrow keys (a ring shows it has them); Esc gives them back. S opens the presenter window: the speaker\'s notes, the next slide and a timer, kept in step with this one. The notes are only there, never on the projected slide (N no longer shows them). C is class mode: answers stay hidden until you reveal them, in either window. S, N and C stay the deck\'s while a widget has the keys: there its jumps to the next node, split and cell are E, T and G.',
      '← → листают слайды. Щелчок по виджету отдаёт ему стрелки (рамка показывает, у кого они); Esc возвращает их слайдам. S открывает окно лектора: заметки, следующий слайд и таймер, синхронно с этим окном. Заметки только там, на проецируемом слайде их нет (N их больше не показывает). C — режим занятия: ответы скрыты, пока вы их не откроете (в любом из двух окон). S, N и C остаются за слайдами, даже когда клавиши у виджета: переходы к следующему узлу, разрезу и ячейке там — E, T и G.')),
    list);
  return { element, dispose: off };
}

/** A slide's Markdown as an article, widget slots filled; spoilers (a `spoiler` widget, an "Answer:" paragraph) marked. */
function slideArticle(slide: Slide, onState: (widget: number, values: Record<string, string | number | boolean>) => void): { article: HTMLElement; widgets: Widget[] } {
  const widgets: Widget[] = [];
  const article = el('article', { class: 'slide', 'data-testid': 'slide', tabindex: -1 });
  article.innerHTML = renderMarkdown(slide.body);
  // Widgets one after another (centre beside median) stand side by side, to be compared at a glance.
  for (const slot of article.querySelectorAll<HTMLElement>(':scope > .widget-slot')) {
    const before = slot.previousElementSibling;
    if (before?.classList.contains('widget-slot') || before?.classList.contains('widget-row')) continue;
    const row: HTMLElement[] = [slot];
    for (let next = slot.nextElementSibling; next?.classList.contains('widget-slot'); next = next.nextElementSibling) row.push(next as HTMLElement);
    if (row.length > 1) {
      const box = el('div', { class: 'widget-row' });
      slot.before(box);
      box.append(...row);
    }
  }
  for (const slot of article.querySelectorAll<HTMLElement>('.widget-slot')) {
    const name = slot.dataset.widget ?? '';
    const { params, spoiler, side } = splitDeckWords(slot.dataset.params ?? '');
    if (spoiler) slot.classList.add('spoiler');
    if (side) slot.classList.add('side');
    const index = widgets.length;
    try {
      const { widget, notes: widgetNotes } = createWidget(name, widgetParams(params), {
        keyboard: 'focus', view: name === 'zorder-cube' ? '3d' : '2d',
        onState: (values) => onState(index, values),
      });
      widgets.push(widget);
      slot.append(widget.element);
      for (const note of widgetNotes) slot.prepend(el('p', { class: 'notice-inline' }, note));
    } catch (error) {
      slot.append(el('p', { class: 'notice-inline error' }, (error as Error).message));
    }
  }
  for (const p of article.querySelectorAll<HTMLElement>(':scope > p')) {
    if (/^(Answer|Ответ):/.test(p.textContent ?? '')) p.classList.add('spoiler');
  }
  return { article, widgets };
}

/** The next slide, small: its title and its text, a widget named rather than run. */
function nextPreview(slide: Slide | undefined): HTMLElement {
  const box = el('div', { class: 'next-preview', 'data-testid': 'next-slide' });
  if (!slide) {
    box.append(el('p', { class: 'muted' }, t('This is the last slide.', 'Это последний слайд.')));
    return box;
  }
  box.innerHTML = renderMarkdown(slide.body);
  for (const slot of box.querySelectorAll<HTMLElement>('.widget-slot')) {
    slot.append(el('p', { class: 'muted' }, t(`widget: ${slot.dataset.widget}`, `виджет: ${slot.dataset.widget}`)));
  }
  return box;
}

/** "12:05" since `start` (ms), for the presenter's timer. */
function clock(start: number): string {
  const seconds = Math.max(0, Math.floor((Date.now() - start) / 1000));
  return `${String(Math.floor(seconds / 60)).padStart(2, '0')}:${String(seconds % 60).padStart(2, '0')}`;
}
/** The presenter's timer runs from the moment the presenter window opened, across slides (kept per window). */
let timerStart = Date.now();
/** The presenter's window remembers, across its slides, whether the projected one is in class mode. */
let peerInClassMode = false;

export function deckPage(langCode: string, id: string, slideText: string | undefined, notes: (text: string) => void): Page {
  if (langCode !== 'en' && langCode !== 'ru') {
    notes(t(`There are no lessons in "${langCode}"; showing English.`, `Уроков на языке «${langCode}» нет; показываю английские.`));
    langCode = 'en';
  }
  if (langCode !== lang()) setLang(langCode as 'en' | 'ru');
  const current = lesson(langCode, id);
  if (!current) {
    notes(t(`There is no lesson "${id}" yet; here is the list of lessons.`, `Урока «${id}» пока нет; вот список уроков.`));
    return deckIndexPage();
  }
  let index = Number(slideText ?? '1');
  if (!Number.isInteger(index) || index < 1 || index > current.slides.length) {
    if (slideText !== undefined) notes(t(`Slide ${slideText} does not exist (1..${current.slides.length}); showing slide 1.`, `Слайда ${slideText} нет (1..${current.slides.length}); показываю слайд 1.`));
    index = 1;
  }
  // While the deck is shown, the widgets' jump letters leave S, N and C to it.
  const leaveDeck = enterDeck();
  const flags = parseHash(window.location.hash).params;
  const presenter = flags.get('presenter') === '1';
  let classMode = !presenter && flags.get('class') === '1';
  const query = () => [presenter ? 'presenter=1' : '', classMode ? 'class=1' : ''].filter(Boolean).join('&');
  const hashFor = (l: string, n: number) => formatHash(['lessons', l, id, String(n)], query());
  const key = slideKey(langCode, id, index);

  // The channel: follow the other window's slide, steps, rays and reveals; tell it ours.
  let mounting = true;
  let applying = false;
  const steps = new Map<number, number>();
  const rays = new Map<number, string>();
  const here = (m: { lang: string; id: string; n: number }) => slideKey(m.lang, m.id, m.n) === key;
  const channel = new DeckChannel((message: DeckMessage) => {
    if (message.type === 'hello') {
      channel.post({ type: 'slide', lang: langCode, id, n: index });
      if (!presenter) channel.post({ type: 'class', on: classMode });
      for (const [widget, step] of steps) channel.post({ type: 'step', lang: langCode, id, n: index, widget, step });
      for (const [widget, ray] of rays) channel.post({ type: 'ray', lang: langCode, id, n: index, widget, ray: JSON.parse(ray) as RayLink });
      spoilers.forEach((spoiler, i) => { if (spoiler.classList.contains('revealed')) channel.post({ type: 'reveal', lang: langCode, id, n: index, spoiler: i }); });
    } else if (message.type === 'slide') {
      const other = slideKey(message.lang, message.id, message.n);
      if (other === key) return;
      follow(other);
      window.location.hash = formatHash(['lessons', message.lang, message.id, String(message.n)], query());
    } else if (message.type === 'step' && here(message)) {
      const root = widgets[message.widget]?.element;
      if (!root || steps.get(message.widget) === message.step) return;
      applying = true;
      try { seekWidget(root, message.step); } finally { applying = false; }
    } else if (message.type === 'ray' && here(message)) {
      const root = widgets[message.widget]?.element;
      const ray = JSON.stringify(message.ray);
      if (!root || rays.get(message.widget) === ray) return;
      // Remembered before it is applied: the widget reports it back (perhaps a frame later) and must not send it again.
      rays.set(message.widget, ray);
      applying = true;
      try { aimWidget(root, message.ray); } finally { applying = false; }
    } else if (message.type === 'reveal' && here(message)) {
      reveal(message.spoiler, false);
    } else if (message.type === 'class' && presenter) {
      peerInClassMode = message.on;
      section.classList.toggle('class-peer', message.on);
    }
  });
  const onState = (widget: number, values: Record<string, string | number | boolean>) => {
    const ray = rayOf(values);
    if (ray) {
      const text = JSON.stringify(ray), before = rays.get(widget);
      rays.set(widget, text);
      if (!mounting && !applying && before !== undefined && before !== text) channel.post({ type: 'ray', lang: langCode, id, n: index, widget, ray });
    }
    if (typeof values.step !== 'number') return;
    const step = values.step;
    const before = steps.get(widget);
    steps.set(widget, step);
    if (mounting || applying || before === step) return;
    channel.post({ type: 'step', lang: langCode, id, n: index, widget, step });
  };

  const slide = current.slides[index - 1];
  const { article: content, widgets } = slideArticle(slide, onState);
  mounting = false;
  if (!arrivedByMessage(key)) channel.post({ type: 'slide', lang: langCode, id, n: index });
  if (presenter) channel.post({ type: 'hello' });
  else channel.post({ type: 'class', on: classMode });

  const go = (n: number) => {
    const target = Math.min(current.slides.length, Math.max(1, n));
    if (target !== index) window.location.hash = hashFor(langCode, target);
  };
  const openPresenter = () => {
    if (presenter) return;
    const url = window.location.href.replace(/#.*$/, '') + formatHash(['lessons', langCode, id, String(index)], 'presenter=1');
    window.open(url, 'spl-presenter', 'popup,width=1280,height=800');
  };
  const button = (testId: string, title: string, text: string, action: () => void, extra: Record<string, string | boolean> = {}) => {
    const b = el('button', { type: 'button', 'data-testid': testId, title, ...extra }, text);
    b.addEventListener('click', action);
    return b;
  };
  const section = el('section', { class: `page deck compact${presenter ? ' presenter' : ''}${classMode ? ' class-mode' : ''}${presenter && peerInClassMode ? ' class-peer' : ''}` });
  const hasPanels = content.querySelector('.widget .code-panel, .widget .state-panel') !== null;
  const panelsButton = button('panels-toggle', t('Show or hide the widget\'s code and state panels', 'Показать или скрыть код и состояние виджета'),
    t('Code', 'Код'), () => togglePanels(), { 'aria-pressed': 'false', hidden: !hasPanels });
  const classButton = button('class-toggle', t('Class mode (C): answers stay hidden until revealed', 'Режим занятия (C): ответы скрыты, пока их не откроют'),
    t('Class mode', 'Занятие'), () => toggleClass(), { 'aria-pressed': String(classMode), hidden: presenter });
  const hint = el('span', { class: 'deck-hint', role: 'status', 'data-testid': 'deck-hint' });
  const nav = el('nav', { class: 'deck-nav' },
    el('a', { href: formatHash(['lessons']), class: 'deck-up' }, t('All lessons', 'Все уроки')),
    button('slide-prev', t('Previous slide (←)', 'Предыдущий слайд (←)'), '←', () => go(index - 1), { disabled: index === 1 }),
    el('span', { class: 'slide-number', 'data-testid': 'slide-number' }, `${index} / ${current.slides.length}`),
    button('slide-next', t('Next slide (→)', 'Следующий слайд (→)'), '→', () => go(index + 1), { disabled: index === current.slides.length }),
    presenter ? null : button('presenter-open', t('Open the presenter window: notes, next slide, timer (S)', 'Открыть окно лектора: заметки, следующий слайд, таймер (S)'), t('Presenter', 'Окно лектора'), openPresenter),
    panelsButton, classButton, hint,
    el('span', { class: 'deck-title' }, current.title));

  const togglePanels = () => {
    const open = section.classList.toggle('panels-open');
    panelsButton.setAttribute('aria-pressed', String(open));
    refit(true);
  };
  const toggleClass = () => {
    classMode = !classMode;
    section.classList.toggle('class-mode', classMode);
    classButton.setAttribute('aria-pressed', String(classMode));
    replaceHash(hashFor(langCode, index));
    channel.post({ type: 'class', on: classMode });
  };
  // A spoiler shows a "Reveal" button over itself in class mode; revealed, it stays shown on this slide,
  // in both windows. The presenter's window shows the answers to the lecturer, and, while the projected
  // window is in class mode, a "Reveal to the class" button on each answer the class has not seen yet.
  const spoilers = [...content.querySelectorAll<HTMLElement>('.spoiler')];
  const reveal = (i: number, tell: boolean) => {
    const spoiler = spoilers[i];
    if (!spoiler || spoiler.classList.contains('revealed')) return;
    spoiler.classList.add('revealed');
    spoiler.querySelector(':scope > .reveal')?.remove();
    if (tell) channel.post({ type: 'reveal', lang: langCode, id, n: index, spoiler: i });
  };
  spoilers.forEach((spoiler, i) => {
    spoiler.prepend(presenter
      ? button('reveal', t('Show this answer on the projected window', 'Показать этот ответ в проецируемом окне'), t('Reveal to the class', 'Показать классу'), () => reveal(i, true), { class: 'reveal' })
      : button('reveal', t('Show the answer to the class', 'Показать ответ классу'), t('Reveal', 'Показать ответ'), () => reveal(i, true), { class: 'reveal' }));
  });

  const keyOffs = widgets.map((w) => takeKeysOnClick(w.element, content));
  const onKey = (event: KeyboardEvent) => {
    const target = event.target as HTMLElement | null;
    if (event.ctrlKey || event.metaKey || event.altKey || event.shiftKey && /^Key/.test(event.code)) return;
    if (/^(INPUT|TEXTAREA|SELECT)$/.test(target?.tagName ?? '')) return;
    // Letters by their key's place (event.code), so that S, C and N work with a Russian layout too.
    // They stay the deck's while a widget has the keys: inside a deck its jumps use other letters (kit/events.ts).
    if (event.code === 'KeyS') openPresenter();
    else if (event.code === 'KeyC' && !presenter) toggleClass();
    else if (event.code === 'KeyN' && !presenter) hint.textContent = t('The notes are in the presenter window (S).', 'Заметки — в окне лектора (S).');
    else if (target?.closest('.widget') || target?.tagName === 'BUTTON' && (event.key === ' ' || event.key === 'Enter')) return;
    else if (event.key === 'ArrowRight' || event.key === 'PageDown' || event.key === ' ') go(index + 1);
    else if (event.key === 'ArrowLeft' || event.key === 'PageUp') go(index - 1);
    else if (event.key === 'Home') go(1);
    else if (event.key === 'End') go(current.slides.length);
    else return;
    event.preventDefault();
  };
  document.addEventListener('keydown', onKey);
  // Switching language stays on the same slide of the same lesson.
  const offLang = onLangChange((next) => { window.location.hash = hashFor(next, index); });

  let body: HTMLElement = content;
  let tick: ReturnType<typeof setInterval> | null = null;
  if (presenter) {
    const notesBox = el('section', { class: 'speaker-notes', 'data-testid': 'speaker-notes' });
    notesBox.innerHTML = slide.notes ? renderMarkdown(slide.notes) : `<p>${t('No notes for this slide.', 'У этого слайда нет заметок.')}</p>`;
    const time = el('span', { class: 'presenter-clock', 'data-testid': 'presenter-timer' }, clock(timerStart));
    tick = setInterval(() => { time.textContent = clock(timerStart); }, 1000);
    const reset = button('timer-reset', t('Start the timer again', 'Запустить таймер заново'), t('Reset', 'Сброс'), () => { timerStart = Date.now(); time.textContent = clock(timerStart); });
    const next = current.slides[index];
    body = el('div', { class: 'presenter-grid' }, content,
      el('aside', { class: 'presenter-side' },
        el('div', { class: 'presenter-timer' }, el('span', { class: 'muted' }, t('Time', 'Время')), time, reset),
        el('h3', {}, t('Notes', 'Заметки')), notesBox,
        el('h3', {}, next ? t(`Next: ${next.title}`, `Далее: ${next.title}`) : t('Next', 'Далее')), nextPreview(next)));
  }
  section.append(nav, body);

  // Fit the slide once it is on screen, again when the screen changes size, and when a widget grows.
  document.documentElement.classList.add('deck-screen');
  // With the code panels open the slide scrolls instead: shrinking them to fit would make them unreadable.
  const refit = (fresh: boolean) => fitSlide(content, fresh, !section.classList.contains('panels-open'));
  let lastBox = '';
  const resize = new ResizeObserver(() => {
    const box = `${content.clientWidth}x${content.clientHeight}`;
    refit(box !== lastBox);
    lastBox = box;
  });
  resize.observe(content);
  for (const w of widgets) resize.observe(w.element);

  return {
    element: section,
    dispose() {
      document.removeEventListener('keydown', onKey);
      leaveDeck();
      document.documentElement.classList.remove('deck-screen');
      resize.disconnect();
      if (tick) clearInterval(tick);
      channel.close();
      offLang();
      for (const off of keyOffs) off();
      for (const w of widgets) w.dispose();
    },
  };
}
