/**
 * The code panel: the real source file that runs (imported with Vite's `?raw`),
 * highlighted, with the line of the current `// @step name` marker lit and
 * scrolled into view (only when it is not in view already).
 *
 * The lines show as plain text at once and take their colours a moment later
 * (highlighting a long file costs a few hundred milliseconds in a slow browser,
 * which the first picture should not wait for); a file is highlighted once a page.
 */
import hljs from 'highlight.js/lib/core';
import typescript from 'highlight.js/lib/languages/typescript';
import { el } from '../base/dom';
import { t } from '../base/i18n';

hljs.registerLanguage('typescript', typescript);

/** Each source's highlighted lines, made once (several panels and every re-mount show the same files). */
const highlightedLines = new Map<string, string[]>();

function highlightLines(source: string): string[] {
  let lines = highlightedLines.get(source);
  if (!lines) {
    lines = splitHighlightedLines(hljs.highlight(source, { language: 'typescript' }).value);
    highlightedLines.set(source, lines);
  }
  return lines;
}

/**
 * A file a code panel shows: its path, which is core's `*Source` constant (so the
 * name is written once, beside the code), and its text, the same file imported
 * with Vite's `?raw`: `{ path: bihTraverseSource, text: traverseText }`.
 */
export interface SourceFile { path: string; text: string }

/** Line numbers (0-based) of every `// @step name` marker in a source text. */
export function stepLines(source: string): Map<string, number> {
  const lines = new Map<string, number>();
  source.split('\n').forEach((line, i) => {
    for (const match of line.matchAll(/\/\/ @step ([\w-]+)/g)) lines.set(match[1], i);
  });
  return lines;
}

export class CodePanel {
  readonly element: HTMLElement;
  private readonly lineElements: HTMLElement[] = [];
  private readonly markers: Map<string, number>;
  private readonly body: HTMLElement;
  private current = -1;

  constructor(source: string, fileName: string) {
    this.markers = stepLines(source);
    this.body = el('pre', { class: 'code-body hljs' });
    const ready = highlightedLines.get(source);
    source.split('\n').forEach((text, i) => {
      const line = el('span', { class: 'code-line' });
      if (ready) line.innerHTML = ready[i] || ' ';
      else line.textContent = text || ' ';
      this.lineElements.push(line);
      this.body.append(line);
    });
    if (!ready) {
      // Colours after the first paint; the same line elements keep their lit class.
      setTimeout(() => {
        const lines = highlightLines(source);
        this.lineElements.forEach((line, i) => { line.innerHTML = lines[i] || ' '; });
        this.element.dataset.highlighted = 'true';
      }, 0);
    }
    this.element = el('section', { class: 'code-panel', 'aria-label': t(`Source: ${fileName}`, `Исходный код: ${fileName}`) },
      el('header', { class: 'panel-title' }, el('code', {}, fileName)),
      this.body);
    if (ready) this.element.dataset.highlighted = 'true';
  }

  /** Lights the line of step `step` (or none) and scrolls it into the middle of the panel. */
  show(step: string | null): void {
    const line = step === null ? -1 : this.markers.get(step) ?? -1;
    if (line === this.current) return;
    if (this.current >= 0) this.lineElements[this.current].classList.remove('current');
    this.current = line;
    if (line < 0) return;
    this.lineElements[line].classList.add('current');
    // Scroll after layout (the panel may not be in the page yet when the first step shows).
    requestAnimationFrame(() => this.scrollTo(line));
  }

  /**
   * Scrolls inside the panel only (scrollIntoView would scroll the page too), the line in the
   * middle, and only when the line is not well inside the view already: a step to the next
   * line then leaves the code still, for the eye and for the browser (a scroll repaints the
   * panel). All the layout is read first and written once, so the browser lays out once.
   */
  private scrollTo(line: number): void {
    if (line !== this.current) return;
    const element = this.lineElements[line];
    const lineTop = element.offsetTop, lineHeight = element.offsetHeight;
    const viewTop = this.body.scrollTop, viewHeight = this.body.clientHeight;
    // "Well inside": not in the top or bottom fifth of the view, where the eye barely finds it.
    const margin = viewHeight / 5;
    if (lineTop >= viewTop + margin && lineTop + lineHeight <= viewTop + viewHeight - margin) return;
    this.body.scrollTop = Math.max(0, lineTop - viewHeight / 2 + lineHeight / 2);
  }

  hasStep(step: string): boolean {
    return this.markers.has(step);
  }
}

/**
 * Splits highlight.js HTML into lines, closing open spans at each line end and
 * reopening them on the next, so each line is its own element (one line per
 * source line: highlight.js keeps the text's newlines).
 */
function splitHighlightedLines(html: string): string[] {
  const lines: string[] = [];
  const open: string[] = [];
  let current = '';
  const tokens = html.split(/(<span[^>]*>|<\/span>|\n)/);
  for (const token of tokens) {
    if (token === '\n') {
      lines.push(current + '</span>'.repeat(open.length));
      current = open.join('');
    } else if (token.startsWith('<span')) {
      open.push(token);
      current += token;
    } else if (token === '</span>') {
      open.pop();
      current += token;
    } else {
      current += token;
    }
  }
  lines.push(current);
  return lines;
}
