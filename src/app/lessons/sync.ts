/**
 * The projected window and the presenter window keep each other in step over a
 * BroadcastChannel (same browser, same origin; nothing leaves the machine).
 *
 *   slide  {lang, id, n}           a window turned to a slide: the other follows
 *   step   {lang, id, n, widget, step}  a widget of that slide moved to a step
 *   ray    {lang, id, n, widget, ray}   a widget's ray was dragged, moved by keys or typed (its ray link ox oy oz dx dy dz)
 *   class  {on}                    the projected window's class mode went on or off (the presenter's
 *                                  window then offers "Reveal to the class" on each hidden answer)
 *   reveal {lang, id, n, spoiler}  an answer of that slide (the spoiler-th, in page order) was revealed
 *   hello  {}                      a window opened: the others answer with `slide`, `class`, their steps, rays and reveals
 *
 * Only what a person did is sent: a window that turns or steps because a
 * message told it to says nothing back, so two windows never bounce a
 * position between them (while one plays, the other follows it).
 */
/** A ray as the widgets' link writes it: origin then direction, 2D widgets with oz = dz = 0. */
export type RayLink = [ox: number, oy: number, oz: number, dx: number, dy: number, dz: number];

export type DeckMessage =
  | { type: 'slide'; lang: string; id: string; n: number }
  | { type: 'step'; lang: string; id: string; n: number; widget: number; step: number }
  | { type: 'ray'; lang: string; id: string; n: number; widget: number; ray: RayLink }
  | { type: 'class'; on: boolean }
  | { type: 'reveal'; lang: string; id: string; n: number; spoiler: number }
  | { type: 'hello' };

const CHANNEL = 'spl-deck';

export class DeckChannel {
  private readonly channel: BroadcastChannel | null;

  constructor(onMessage: (message: DeckMessage) => void) {
    // A browser without BroadcastChannel still shows the deck; the windows just do not follow each other.
    this.channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(CHANNEL) : null;
    if (this.channel) this.channel.onmessage = (event: MessageEvent<DeckMessage>) => onMessage(event.data);
  }

  post(message: DeckMessage): void {
    this.channel?.postMessage(message);
  }

  close(): void {
    this.channel?.close();
  }
}

/** The slide a window turned to because a message said so: it does not announce it again. */
let followed: string | null = null;

export function slideKey(lang: string, id: string, n: number): string {
  return `${lang}/${id}/${n}`;
}

/** Remembers that the next page shows `key` on a message's word. */
export function follow(key: string): void {
  followed = key;
}

/** Whether the page now showing `key` came from a message (true once). */
export function arrivedByMessage(key: string): boolean {
  const yes = followed === key;
  followed = null;
  return yes;
}

/**
 * Moves a widget to a step from outside, through its stepper's slider (the
 * `step-slider` range input every Stepper has: its input event seeks the cursor).
 * Returns false for a widget without a stepper. This is the only hook the deck
 * uses, so a widget needs nothing extra to be mirrored.
 */
export function seekWidget(root: HTMLElement, step: number): boolean {
  const slider = root.querySelector<HTMLInputElement>('[data-testid="step-slider"]');
  if (!slider) return false;
  slider.value = String(step);
  slider.dispatchEvent(new Event('input', { bubbles: true }));
  return true;
}

const RAY_NAMES = ['ox', 'oy', 'oz', 'dx', 'dy', 'dz'] as const;

/**
 * A widget's ray from the values it reports (`onState`), or null for a widget without a ray.
 * Rounded as the widget's typed fields show it (4 decimals), so that the ray one window
 * sends and the one the other window reads back from its fields are the same.
 */
export function rayOf(values: Record<string, string | number | boolean>): RayLink | null {
  if (!RAY_NAMES.every((name) => typeof values[name] === 'number')) return null;
  return RAY_NAMES.map((name) => Number((values[name] as number).toFixed(4))) as RayLink;
}

/**
 * Gives a widget a ray from outside, through its typed ray fields (`ray-ox` … `ray-dz`,
 * which every widget with a ray link has: their change event re-records the walk),
 * as seekWidget does through the slider. Returns false for a widget without them.
 */
export function aimWidget(root: HTMLElement, ray: RayLink): boolean {
  const fields = RAY_NAMES.map((name) => root.querySelector<HTMLInputElement>(`[data-testid="ray-${name}"]`));
  if (!fields[0] || !fields[3]) return false;
  fields.forEach((field, i) => { if (field) field.value = String(ray[i]); });
  fields[0].dispatchEvent(new Event('change', { bubbles: true }));
  return true;
}
