/**
 * The stepper controls every steppable widget reuses: to start, back, play/pause,
 * forward, to end, a scrub slider, the speed, the position "12 / 57" and the
 * current step's caption. Keys: left/right arrows step, space plays, Home/End.
 *
 * Event jumps: a widget that says what kind each of its events is (events(),
 * kinds in kit/events.ts) gets a "previous / next" pair of buttons for each kind
 * its trace has, a key for each (P: next push, Shift+P: the previous one, ...),
 * and marks on the slider where those events are. A 1700-step trace is then a
 * few key presses from its next leaf.
 *
 * Accessibility: the stepper is a named group, the caption a polite live region
 * (a screen reader reads each new step), and under prefers-reduced-motion Play
 * starts at one step a second (faster speeds stay a choice in the list).
 *
 * keyboard 'global' listens on the document (the main stepper of a structure
 * page); 'focus' only while focus is inside `root` (widgets inside a slide, where
 * the arrows otherwise turn the slides).
 */
import type { Cursor } from '../base/cursor';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { EVENT_KINDS, keyOf, type EventKind } from '../kit/events';

export interface StepperOptions {
  keyboard: 'global' | 'focus';
  /** Element that receives focus-scoped keys; defaults to the stepper itself. */
  root?: HTMLElement;
}

const SPEEDS = [1, 2, 4, 8, 16, 32, 64];

/** True when the reader asked the system for less motion. */
export function prefersReducedMotion(): boolean {
  return typeof window !== 'undefined' && typeof window.matchMedia === 'function'
    && window.matchMedia('(prefers-reduced-motion: reduce)').matches;
}

/** Inline SVG icons: they look the same on every machine, whatever its fonts. */
const svg = (path: string) => `<svg viewBox="0 0 16 16" width="14" height="14" aria-hidden="true" fill="currentColor">${path}</svg>`;
const ICONS: Record<string, string> = {
  start: svg('<rect x="2" y="3" width="2" height="10"/><path d="M14 3v10L5 8z"/>'),
  back: svg('<path d="M12 3v10L4 8z"/>'),
  play: svg('<path d="M4 2.5v11L13.5 8z"/>'),
  pause: svg('<rect x="3.5" y="3" width="3" height="10"/><rect x="9.5" y="3" width="3" height="10"/>'),
  forward: svg('<path d="M4 3v10l8-5z"/>'),
  end: svg('<path d="M2 3v10l9-5z"/><rect x="12" y="3" width="2" height="10"/>'),
};

const SVG_NS = 'http://www.w3.org/2000/svg';

export class Stepper {
  readonly element: HTMLElement;
  private readonly slider: HTMLInputElement;
  private readonly position: HTMLElement;
  /** The text nodes a step rewrites in place (the position "12 / 57" and the caption). */
  private readonly positionText = document.createTextNode('');
  private readonly captionText = document.createTextNode('');
  private readonly playButton: HTMLButtonElement;
  private readonly captionBox: HTMLElement;
  private readonly jumpRow: HTMLElement;
  private readonly marks: SVGSVGElement;
  private readonly unsubscribe: () => void;
  private readonly keyTarget: HTMLElement | Document;
  private readonly onKey = (event: Event) => this.handleKey(event as KeyboardEvent);
  /** Positions (1..length) of the events of each kind the trace has, ascending. */
  private positions = new Map<EventKind, number[]>();

  constructor(private readonly cursor: Cursor, options: StepperOptions = { keyboard: 'focus' }) {
    const button = (icon: string, title: string, action: () => void, testId: string) => {
      const b = el('button', { type: 'button', title, 'aria-label': title, 'data-testid': testId });
      b.innerHTML = ICONS[icon];
      b.addEventListener('click', action);
      return b;
    };
    if (prefersReducedMotion()) cursor.speed = 1;
    this.playButton = button('play', t('Play / pause (space)', 'Пуск / пауза (пробел)'), () => cursor.toggle(), 'step-play');
    this.slider = el('input', { type: 'range', min: 0, max: 0, value: 0, 'aria-label': t('Scrub the timeline', 'Прокрутка по шагам'), 'data-testid': 'step-slider' });
    this.slider.addEventListener('input', () => cursor.seek(Number(this.slider.value)));
    this.marks = document.createElementNS(SVG_NS, 'svg');
    this.marks.setAttribute('class', 'step-marks');
    this.marks.setAttribute('aria-hidden', 'true');
    this.marks.setAttribute('preserveAspectRatio', 'none');
    this.marks.setAttribute('data-testid', 'step-marks');
    this.position = el('span', { class: 'step-position', 'data-testid': 'step-position' }, this.positionText);
    const speed = el('select', { title: t('Steps a second', 'Шагов в секунду'), 'aria-label': t('Speed', 'Скорость') });
    for (const s of SPEEDS) speed.append(el('option', { value: s, selected: s === cursor.speed }, `${s}/s`));
    speed.addEventListener('change', () => { cursor.speed = Number(speed.value); });
    this.captionBox = el('div', { class: 'step-caption', 'data-testid': 'step-caption', 'aria-live': 'polite', 'aria-atomic': 'true' }, this.captionText);
    this.jumpRow = el('div', { class: 'step-jumps', role: 'group', 'aria-label': t('Jump to an event', 'Переход к событию'), hidden: true });
    this.element = el('div', {
      class: 'stepper', tabindex: 0, role: 'group', 'aria-label': t('Steps of the trace', 'Шаги трассы'),
      title: t('Keys: ← → step, space plays, Home / End; the letter on a jump button goes to the next event of its kind, with Shift to the previous one',
        'Клавиши: ← → шаг, пробел — пуск, Home / End; буква на кнопке перехода — к следующему событию этого вида, с Shift — к предыдущему'),
    },
    el('div', { class: 'stepper-row' },
      button('start', t('To the start (Home)', 'В начало (Home)'), () => cursor.toStart(), 'step-start'),
      button('back', t('Step back (←)', 'Шаг назад (←)'), () => cursor.step(-1), 'step-back'),
      this.playButton,
      button('forward', t('Step forward (→)', 'Шаг вперёд (→)'), () => cursor.step(1), 'step-forward'),
      button('end', t('To the end (End)', 'В конец (End)'), () => cursor.toEnd(), 'step-end'),
      el('div', { class: 'step-track' }, this.slider, this.marks), this.position, speed,
      // On a wide stepper (a slide) the jumps share the row; on a narrow one they wrap under it.
      this.jumpRow),
    this.captionBox);
    this.keyTarget = options.keyboard === 'global' ? document : (options.root ?? this.element);
    this.keyTarget.addEventListener('keydown', this.onKey);
    this.unsubscribe = cursor.onChange(() => this.update());
    this.update();
  }

  /** The sentence under the controls that says what the current step does. */
  caption(text: string): void {
    setText(this.captionText, text);
  }

  /**
   * The kind of every event of the trace (kinds[i] is event i, shown at position i + 1; null: no kind):
   * the jump buttons and the slider's marks are made again from it. Call it after every new recording.
   */
  events(kinds: readonly (EventKind | null)[]): void {
    this.positions = new Map();
    kinds.forEach((kind, i) => {
      if (kind === null) return;
      const list = this.positions.get(kind) ?? [];
      list.push(i + 1);
      this.positions.set(kind, list);
    });
    this.jumpRow.replaceChildren();
    this.marks.replaceChildren();
    const length = Math.max(1, kinds.length);
    this.marks.setAttribute('viewBox', `0 0 ${length} 1`);
    for (const kind of Object.keys(EVENT_KINDS) as EventKind[]) {
      const at = this.positions.get(kind);
      if (!at) continue;
      const info = EVENT_KINDS[kind], key = keyOf(kind).toUpperCase();
      const jump = (direction: 1 | -1, text: string, title: string, testId: string) => {
        const b = el('button', { type: 'button', class: 'step-jump', title, 'aria-label': title, 'data-testid': testId }, text);
        b.addEventListener('click', () => this.jump(kind, direction));
        return b;
      };
      this.jumpRow.append(el('span', { class: 'step-jump-pair', style: `--kind: ${info.colour}` },
        jump(-1, '◂', t(`Previous ${info.label()} (Shift+${key})`, `Предыдущее: ${info.label()} (Shift+${key})`), `step-prev-${kind}`),
        jump(1, `${info.label()} ▸`, t(`Next ${info.label()} (${key})`, `Следующее: ${info.label()} (${key})`), `step-next-${kind}`),
        el('kbd', { 'aria-hidden': 'true' }, key)));
      const path = document.createElementNS(SVG_NS, 'path');
      // One vertical stroke per event, centred on its position's share of the track.
      path.setAttribute('d', at.map((p) => `M${p - 0.5} 0V1`).join(''));
      path.setAttribute('stroke', info.colour);
      path.setAttribute('stroke-width', '2');
      path.setAttribute('vector-effect', 'non-scaling-stroke');
      path.setAttribute('data-kind', kind);
      this.marks.append(path);
    }
    this.jumpRow.hidden = this.positions.size === 0;
  }

  /** Seeks the next (1) or previous (-1) event of `kind` from the cursor; stays put when there is none. */
  jump(kind: EventKind, direction: 1 | -1): void {
    const at = this.positions.get(kind);
    if (!at) return;
    const here = this.cursor.index;
    const target = direction > 0 ? at.find((p) => p > here) : [...at].reverse().find((p) => p < here);
    if (target !== undefined) this.cursor.seek(target);
  }

  dispose(): void {
    this.unsubscribe();
    this.keyTarget.removeEventListener('keydown', this.onKey);
    this.element.remove();
  }

  /**
   * Shows the cursor: slider, "12 / 57" and the play button. Each is written only when it
   * changes (a step changes two numbers): an equal write, or the button's icon made again,
   * still costs the browser style, layout and paint, on every step.
   */
  private update(): void {
    const max = String(this.cursor.length), value = String(this.cursor.index);
    if (this.slider.max !== max) this.slider.max = max;
    if (this.slider.value !== value) this.slider.value = value;
    setText(this.positionText, `${this.cursor.index} / ${this.cursor.length}`);
    const icon = this.cursor.playing ? 'pause' : 'play';
    if (this.playButton.dataset.icon !== icon) {
      this.playButton.dataset.icon = icon;
      this.playButton.innerHTML = ICONS[icon];
    }
  }

  private handleKey(event: KeyboardEvent): void {
    const target = event.target as HTMLElement | null;
    // Typing in a field must not step the timeline (except in the slider itself).
    if (target && target !== this.slider && /^(INPUT|TEXTAREA|SELECT)$/.test(target.tagName)) return;
    if (target?.isContentEditable) return;
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    let handled = true;
    switch (event.key) {
      case 'ArrowRight': this.cursor.step(1); break;
      case 'ArrowLeft': this.cursor.step(-1); break;
      case ' ': this.cursor.toggle(); break;
      case 'Home': this.cursor.toStart(); break;
      case 'End': this.cursor.toEnd(); break;
      default: handled = this.jumpKey(event);
    }
    if (handled) {
      event.preventDefault();
      event.stopPropagation();
    }
  }

  /** A jump button's letter: the next event of its kind, with Shift the previous one. Only kinds the trace has. */
  private jumpKey(event: KeyboardEvent): boolean {
    const key = event.key.toLowerCase();
    for (const kind of Object.keys(EVENT_KINDS) as EventKind[]) {
      if (keyOf(kind) !== key || !this.positions.has(kind)) continue;
      this.jump(kind, event.shiftKey ? -1 : 1);
      return true;
    }
    return false;
  }
}

/** Writes a text node only when its text changes. */
function setText(node: Text, text: string): void {
  if (node.data !== text) node.data = text;
}
