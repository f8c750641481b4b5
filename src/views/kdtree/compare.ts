/**
 * The comparison widget: one scene, every build, side by side. The tree's SAH
 * cost (C_trav·p per inner node + C_isect·p·n per leaf, the same formula for
 * all), its size, and what the cost predicts: nodes visited and primitives
 * tested per ray, counted on the same seeded rays, each hit checked against
 * brute force.
 */
import { KdScene2, type KdBuildOptions } from '../../core/kdtree';
import { mulberry32 } from '../../core/random';
import type { Ray } from '../../core/types';
import { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { decodeKdTree } from './model';
import { scene2, type Scene2Name } from './scenes';
import { drawPrimitives, drawRoot, drawSplits } from './draw2d';

export const kdCompareWidget = defineWidget({
  name: 'kd-compare',
  title: { en: 'Centre, median, SAH: one scene, every build', ru: 'Центр, медиана, SAH: одна сцена, все построения' },
  has3d: false,
  schema: {
    scene: { kind: 'enum', default: 'boxes', values: ['boxes', 'segments'] },
    count: { kind: 'int', default: 60, min: 2, max: 2000 },
    seed: { kind: 'int', default: 5, min: 0, max: 2 ** 31 - 1 },
    rays: { kind: 'int', default: 2000, min: 10, max: 100000 },
  },
  create(values, ctx) {
    return new KdCompareWidget(values, ctx);
  },
});

const BUILDS: { label: string; options: KdBuildOptions }[] = [
  { label: 'centre', options: { strategy: 'centre' } },
  { label: 'median', options: { strategy: 'median' } },
  { label: 'SAH (full formula)', options: { strategy: 'sah', costModel: 'full' } },
  { label: 'SAH (lecture formula)', options: { strategy: 'sah', costModel: 'lecture' } },
  { label: 'binned SAH (32 bins)', options: { strategy: 'binned', bins: 32 } },
];

interface Values { scene: string; count: number; seed: number; rays: number }

class KdCompareWidget implements Widget {
  readonly element: HTMLElement;
  private readonly views: Canvas2D[] = [];

  constructor(v: Values, ctx: WidgetContext) {
    const scene = scene2(v.scene as Scene2Name, v.count, v.seed, 'sah');
    const input = scene.boxes ? { boxes: scene.boxes } : { segments: scene.segments! };
    const rays = seededRays(v.rays, v.seed);
    const rows: HTMLElement[] = [];
    const pictures: HTMLElement[] = [];
    for (const build of BUILDS) {
      const kd = new KdScene2(input, { ...build.options, dims: 2 as const });
      const stats = kd.stats();
      let visited = 0, tested = 0, wrong = 0;
      for (const ray of rays) {
        const before = [kd.scratch.nodesVisited, kd.scratch.trianglesTested];
        const hit = kd.intersect(ray);
        visited += kd.scratch.nodesVisited - before[0];
        tested += kd.scratch.trianglesTested - before[1];
        const brute = kd.intersectBrute(ray);
        if ((hit === null) !== (brute === null) || (hit && brute && hit.t !== brute.t)) wrong++;
      }
      rows.push(el('tr', { 'data-testid': 'kd-compare-row' },
        el('th', { scope: 'row' }, build.label),
        el('td', {}, stats.sahCost.toFixed(1)),
        el('td', {}, String(stats.nodes)),
        el('td', {}, String(stats.leaves)),
        el('td', {}, String(stats.maxDepth)),
        el('td', {}, (visited / rays.length).toFixed(2)),
        el('td', {}, (tested / rays.length).toFixed(2)),
        el('td', { class: wrong ? 'bad' : 'good' }, wrong ? t(`${wrong} differ!`, `расходятся: ${wrong}!`) : t('all agree', 'все совпали'))));
      const view = new Canvas2D({ world: { minX: -0.02, minY: -0.02, maxX: 1.02, maxY: 1.02 }, yUp: true, navigable: false, label: build.label, height: 220 });
      const nodes = decodeKdTree(kd.tree);
      view.draw = (g, c) => { drawRoot(g, c, nodes[0]); drawSplits(g, c, nodes); drawPrimitives(g, c, scene, new Set(), -1); };
      this.views.push(view);
      pictures.push(el('figure', {}, view.element, el('figcaption', {}, build.label)));
    }
    const head = ['build', 'SAH cost', 'nodes', 'leaves', 'depth', 'nodes / ray', 'primitives / ray', 'vs brute force'];
    const headRu = ['построение', 'SAH-стоимость', 'узлов', 'листьев', 'глубина', 'узлов / луч', 'примитивов / луч', 'против полного перебора'];
    this.element = el('div', { class: 'widget kd-compare', 'data-widget': 'kd-compare' },
      el('p', { class: 'widget-lead' }, t(
        `${v.count} ${v.scene}, ${v.rays} random rays through the scene, the same for every build. The SAH cost predicts the work a ray does; the last columns count it.`,
        `${v.count} примитивов (${v.scene}), ${v.rays} случайных лучей через сцену, одни и те же для всех построений. SAH-стоимость предсказывает работу луча; последние столбцы её считают.`)),
      el('table', { class: 'data-table' }, el('thead', {}, el('tr', {}, ...head.map((h, i) => el('th', { scope: 'col' }, t(h, headRu[i]))))), el('tbody', {}, ...rows)),
      el('div', { class: 'pictures compare-pictures' }, ...pictures));
    void ctx;
  }

  dispose(): void {
    for (const v of this.views) v.dispose();
  }
}

/** Rays between random points on the border of the unit square grown by 10%: every ray crosses the scene. */
function seededRays(count: number, seed: number): Ray[] {
  const random = mulberry32(seed * 7919 + 1);
  const border = (): [number, number] => {
    const s = random() * 4, u = s % 1;
    const p: [number, number] = s < 1 ? [u, 0] : s < 2 ? [1, u] : s < 3 ? [1 - u, 1] : [0, 1 - u];
    return [p[0] * 1.2 - 0.1, p[1] * 1.2 - 0.1];
  };
  const rays: Ray[] = [];
  while (rays.length < count) {
    const a = border(), b = border();
    const dx = b[0] - a[0], dy = b[1] - a[1];
    if (Math.hypot(dx, dy) > 0.05) rays.push({ origin: [a[0], a[1], 0], direction: [dx, dy, 0] });
  }
  return rays;
}
