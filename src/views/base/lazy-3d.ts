/**
 * A 3D picture that loads when it is shown. three.js is a large chunk of its own
 * (vite.config.ts), so a widget with a 2D and a 3D view imports its 3D half with
 * import() only for the 3D view, and a 2D page never downloads it. Meanwhile the
 * picture's place says "Loading 3D…" and counts as not drawn, so the widget is not
 * ready (base/ready.ts) until the 3D view has taken the place and rendered.
 */
import { el } from './dom';
import { t } from './i18n';
import { markDrawn, refreshReady } from './ready';

export interface Lazy3d {
  /** What the widget lays out where its 3D picture goes: the place, later the picture itself. */
  readonly place: HTMLElement;
  /** The widget was closed: what is still loading opens nothing. */
  cancel(): void;
}

/**
 * Shows "Loading 3D…" in a place `height` pixels tall, loads `load()` (the 3D modules), then
 * `open(loaded)` makes the 3D picture, whose element takes the place. A chunk that cannot load
 * says so in the place, and the widget stops waiting for it.
 */
export function lazy3d<M>(height: number, load: () => Promise<M>, open: (loaded: M) => HTMLElement): Lazy3d {
  const place = el('div', { class: 'canvas-wrap three-wrap loading-3d', role: 'status', style: `height: ${height}px` },
    t('Loading 3D…', 'Загрузка 3D…'));
  markDrawn(place, false);
  let cancelled = false;
  load().then((loaded) => {
    if (cancelled) return;
    const picture = open(loaded);
    place.replaceWith(picture);
    refreshReady(picture);
  }, (error: unknown) => {
    if (cancelled) return;
    place.textContent = t(`The 3D view could not load: ${(error as Error).message}`, `3D-вид не загрузился: ${(error as Error).message}`);
    markDrawn(place, true);
  });
  return { place, cancel: () => { cancelled = true; } };
}
