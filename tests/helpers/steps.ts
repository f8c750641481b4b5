/**
 * The `// @step name` markers of a source, read the way the code panel reads
 * them (src/views/panels/code-panel.ts: a name is letters, digits, _ and -).
 * Each traced algorithm has exactly one marker for each step it emits, so the
 * panel can light that line; the step tests check it with these.
 * Paths are from the repository's root, as core's `*Source` constants give them.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';

const ROOT = resolve(import.meta.dirname, '../..');
const MARKER = /\/\/ @step ([\w-]+)/g;

/** The marker names of a source text, in order, repeats kept. */
export function stepMarkers(text: string): string[] {
  return [...text.matchAll(MARKER)].map((m) => m[1]);
}

/** How many markers each step name has in a source text. */
export function stepMarkerCounts(text: string): Map<string, number> {
  const counts = new Map<string, number>();
  for (const name of stepMarkers(text)) counts.set(name, (counts.get(name) ?? 0) + 1);
  return counts;
}

/** A file of the repository as text (path from the root, e.g. 'src/core/bih/traverse.ts'). */
export function sourceText(path: string): string {
  return readFileSync(resolve(ROOT, path), 'utf8');
}

/** The marker names of a file of the repository, in order. */
export function fileStepMarkers(path: string): string[] {
  return stepMarkers(sourceText(path));
}

/** How many markers each step name has in a file of the repository. */
export function fileStepMarkerCounts(path: string): Map<string, number> {
  return stepMarkerCounts(sourceText(path));
}
