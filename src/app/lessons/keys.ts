/**
 * Who has the arrow keys on a slide: the deck (they turn slides) or one widget
 * (they step it). A click anywhere in a widget, its picture or its text as well
 * as its stepper, gives it the keys; Esc gives them back to the deck. The
 * widget with the keys has focus, and CSS draws a ring round it with a label
 * saying so (`.slide .widget:focus-within`).
 *
 * The widgets' Stepper listens for keys on the stepper row only, so a key
 * pressed while focus is elsewhere in the widget (on its root after a click on
 * the picture) is handed to the stepper row as the same key: the arrows, Home,
 * End, space and the jump letters. S, N and C stay the deck's (presenter, notes,
 * class mode) even then: inside a deck those jumps use E, T and G (kit/events.ts).
 */
import { t } from '../../views/base/i18n';

const STEPPER_KEYS = new Set(['ArrowLeft', 'ArrowRight', 'Home', 'End', ' ']);
/** A letter key, which may be a jump (P: next push, Shift+P: the previous one). */
const isLetter = (event: KeyboardEvent) => /^Key[A-Z]$/.test(event.code) && event.key.length === 1;

/** Lets `root` (a widget in a slide) take the keys on a click and give them back to `deck` on Esc. */
export function takeKeysOnClick(root: HTMLElement, deck: HTMLElement): () => void {
  if (!root.hasAttribute('tabindex')) root.tabIndex = -1;
  root.dataset.keysLabel = t('← → and the jump letters step this widget · Esc: back to the slides',
    '← → и буквы переходов шагают этот виджет · Esc: назад к слайдам');
  const onPointer = (event: PointerEvent) => {
    const target = event.target as HTMLElement;
    // A field or a button takes focus itself; anywhere else the widget's root takes it.
    if (target.closest('input, select, textarea, button, a, [tabindex]:not(.widget)')) return;
    root.focus({ preventScroll: true });
  };
  const onKey = (event: KeyboardEvent) => {
    const target = event.target as HTMLElement;
    if (event.key === 'Escape') {
      deck.focus({ preventScroll: true });
      event.preventDefault();
      event.stopPropagation();
      return;
    }
    if (!(STEPPER_KEYS.has(event.key) || isLetter(event)) || target.closest('.stepper') || /^(INPUT|TEXTAREA|SELECT)$/.test(target.tagName)) return;
    const stepper = root.querySelector<HTMLElement>('.stepper');
    if (!stepper) return;
    const copy = new KeyboardEvent('keydown', { key: event.key, code: event.code, shiftKey: event.shiftKey, bubbles: true, cancelable: true });
    stepper.dispatchEvent(copy);
    // A key the stepper took goes no further; one it did not (S, N, C) goes on to the deck.
    if (copy.defaultPrevented) {
      event.preventDefault();
      event.stopPropagation();
    }
  };
  root.addEventListener('pointerdown', onPointer);
  root.addEventListener('keydown', onKey);
  return () => {
    root.removeEventListener('pointerdown', onPointer);
    root.removeEventListener('keydown', onKey);
  };
}
