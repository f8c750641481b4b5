/**
 * Pareto fronts: of points where a smaller x (build time, bytes, error) and a
 * larger y (Mrays/s) are better, the ones no other point beats on both. Every
 * point off the front is dominated: some configuration is at least as good
 * on both axes and better on one. The front is what is worth choosing from.
 */

export interface ParetoPoint {
  id: string;
  x: number;
  y: number;
}

/** The ids on the front, in order of increasing x (points with a NaN coordinate are left out). */
export function paretoFront(points: readonly ParetoPoint[]): string[] {
  const valid = points.filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
  // By x ascending, and at equal x the best y first: then a point is on the front iff its y beats every y before it.
  const sorted = [...valid].sort((a, b) => a.x - b.x || b.y - a.y);
  const front: string[] = [];
  let bestY = -Infinity;
  for (const p of sorted) {
    if (p.y > bestY) { front.push(p.id); bestY = p.y; }
  }
  return front;
}

/** Whether a dominates b (at least as good on both, better on one). */
export function dominates(a: ParetoPoint, b: ParetoPoint): boolean {
  return a.x <= b.x && a.y >= b.y && (a.x < b.x || a.y > b.y);
}
