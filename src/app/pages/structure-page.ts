/**
 * A structure page: the lecture's section as parts (tabs), each part one widget
 * driven by the main stepper (arrow keys work page-wide), a 2D / 3D toggle where
 * the part has both, a link to the lesson, and the whole state in the link:
 * `#/<id>?part=<part>&view=2d|3d&<the widget's parameters>&step=<n>`.
 */
import { el } from '../../views/base/dom';
import { t } from '../../views/base/i18n';
import { parseParams, serializeParams, type ParamSchema } from '../../views/base/params';
import { createWidget, loadWidgets, widgetDefinition } from '../../views/widget';
import { formatHash, replaceHash } from '../router';
import type { Page } from './page';

export interface PagePart {
  id: string;
  /** The widget's registered name. */
  widget: string;
  en: string;
  ru: string;
  /** Widget parameters this part starts from (before the link's own), e.g. 'lo2=3&hi2=11'. */
  defaults?: string;
}

export interface StructurePageConfig {
  id: string;
  title: { en: string; ru: string };
  /** The lesson file of this section, e.g. '08-zorder'. */
  lesson: string;
  parts: PagePart[];
  /** Links to related pages shown beside the lesson link, e.g. the layouts page from the kd-tree and the BVH. */
  related?: { page: string; en: string; ru: string }[];
}

export function structurePage(config: StructurePageConfig): (params: URLSearchParams, notes: (text: string) => void) => Promise<Page> {
  return async (params, notes) => {
    // The shown part's widget may be a chunk of its own (one that needs three.js, views/widget.ts).
    const shown = config.parts.find((p) => p.id === params.get('part')) ?? config.parts[0];
    await loadWidgets([shown.widget]);
    return mountStructurePage(config, params, notes);
  };
}

function mountStructurePage(config: StructurePageConfig, params: URLSearchParams, notes: (text: string) => void): Page {
  const PARTS = config.parts;
  const PAGE_SCHEMA = {
    part: { kind: 'enum', default: PARTS[0].id, values: PARTS.map((p) => p.id) },
    view: { kind: 'enum', default: '2d', values: ['2d', '3d'] },
  } satisfies ParamSchema;
  // The page's own parameters first; the rest belong to the part's widget.
  const own = new URLSearchParams();
  const rest = new URLSearchParams();
  for (const [k, v] of params) (k in PAGE_SCHEMA ? own : rest).set(k, v);
  const parsed = parseParams(PAGE_SCHEMA, own);
  parsed.notes.forEach(notes);
  const part = PARTS.find((p) => p.id === parsed.values.part)!;
  const definition = widgetDefinition(part.widget)!;
  let view = parsed.values.view as '2d' | '3d';
  if (definition.only3d) view = '3d';
  if (view === '3d' && !definition.has3d) {
    notes(t(`"${part.en}" has no 3D view; showing 2D.`, `У части «${part.ru}» нет 3D-вида; показываю 2D.`));
    view = '2d';
  }
  const widgetRaw = new URLSearchParams(part.defaults ?? '');
  for (const [k, v] of rest) widgetRaw.set(k, v);
  let shownStep: number | undefined;
  const link = (values: Record<string, string | number | boolean>) => {
    if (typeof values.step === 'number') shownStep = values.step;
    const pageQuery = serializeParams(PAGE_SCHEMA, { part: part.id, view });
    const widgetQuery = serializeParams(definition.schema, values as never);
    replaceHash(formatHash([config.id], [pageQuery, widgetQuery].filter(Boolean).join('&')));
  };
  const { widget, notes: widgetNotes } = createWidget(part.widget, widgetRaw, { keyboard: 'global', view, onState: link });
  widgetNotes.forEach(notes);
  // A step past the end of the trace shows the last step (the cursor clamps it); the note says so.
  const askedStep = Number(widgetRaw.get('step'));
  if (shownStep !== undefined && Number.isInteger(askedStep) && askedStep > shownStep) {
    notes(t(`Link parameter step=${askedStep} is past the last step; showing the last step, ${shownStep}.`,
      `Параметр ссылки step=${askedStep} больше последнего шага; показан последний шаг, ${shownStep}.`));
  }

  const tabs = el('nav', { class: 'tabs', 'aria-label': t('Parts of the section', 'Части раздела') },
    ...PARTS.map((p) => el('a', {
      href: formatHash([config.id], serializeParams(PAGE_SCHEMA, { part: p.id, view })),
      class: p.id === part.id ? 'tab active' : 'tab',
      'aria-current': p.id === part.id ? 'page' : undefined,
      'data-testid': `tab-${p.id}`,
    }, t(p.en, p.ru))));
  const toggle = el('div', { class: 'view-toggle', role: 'group', 'aria-label': t('2D or 3D', '2D или 3D') },
    ...(['2d', '3d'] as const).map((v) => el('a', {
      href: formatHash([config.id], serializeParams(PAGE_SCHEMA, { part: part.id, view: v })),
      class: v === view ? 'active' : '',
      'aria-disabled': (v === '3d' && !definition.has3d) || (v === '2d' && definition.only3d) ? 'true' : undefined,
      'data-testid': `view-${v}`,
    }, v.toUpperCase())));
  const element = el('section', { class: 'page structure-page' },
    el('div', { class: 'page-head' },
      el('h1', {}, t(config.title.en, config.title.ru)),
      toggle,
      ...(config.related ?? []).map((r) => el('a', { class: 'lesson-link', href: formatHash([r.page]), 'data-testid': `related-${r.page}` }, t(r.en, r.ru))),
      el('a', { class: 'lesson-link', href: formatHash(['lessons', t('en', 'ru'), config.lesson, '1']) }, t('Lesson →', 'Урок →'))),
    tabs,
    el('h2', { class: 'part-title' }, t(definition.title.en, definition.title.ru)),
    widget.element);
  const unfit = fitStage(element);
  return { element, dispose: () => { unfit(); widget.dispose(); } };
}

/**
 * The projector layout (styles.css, "Page layout"): sizes the pictures of a stepped part so that
 * the stepper and its caption end at the bottom of the window, whatever the widget puts above
 * them, by setting --stage-height; again when the window is resized. Returns the unsubscribe.
 */
function fitStage(page: HTMLElement): () => void {
  const MIN = 220, MAX = 1100, MARGIN = 12;
  let frame = 0;
  const fit = () => {
    frame = 0;
    const picture = page.querySelector<HTMLElement>('.widget .canvas-wrap');
    const stepper = page.querySelector<HTMLElement>('.widget .stepper');
    if (!picture || !stepper || !page.isConnected) return;
    const spare = window.innerHeight - MARGIN - (stepper.getBoundingClientRect().bottom + window.scrollY);
    const height = Math.round(Math.min(MAX, Math.max(MIN, picture.getBoundingClientRect().height + spare)));
    page.style.setProperty('--stage-height', `${height}px`);
  };
  const request = () => { if (!frame) frame = requestAnimationFrame(fit); };
  request();
  window.addEventListener('resize', request);
  return () => { cancelAnimationFrame(frame); window.removeEventListener('resize', request); };
}
