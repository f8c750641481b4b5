/**
 * One source for the leaf word: layout.ts's word helpers decode what its
 * writers encode, and the two walks that keep the arithmetic in place
 * (sphereTree.ts, for V8's inlining budget, and traverseFast.ts, the hot path)
 * compute the same as the helpers, read from their sources so that they cannot
 * drift apart.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { flagAndData, isLeafWord, leafEndOfWord, leafFirstOfWord, MAX_LEAF_SIZE, MAX_PRIMITIVES, rightChildOfWord, viewNodes, writeInner, writeLeaf } from '../../../src/core/bvh/layout';
import { mulberry32 } from '../../../src/core/random';

/** Seeded leaf and inner words, written by layout.ts's writers and checked against its decoders on the way. */
function sampleWords(): number[] {
  const nodes = viewNodes('float32', new ArrayBuffer(32 * 4), 4, new Uint32Array(0));
  const random = mulberry32(4);
  const words: number[] = [];
  for (let i = 0; i < 2000; i++) {
    if (i % 2) {
      const first = Math.floor(random() * MAX_PRIMITIVES), count = 1 + Math.floor(random() * MAX_LEAF_SIZE);
      writeLeaf(nodes, 1, first, count);
      const word = flagAndData(nodes, 1);
      expect(isLeafWord(word)).toBe(true);
      expect([leafFirstOfWord(word), leafEndOfWord(word)]).toEqual([first, first + count]);
      words.push(word);
    } else {
      const right = Math.floor(random() * (1 << 29)), axis = Math.floor(random() * 3);
      writeInner(nodes, 2, axis, right);
      const word = flagAndData(nodes, 2);
      expect(isLeafWord(word)).toBe(false);
      expect(rightChildOfWord(word)).toBe(right);
      words.push(word);
    }
  }
  return words;
}

describe('the flagAndData word, decoded through layout.ts', () => {
  it('the helpers decode what the writers encode (leaf first and end, inner right child)', () => {
    expect(sampleWords()).toHaveLength(2000);
  });

  it.each(['sphereTree.ts', 'traverseFast.ts'])("%s's in-place decoding is the helpers' arithmetic", (file) => {
    const source = readFileSync(`src/core/bvh/${file}`, 'utf8');
    const leafTest = /if \(\(word & (0x[0-9a-f]+)\) === 0\) \{\s*const left = node \+ 1, right = ([^;]+);/.exec(source);
    const range = /const first = ([^,]+), end = ([^;]+);/.exec(source);
    expect(leafTest, 'the inner-node test and right child').not.toBeNull();
    expect(range, 'the leaf range').not.toBeNull();
    const inner = new Function('word', `return (word & ${leafTest![1]}) === 0;`) as (w: number) => boolean;
    const right = new Function('word', `return ${leafTest![2]};`) as (w: number) => number;
    const first = new Function('word', `return ${range![1]};`) as (w: number) => number;
    const end = new Function('word', `const first = ${range![1]}; return ${range![2]};`) as (w: number) => number;
    for (const word of sampleWords()) {
      expect(inner(word)).toBe(!isLeafWord(word));
      if (isLeafWord(word)) expect([first(word), end(word)]).toEqual([leafFirstOfWord(word), leafEndOfWord(word)]);
      else expect(right(word)).toBe(rightChildOfWord(word));
    }
  });

  it('the other walks decode through the helpers (no mask of their own)', () => {
    for (const file of ['traverseStack.ts', 'traverseSkip.ts', 'wide.ts']) {
      const source = readFileSync(`src/core/bvh/${file}`, 'utf8');
      expect(source, file).not.toMatch(/0x7ffffff\b|>>> 27|LEAF_FLAG/);
      expect(source, file).toMatch(/leafFirstOfWord/);
    }
  });
});
