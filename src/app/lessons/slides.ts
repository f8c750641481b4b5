/**
 * Lesson files into slides. A lesson is Markdown; a line holding only `---`
 * (outside a code fence) separates slides; a paragraph starting with `Note:`
 * is the speaker's note; a fenced block ```widget name k=v …``` is a live widget.
 * Pure string work, so Node tests can check every lesson parses.
 */
export interface Slide {
  /** Markdown of the slide without its notes. */
  body: string;
  /** The speaker's notes (Markdown), or ''. */
  notes: string;
  /** The slide's `#` or `##` heading text. */
  title: string;
  widgets: { name: string; params: string }[];
}

export interface Lesson {
  lang: string;
  /** File name without .md, e.g. '08-zorder'. */
  id: string;
  /** The `# ` title of the first slide. */
  title: string;
  slides: Slide[];
}

export function splitSlides(markdown: string): string[] {
  const slides: string[] = [];
  let current: string[] = [];
  let inFence = false;
  for (const line of markdown.replace(/\r\n/g, '\n').split('\n')) {
    if (/^(```|~~~)/.test(line.trim())) inFence = !inFence;
    if (!inFence && line.trim() === '---') {
      slides.push(current.join('\n'));
      current = [];
    } else {
      current.push(line);
    }
  }
  slides.push(current.join('\n'));
  return slides.map((s) => s.trim()).filter((s) => s.length > 0);
}

export function parseSlide(text: string): Slide {
  const lines = text.split('\n');
  const body: string[] = [];
  const notes: string[] = [];
  let inFence = false;
  let inNote = false;
  for (const line of lines) {
    if (/^(```|~~~)/.test(line.trim())) inFence = !inFence;
    // Notes close a slide: from the first `Note:` line on, everything is the speaker's.
    if (!inFence && !inNote && /^Note:/.test(line)) {
      inNote = true;
      notes.push(line.replace(/^Note:\s*/, ''));
      continue;
    }
    (inNote ? notes : body).push(line);
  }
  const widgets: { name: string; params: string }[] = [];
  const fence = /```widget\n([^\n]*)\n```/g;
  for (const match of body.join('\n').matchAll(fence)) {
    const [name, ...rest] = match[1].trim().split(/\s+/);
    widgets.push({ name, params: rest.join(' ') });
  }
  const heading = body.find((l) => /^#{1,2} /.test(l)) ?? '';
  return { body: body.join('\n').trim(), notes: notes.join('\n').trim(), title: heading.replace(/^#{1,2} /, '').trim(), widgets };
}

export function parseLesson(lang: string, id: string, markdown: string): Lesson {
  const slides = splitSlides(markdown).map(parseSlide);
  return { lang, id, title: slides[0]?.title ?? id, slides };
}

/** "a=2 b=3" as URLSearchParams, the form every widget's schema reads. */
export function widgetParams(text: string): URLSearchParams {
  const params = new URLSearchParams();
  for (const pair of text.split(/\s+/).filter(Boolean)) {
    const eq = pair.indexOf('=');
    if (eq > 0) params.set(pair.slice(0, eq), pair.slice(eq + 1));
    else params.set(pair, '1');
  }
  return params;
}

/**
 * A widget block's parameters without the deck's own words, which are not the widget's:
 * `spoiler` marks a widget that gives an answer away (class mode hides it until revealed);
 * `side` lays the widget out beside its picture: the picture on the left, its lead, fields,
 * stepper, caption and exercise on the right, so the picture keeps the slide's height.
 */
export function splitDeckWords(text: string): { params: string; spoiler: boolean; side: boolean } {
  const words = text.split(/\s+/).filter(Boolean);
  const kept = words.filter((w) => w !== 'spoiler' && w !== 'side');
  return { params: kept.join(' '), spoiler: words.includes('spoiler'), side: words.includes('side') };
}
