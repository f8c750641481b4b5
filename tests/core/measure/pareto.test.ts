/** Pareto fronts: exactly the points no other point dominates (checked against the definition). */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { dominates, paretoFront, type ParetoPoint } from '../../../src/core/measure/pareto';

describe('paretoFront', () => {
  it('a small case by hand: cheap-and-slow, dear-and-fast and the one in between are on it; the dominated one is not', () => {
    const points: ParetoPoint[] = [
      { id: 'cheap', x: 1, y: 1 }, { id: 'dear', x: 10, y: 9 }, { id: 'middle', x: 4, y: 5 }, { id: 'dominated', x: 5, y: 4 }, { id: 'nan', x: NaN, y: 100 },
    ];
    expect(paretoFront(points)).toEqual(['cheap', 'middle', 'dear']);
  });

  it('equals the definition on random points (duplicates and ties included)', () => {
    fc.assert(fc.property(fc.array(fc.record({ x: fc.integer({ min: 0, max: 6 }), y: fc.integer({ min: 0, max: 6 }) }), { maxLength: 30 }), (raw) => {
      const points = raw.map((p, i) => ({ id: String(i), ...p }));
      const front = new Set(paretoFront(points));
      for (const p of points) {
        const dominated = points.some((q) => dominates(q, p));
        // Of exact duplicates the front keeps one: each kept point is undominated, and every undominated point has a copy on it.
        if (front.has(p.id)) expect(dominated).toBe(false);
        if (!dominated) expect(points.some((q) => q.x === p.x && q.y === p.y && front.has(q.id))).toBe(true);
      }
    }), { seed: 42, numRuns: 300 });
  });
});
