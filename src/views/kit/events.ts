/**
 * Event kinds: the few kinds of step a student wants to jump to in a long trace
 * ("the next push", "the next leaf", "the next cull"). The stepper shows a
 * "previous / next" pair of buttons for each kind the trace has, a key for each,
 * and a mark on the slider where each event of the kind is.
 *
 * The core's step names (`// @step push-far`) map to kinds here, once for every
 * widget: a widget passes its events' step names through `kindOfStep`, or its
 * own map when a name means something else in its structure.
 */
import { t } from '../base/i18n';

export type EventKind = 'push' | 'pop' | 'leaf' | 'hit' | 'split' | 'node' | 'cell' | 'cull' | 'accept' | 'draw';

export interface EventKindInfo {
  /** The kind's name on the buttons: "next push". */
  label: () => string;
  /** The key that jumps to the next event of the kind; with Shift, to the previous one. */
  key: string;
  /** The mark's colour on the slider. */
  colour: string;
}

/** The kinds in the order their buttons appear. Keys are one letter each, none of them a stepper key. */
export const EVENT_KINDS: Record<EventKind, EventKindInfo> = {
  push: { label: () => t('push', 'в стек'), key: 'p', colour: '#e0a030' },
  pop: { label: () => t('pop', 'из стека'), key: 'o', colour: '#c070e0' },
  node: { label: () => t('node', 'узел'), key: 'n', colour: '#5aa0ff' },
  split: { label: () => t('split', 'разрез'), key: 's', colour: '#ff8a5a' },
  cell: { label: () => t('cell', 'ячейка'), key: 'c', colour: '#5ad0c0' },
  leaf: { label: () => t('leaf', 'лист'), key: 'l', colour: '#60c060' },
  cull: { label: () => t('cull', 'отсечение'), key: 'x', colour: '#ff6060' },
  accept: { label: () => t('accept', 'принят'), key: 'a', colour: '#80d080' },
  draw: { label: () => t('draw', 'рисование'), key: 'd', colour: '#d0d060' },
  hit: { label: () => t('hit', 'попадание'), key: 'h', colour: '#ff4080' },
};

/**
 * Inside the lesson deck, S, N and C are the deck's own keys (presenter window, notes, class
 * mode), even while a widget has the keys: there these kinds jump with another letter.
 * The deck counts itself in with `enterDeck()` (a counter, as one deck page is made before the last is gone).
 */
const DECK_KEYS: Partial<Record<EventKind, string>> = { node: 'e', split: 't', cell: 'g' };
let decksOpen = 0;

/** Called by the deck while it is shown; the function it returns leaves. */
export function enterDeck(): () => void {
  decksOpen++;
  let left = false;
  return () => { if (!left) { left = true; decksOpen--; } };
}

/** The letter that jumps to the next event of `kind` here (in a deck: S, N and C stay the deck's). */
export function keyOf(kind: EventKind): string {
  return (decksOpen > 0 ? DECK_KEYS[kind] : undefined) ?? EVENT_KINDS[kind].key;
}

/** The core's step names, shared by most structures, and the kind each is. */
const STEP_KINDS: Record<string, EventKind> = {
  'push': 'push', 'push-far': 'push',
  'pop': 'pop',
  'leaf-test': 'leaf', 'leaf': 'leaf', 'leaf-scan': 'leaf', 'leaf4': 'leaf',
  'hit': 'hit', 'hit-found': 'hit',
  'split': 'split', 'radix-split': 'split',
  'visit-cell': 'cell',
  'enter-node': 'node', 'choose-splitter': 'node', 'node': 'node',
  'cull': 'cull', 'node-culled': 'cull', 'outside': 'cull',
  'accept': 'accept', 'node-visible': 'accept', 'inside': 'accept',
  'draw': 'draw', 'draw-triangle': 'draw',
};

/** The kind of a core step name (null: a step nobody jumps to), looked up in `extra` first. */
export function kindOfStep(step: string, extra: Partial<Record<string, EventKind | null>> = {}): EventKind | null {
  if (step in extra) return extra[step] ?? null;
  return STEP_KINDS[step] ?? null;
}

/** The kinds of a trace of events with a `step` name (the usual shape of a core trace). */
export function kindsOfSteps(events: readonly { step: string }[], extra?: Partial<Record<string, EventKind | null>>): (EventKind | null)[] {
  return events.map((e) => kindOfStep(e.step, extra));
}
