/**
 * The code panel highlights the line of the current step's `// @step name`
 * marker, so every step an algorithm emits must have exactly one marker in its
 * source file. Checked statically for every file of src/core (each
 * `trace?.({ step: '…' })` call) and dynamically for recorded runs.
 */
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { record } from '../../src/core/trace';
import { fileStepMarkerCounts, stepMarkerCounts } from '../helpers/steps';
import { mortonEncode2Loop, mortonEncode2Table, mortonEncode3Loop, hilbertEncode2, zRangeSearch, zSortPoints } from '../../src/core/zorder';

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sources(path) : path.endsWith('.ts') ? [path] : [];
  });
}

/** Step names passed to a tracer call in the file: `trace?.({ step: 'x'` or `trace({ step: 'x'`. */
function emitted(text: string): Set<string> {
  return new Set([...text.matchAll(/\btrace\w*\??\.?\(\s*\{\s*step:\s*'([\w-]+)'/g)].map((m) => m[1]));
}

describe('@step markers', () => {
  for (const file of sources('src/core')) {
    const text = readFileSync(file, 'utf8');
    const marks = stepMarkerCounts(text);
    const steps = emitted(text);
    if (marks.size === 0 && steps.size === 0) continue;
    it(`${file}: each emitted step has exactly one marker`, () => {
      for (const step of steps) expect(marks.get(step), `step "${step}" in ${file}`).toBe(1);
      for (const [name, count] of marks) expect(count, `marker "${name}" in ${file}`).toBe(1);
    });
  }

  it('recorded Z-order runs emit only steps that are marked in their source', () => {
    const files = {
      morton: fileStepMarkerCounts('src/core/zorder/morton.ts'),
      hilbert: fileStepMarkerCounts('src/core/zorder/hilbert.ts'),
      zrange: fileStepMarkerCounts('src/core/zorder/zrange.ts'),
    };
    const runs: [keyof typeof files, { step: string }[]][] = [
      ['morton', record((trace) => mortonEncode2Loop(3, 2, trace)).events],
      ['morton', record((trace) => mortonEncode2Table(3, 2, trace)).events],
      ['morton', record((trace) => mortonEncode3Loop(3, 2, 1, trace)).events],
      ['hilbert', record((trace) => hilbertEncode2(3, 5, 6, trace)).events],
      ['zrange', record((trace) => zRangeSearch(zSortPoints([[1, 1], [5, 5], [2, 3]]), 0, 0, 3, 3, trace)).events],
    ];
    for (const [file, events] of runs) {
      expect(events.length).toBeGreaterThan(0);
      for (const e of events) expect(files[file].get(e.step), `${file}: ${e.step}`).toBe(1);
    }
  });
});
