/**
 * Fitting a slide to the screen, as reveal.js does for a projector: the slide
 * box is the screen below the deck's bar (CSS), and what is in it is made to
 * fit that box. The pictures (the widgets' canvases, 2D or 3D) give up height
 * and the text shrinks, in tiers: first to half the pictures' height and 90 % of
 * the text's size, then to PICTURE_MIN and READABLE_FIT (85 %: the smallest text
 * the back row of a classroom still reads at 720p). A slide that needs more is too
 * crowded: as a last resort its text goes down to FONT_MIN so that nothing is cut
 * off, and the deck's e2e walk fails on it (split it, or move text to the notes).
 * On a taller screen the pictures grow with it (720 px is the unit).
 *
 * The widgets are not rewritten: a picture is a `.canvas-wrap` whose height its
 * widget set inline, and its canvas follows the wrap's size (ResizeObserver),
 * so setting the wrap's height is all the deck does to it.
 */
const PICTURE_MIN = 150;
/** The smallest text scale (--fit) a slide may need at 1280x720; tests/e2e/deck.test.ts holds every slide to it. */
export const READABLE_FIT = 0.85;
const FONT_MIN = 0.55;
const ROUNDS = 30;

/** How far the slide overflows its box, in CSS pixels (0 when it fits), down and sideways. */
export function overflow(slide: HTMLElement): { down: number; sideways: number } {
  return { down: Math.max(0, slide.scrollHeight - slide.clientHeight), sideways: Math.max(0, slide.scrollWidth - slide.clientWidth) };
}

/** The pictures of a slide with the height their widget gave them (remembered on first sight). */
function pictures(slide: HTMLElement): { wrap: HTMLElement; natural: number }[] {
  return [...slide.querySelectorAll<HTMLElement>('.canvas-wrap')].map((wrap) => {
    wrap.dataset.naturalHeight ??= String(parseFloat(wrap.style.height) || wrap.getBoundingClientRect().height || 420);
    return { wrap, natural: Number(wrap.dataset.naturalHeight) };
  });
}

/** Pictures stacked one above the other share the overflow; side by side ones each lose all of it. */
function rowsOf(items: { wrap: HTMLElement }[]): number {
  return Math.max(1, new Set(items.map(({ wrap }) => Math.round(wrap.getBoundingClientRect().top / 8))).size);
}

/**
 * Fits the slide from scratch (`fresh`: a new slide or a resized screen) or from its
 * current state (content grew: a longer caption); `shrink` false only resets it to
 * its full size (the slide then scrolls, as with the code panels open). Returns whether it fits now;
 * a slide that cannot fit at the smallest sizes is left at them (its box scrolls).
 */
export function fitSlide(slide: HTMLElement, fresh: boolean, shrink = true): boolean {
  const items = pictures(slide);
  if (fresh) {
    const grow = Math.max(1, window.innerHeight / 720);
    slide.style.setProperty('--fit', '1');
    for (const { wrap, natural } of items) wrap.style.height = `${Math.round(natural * grow)}px`;
  }
  let font = Number(slide.style.getPropertyValue('--fit') || 1);
  // Tiers, so that neither the pictures nor the text pay for it all: first down to half the
  // pictures' height and 90 % of the text, then down to the readable floors, then (a crowded slide) further.
  const tiers = shrink ? [[0.5, 0.9], [0, READABLE_FIT], [0, FONT_MIN]] : [];
  for (const [pictureShare, fontFloor] of tiers) {
    // A picture beside taller content (the `side` layout: stepper and exercise to its right)
    // does not set the slide's height: cutting it gains nothing, so it keeps its height and the text pays.
    let picturesHelp = true;
    for (let round = 0; round < ROUNDS; round++) {
      const { down, sideways } = overflow(slide);
      if (down === 0 && sideways === 0) break;
      const floor = (natural: number) => Math.max(PICTURE_MIN, Math.round(natural * pictureShare));
      const tall = items.filter(({ wrap, natural }) => wrap.getBoundingClientRect().height > floor(natural) + 1);
      if (down > 0 && tall.length > 0 && picturesHelp) {
        const cut = Math.ceil(down / rowsOf(tall));
        const before = tall.map(({ wrap }) => wrap.style.height);
        for (const { wrap, natural } of tall) wrap.style.height = `${Math.max(floor(natural), Math.floor(wrap.getBoundingClientRect().height - cut))}px`;
        if (overflow(slide).down >= down) {
          tall.forEach(({ wrap }, i) => { wrap.style.height = before[i]; });
          picturesHelp = false;
        }
      } else if (font > fontFloor) {
        font = Math.max(fontFloor, font * 0.95);
        slide.style.setProperty('--fit', font.toFixed(3));
        picturesHelp = true;
      } else {
        break;
      }
    }
  }
  const fits = overflow(slide).down === 0 && overflow(slide).sideways === 0;
  slide.dataset.fit = fits ? 'fits' : 'overflows';
  return fits;
}
