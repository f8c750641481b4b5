/**
 * One BVH walk in 2D: the nested boxes (the current one filled in the walk's
 * colour, stacked ones dashed blue, missed or culled ones faint and dashed),
 * the walls (tested yellow, the closest hit green) and the ray with its hit.
 */
import type { Ray } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { drawRay } from '../base/ray2d';
import { depthColor, type BvhViewNode } from './model';
import type { WallScene } from './scenes';
import { S } from './strings';
import type { TrackKind, TrackState } from './tracks';

/** The colour of each walk in the dual layout (the skip walk keeps the single mode's orange). */
export const WALK_COLOUR: Record<TrackKind, { css: string; fill: string; hex: number }> = {
  skip: { css: '#ffb454', fill: 'rgba(255, 180, 84, 0.22)', hex: 0xffb454 },
  stack: { css: '#5fb3ff', fill: 'rgba(95, 179, 255, 0.22)', hex: 0x5fb3ff },
};

export function drawWalk2d(
  g: CanvasRenderingContext2D, view: Canvas2D, scene: WallScene, nodes: BvhViewNode[], ray: Ray, s: TrackState,
  colour: typeof WALK_COLOUR.skip,
): void {
  const onStack = new Set(s.stack);
  for (const n of nodes) {
    const [ax, ay] = view.toScreen(n.box.min[0], n.box.min[1]), [bx, by] = view.toScreen(n.box.max[0], n.box.max[1]);
    const pad = Math.max(0, 4 - n.depth) * 1.5;
    const current = n.index === s.current, stacked = onStack.has(n.index);
    const tested = s.tested.get(n.index);
    const missed = tested === false || s.culled.has(n.index);
    if (current) { g.fillStyle = colour.fill; g.fillRect(ax - pad, by - pad, bx - ax + 2 * pad, ay - by + 2 * pad); }
    g.strokeStyle = current ? colour.css : stacked ? WALK_COLOUR.stack.css : depthColor(n.depth);
    g.globalAlpha = current ? 1 : stacked ? 0.95 : missed ? 0.35 : tested || s.entered.has(n.index) ? 0.9 : 0.3;
    g.lineWidth = current ? 3 : stacked ? 2 : 1.5;
    if (missed || stacked) g.setLineDash(stacked ? [7, 4] : [4, 4]);
    g.strokeRect(ax - pad, by - pad, bx - ax + 2 * pad, ay - by + 2 * pad);
    g.setLineDash([]);
    g.globalAlpha = 1;
  }
  const tested = new Set([...s.trianglesTested].map((tri) => tri >> 1));
  scene.walls.forEach((w, i) => {
    const [ax, ay] = view.toScreen(w.a[0], w.a[1]), [bx, by] = view.toScreen(w.b[0], w.b[1]);
    const best = s.best !== null && s.best.triangle >> 1 === i;
    g.strokeStyle = best ? '#9be37a' : tested.has(i) ? '#ffcb6b' : '#c9d1dc';
    g.lineWidth = best ? 4 : 2.5;
    g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
  });
  const len = Math.hypot(ray.direction[0], ray.direction[1]) || 1;
  drawRay(g, view, ray, 3 / len, s.best ? [{ t: s.best.t, label: S.hit(), color: '#9be37a' }] : []);
}
