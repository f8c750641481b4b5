/**
 * The ready flag: what a test waits for instead of sleeping. Each picture
 * (Canvas2D, ThreeView) carries data-drawn="false" from the moment a draw is
 * asked for until it has drawn at its laid-out size; a widget's root
 * (`.widget[data-widget]`) carries data-ready="true" when no picture inside it
 * is waiting and nothing is being recorded (data-busy), "false" otherwise.
 * Panels and captions are written synchronously, so once the root is ready the
 * whole widget shows the current step.
 */

/** Marks a picture as waiting for a draw (false) or drawn (true), and updates its widget's flag. */
export function markDrawn(picture: HTMLElement, drawn: boolean): void {
  picture.dataset.drawn = String(drawn);
  refreshReady(picture);
}

/** Marks a widget's root as recording (true) or done (false), and updates its flag. */
export function markBusy(root: HTMLElement, busy: boolean): void {
  if (busy) root.dataset.busy = 'true';
  else delete root.dataset.busy;
  refreshReady(root);
}

/** Sets data-ready on the widget around `from` (or `from` itself): true when it is not busy and no picture waits. */
export function refreshReady(from: Element): void {
  const root = from.closest<HTMLElement>('.widget[data-widget]');
  if (!root) return;
  const ready = root.dataset.busy !== 'true' && root.querySelector('[data-drawn="false"]') === null;
  root.dataset.ready = String(ready);
}
