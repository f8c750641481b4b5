/**
 * One source for each fact: a code panel is titled with core's `*Source`
 * constant and shows the same file imported with `?raw`, so each constant must
 * name the very file it is written in (a file moved or renamed without its
 * constant would show one path over another file's code).
 */
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sources(path) : path.endsWith('.ts') ? [path] : [];
  });
}

describe('the *Source path constants of src/core', () => {
  const found = sources('src/core').flatMap((file) =>
    [...readFileSync(file, 'utf8').matchAll(/export const (\w+Source) = '([^']+)'/g)].map((m) => ({ file, name: m[1], path: m[2] })));

  it('exist for the traced algorithms the code panels show', () => {
    // At least the traversals of every structure and the Z-order bit loop.
    for (const name of ['bihTraverseSource', 'bvhStackSource', 'bvhSkipSource', 'gridTraverseSource', 'gridDdaSource',
      'kdTraverseSource', 'octreeTraverseSource', 'quadtreeTraverseSource', 'mortonSource', 'zRangeSource']) {
      expect(found.map((f) => f.name)).toContain(name);
    }
  });

  for (const { file, name, path } of found) {
    it(`${name} names its own file, ${file}`, () => {
      expect(path).toBe(file.split('\\').join('/'));
    });
  }
});
