/**
 * The projected window and the presenter window keep each other in step over a
 * BroadcastChannel (same browser, same origin; nothing leaves the machine).
 *
 *   slide  {lang, id, n}           a window turned to a slide: the other follows
 *   step   {lang, id, n, widget, step}  a widget of that slide moved to a step
 *   hello  {}                      a window opened: the others answer with `slide` and their steps
 *
 * Only what a person did is sent: a window that turns or steps because a
 * message told it to says nothing back, so two windows never bounce a
 * position between them (while one plays, the other follows it).
 */
export type DeckMessage =
  | { type: 'slide'; lang: string; id: string; n: number }
  | { type: 'step'; lang: string; id: string; n: number; widget: number; step: number }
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
