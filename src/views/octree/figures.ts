/**
 * The paper's figures 2 and 3 (Revelles et al. 2000): one quadtree node split
 * once, a ray entering it through x = x0 (t_x0 > t_y0, figure 2) or through
 * y = y0 (t_y0 > t_x0, figure 3); the sub-nodes it crosses, numbered in order,
 * come from the core's quadSubnodesCrossed (first_node, then the exit table).
 * The ray can be dragged; its direction stays in the positive quadrant, as in the figures.
 */
import { quadSubnodesCrossed } from '../../core/octree';
import type { Ray } from '../../core/types';
import { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { StatePanel } from '../panels/state-panel';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { drawRay, rayDrag } from '../base/ray2d';
import { fillRect, fmt, label, line } from '../base/draw2d';

export const quadtreeFiguresWidget = defineWidget({
  name: 'quadtree-figures',
  title: { en: 'The paper\'s figures 2 and 3: which sub-nodes a ray crosses', ru: 'Рисунки 2 и 3 статьи: какие подузлы пересекает луч' },
  has3d: false,
  schema: {
    figure: { kind: 'enum', default: '2', values: ['2', '3'] },
  },
  create(values, ctx) {
    return new QuadtreeFiguresWidget(values, ctx);
  },
});

const PRESETS: Record<string, Ray> = {
  // t_x0 > t_y0: enters through the left side, below the middle, crosses 0, 1, 3.
  '2': { origin: [-0.55, 0.05, 0], direction: [1, 0.7, 0] },
  // t_y0 > t_x0: enters through the bottom side, left of the middle, crosses 0, 2, 3.
  '3': { origin: [0.05, -0.55, 0], direction: [0.7, 1, 0] },
};

interface Values { figure: string }

class QuadtreeFiguresWidget implements Widget {
  readonly element: HTMLElement;
  private readonly view: Canvas2D;
  private readonly state = new StatePanel(t('Parameters', 'Параметры'));
  private readonly rule = el('p', { class: 'widget-result', 'data-testid': 'figure-rule' });
  private ray: Ray;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.ray = PRESETS[v.figure];
    this.view = new Canvas2D({ world: { minX: -0.7, minY: -0.7, maxX: 1.15, maxY: 1.15 }, yUp: true, label: t('One node, its four sub-nodes and the ray', 'Один узел, его четыре подузла и луч'), height: 460 });
    this.view.draw = (g, view) => this.draw(g, view);
    this.view.drag = rayDrag(this.view, () => this.ray, (ray) => {
      // The figures assume positive direction components (negative ones are mirrored first).
      const d = ray.direction;
      this.ray = { ...ray, direction: [Math.max(1e-3, d[0]), Math.max(1e-3, d[1]), 0] };
      this.update();
    });
    const buttons = el('div', { class: 'operand-row' }, ...['2', '3'].map((f) => {
      const b = el('button', { type: 'button', class: `button${f === v.figure ? ' active' : ''}`, 'data-testid': `figure-${f}` },
        f === '2' ? t('Figure 2: t_x0 > t_y0', 'Рисунок 2: t_x0 > t_y0') : t('Figure 3: t_y0 > t_x0', 'Рисунок 3: t_y0 > t_x0'));
      b.addEventListener('click', () => {
        this.v.figure = f;
        this.ray = PRESETS[f];
        buttons.querySelectorAll('button').forEach((x) => x.classList.toggle('active', x === b));
        this.update();
      });
      return b;
    }));
    this.element = el('div', { class: 'widget quadtree-figures', 'data-widget': 'quadtree-figures' },
      el('p', { class: 'widget-lead' }, t(
        'The entry line is the one with the larger t0. Then a single comparison with the other axis\'s middle value says which sub-node the ray enters first. Drag the ray to change the case.',
        'Линия входа — та, у которой t0 больше. Затем одно сравнение со средним значением другой оси говорит, в какой подузел луч входит первым. Тяните луч, чтобы сменить случай.')),
      buttons,
      el('div', { class: 'split-view' }, this.view.element, el('div', { class: 'side' }, this.state.element)),
      this.rule);
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.update();
  }

  dispose(): void {
    this.view.dispose();
  }

  /** The node's t parameters: the unit square's slabs along the ray. */
  private params(): { tx0: number; ty0: number; tx1: number; ty1: number; txm: number; tym: number } {
    const [ox, oy] = this.ray.origin, [dx, dy] = this.ray.direction;
    const tx0 = -ox / dx, tx1 = (1 - ox) / dx, ty0 = -oy / dy, ty1 = (1 - oy) / dy;
    return { tx0, ty0, tx1, ty1, txm: (tx0 + tx1) / 2, tym: (ty0 + ty1) / 2 };
  }

  private crossed(): number[] {
    const p = this.params();
    if (!(Math.max(p.tx0, p.ty0) < Math.min(p.tx1, p.ty1))) return [];
    return quadSubnodesCrossed(p.tx0, p.ty0, p.tx1, p.ty1);
  }

  private update(): void {
    const p = this.params();
    const crossed = this.crossed();
    const entryX = p.tx0 > p.ty0;
    const first = crossed[0];
    this.state.show([
      ['tx0, tx1', `${fmt(p.tx0)}, ${fmt(p.tx1)}`],
      ['ty0, ty1', `${fmt(p.ty0)}, ${fmt(p.ty1)}`],
      ['txm, tym', `${fmt(p.txm)}, ${fmt(p.tym)}`],
      [t('case', 'случай'), crossed.length ? (entryX ? 't_x0 > t_y0 (figure 2)' : 't_y0 > t_x0 (figure 3)') : t('the ray misses the node', 'луч не попадает в узел')],
      [t('first sub-node', 'первый подузел'), crossed.length ? first : '—'],
      [t('sub-nodes crossed', 'пересечённые подузлы'), crossed.length ? crossed.join(' → ') : '—'],
    ]);
    this.rule.textContent = !crossed.length ? t('The ray misses this node: max(tx0, ty0) ≥ min(tx1, ty1).', 'Луч не попадает в узел: max(tx0, ty0) ≥ min(tx1, ty1).') : entryX
      ? t(`t_x0 = ${fmt(p.tx0)} > t_y0 = ${fmt(p.ty0)}: the ray enters through the line x = x0. t_ym = ${fmt(p.tym)} ${p.tym < p.tx0 ? '<' : '≥'} t_x0, so it is ${p.tym < p.tx0 ? 'already in the upper half: sub-node 1' : 'still in the lower half: sub-node 0'}. Crossed: ${crossed.join(', ')}.`,
        `t_x0 = ${fmt(p.tx0)} > t_y0 = ${fmt(p.ty0)}: луч входит через линию x = x0. t_ym = ${fmt(p.tym)} ${p.tym < p.tx0 ? '<' : '≥'} t_x0, значит, он ${p.tym < p.tx0 ? 'уже в верхней половине: подузел 1' : 'ещё в нижней половине: подузел 0'}. Пересечены: ${crossed.join(', ')}.`)
      : t(`t_y0 = ${fmt(p.ty0)} ≥ t_x0 = ${fmt(p.tx0)}: the ray enters through the line y = y0. t_xm = ${fmt(p.txm)} ${p.txm < p.ty0 ? '<' : '≥'} t_y0, so it is ${p.txm < p.ty0 ? 'already in the right half: sub-node 2' : 'still in the left half: sub-node 0'}. Crossed: ${crossed.join(', ')}.`,
        `t_y0 = ${fmt(p.ty0)} ≥ t_x0 = ${fmt(p.tx0)}: луч входит через линию y = y0. t_xm = ${fmt(p.txm)} ${p.txm < p.ty0 ? '<' : '≥'} t_y0, значит, он ${p.txm < p.ty0 ? 'уже в правой половине: подузел 2' : 'ещё в левой половине: подузел 0'}. Пересечены: ${crossed.join(', ')}.`);
    this.view.requestDraw();
    this.ctx.onState?.({ figure: this.v.figure });
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const p = this.params();
    const crossed = this.crossed();
    // Sub-nodes: crossed ones filled, with their order in a badge.
    for (let c = 0; c < 4; c++) {
      const x = c & 2 ? 0.5 : 0, y = c & 1 ? 0.5 : 0;
      const order = crossed.indexOf(c);
      fillRect(g, view, x, y, x + 0.5, y + 0.5, order >= 0 ? `rgba(255, 180, 84, ${0.12 + 0.08 * order})` : 'rgba(255,255,255,0.02)', '#56627a', 1.5);
      label(g, view, x + 0.07, y + 0.44, `${c}`, '#98a3b5', 14);
      if (order >= 0) {
        const [sx, sy] = view.toScreen(x + 0.25, y + 0.25);
        g.fillStyle = '#ffb454';
        g.beginPath(); g.arc(sx, sy, 17, 0, Math.PI * 2); g.fill();
        g.fillStyle = '#10141d';
        g.font = 'bold 16px ui-monospace, monospace';
        g.textAlign = 'center'; g.textBaseline = 'middle';
        g.fillText(`${order + 1}`, sx, sy);
        g.textAlign = 'start'; g.textBaseline = 'alphabetic';
      }
    }
    fillRect(g, view, 0, 0, 1, 1, null, '#c9d1dc', 2);
    // The node's planes, named as in the paper.
    const dash = [6, 4];
    line(g, view, 0.5, -0.6, 0.5, 1.1, 'rgba(255, 203, 107, 0.5)', 1, dash);
    line(g, view, -0.6, 0.5, 1.1, 0.5, 'rgba(199, 146, 234, 0.5)', 1, dash);
    label(g, view, 0, -0.08, 'x0', '#f07178'); label(g, view, 0.5, -0.08, 'xm', '#ffcb6b'); label(g, view, 1, -0.08, 'x1', '#f07178');
    label(g, view, -0.08, 0, 'y0', '#5fb3ff'); label(g, view, -0.08, 0.5, 'ym', '#c792ea'); label(g, view, -0.08, 1, 'y1', '#5fb3ff');
    const marks = [
      { t: p.tx0, label: 't_x0', color: '#f07178' }, { t: p.ty0, label: 't_y0', color: '#5fb3ff' },
      { t: p.txm, label: 't_xm', color: '#ffcb6b' }, { t: p.tym, label: 't_ym', color: '#c792ea' },
      { t: p.tx1, label: 't_x1', color: '#f07178' }, { t: p.ty1, label: 't_y1', color: '#5fb3ff' },
    ];
    const len = Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1;
    drawRay(g, view, this.ray, 2.6 / len, marks);
  }
}
