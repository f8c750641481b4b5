/**
 * The hierarchical Z-buffer widget (Greene, Kass & Miller 1993; lecture
 * section 7): the image plane of a small scene, the tiles' z as an overlay
 * that fills in as triangles are drawn, and the octree nodes tested front to
 * back: visible ones outlined green, culled ones greyed, and (with the
 * slide's 'average' tile z) the nodes culled although they hold visible
 * triangles, in red. Wrong culls are found by the core (hizCheck.ts) against
 * the exact image of the conservative 'farthest' rule.
 */
import * as THREE from 'three';
import hizText from '../../core/octree/hiz.ts?raw';
import { Octree, hizSource, octreeLeafCount, type HiZEvent } from '../../core/octree';
import { checkHierarchicalZ, type HiZCheck } from '../../core/octree/hizCheck';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { ThreeView } from '../base/three-view';
import { choiceName } from '../base/choices';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { kindsOfSteps } from '../kit/events';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { fillRect, fmt, label } from '../base/draw2d';
import { voxel, boxEdges, meshObject } from '../base/three-parts';
import { HIZ_HEIGHT, HIZ_WIDTH, hizCamera, hizScene, hizViewProjection } from '../../scenes/hizWall';

export const hizWidget = defineWidget({
  name: 'hiz',
  title: { en: 'The hierarchical Z-buffer: tiles and nodes culled front to back', ru: 'Иерархический Z-буфер: плитки и узлы, отсечённые спереди назад' },
  has3d: true,
  schema: {
    tile: { kind: 'int', default: 32, min: 4, max: 128 },
    mode: { kind: 'enum', default: 'farthest', values: ['farthest', 'average'] },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new HiZWidget(values, ctx);
  },
});

interface Values { tile: number; mode: string; step: number }

let tree: Octree | null = null;
function octree(): Octree {
  tree ??= new Octree(hizScene().mesh, { maxDepth: 6, leafSize: 8 });
  return tree;
}

class HiZWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(hizText, hizSource);
  private readonly state = new StatePanel(t('Counts so far', 'Счёт на этом шаге'));
  private view: Canvas2D | null = null;
  private view3d: ThreeView | null = null;
  private readonly dynamic = new THREE.Group();
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'hiz-error' });
  private readonly summary = el('p', { class: 'widget-result', 'data-testid': 'hiz-summary' });
  private readonly modeButtons: HTMLButtonElement[] = [];
  private check: HiZCheck | null = null;
  private wrongNodes = new Set<number>();
  private image: HTMLCanvasElement | null = null;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    let picture: HTMLElement;
    if (ctx.view === '3d') {
      this.view3d = new ThreeView(t('The scene, the Z-buffer\'s camera and the octree nodes tested', 'Сцена, камера Z-буфера и проверенные узлы октодерева'), 500);
      this.build3d();
      picture = this.view3d.element;
    } else {
      this.view = new Canvas2D({ world: { minX: 0, minY: 0, maxX: HIZ_WIDTH, maxY: HIZ_HEIGHT }, yUp: true, label: t('The image, its tiles and the nodes tested', 'Изображение, его плитки и проверяемые узлы'), height: ctx.keyboard === 'focus' ? 400 : 500 });
      this.view.draw = (g, view) => this.draw(g, view);
      picture = this.view.element;
    }
    const tile = el('input', { type: 'number', min: 4, max: 128, step: 1, value: v.tile, 'aria-label': t('tile size', 'размер плитки'), 'data-testid': 'hiz-tile' });
    tile.addEventListener('change', () => {
      const n = Number(tile.value);
      if (!Number.isInteger(n) || n < 4 || n > 128) {
        this.error.textContent = t(`tile must be a whole number of pixels from 4 to 128, got "${tile.value}"`, `плитка — целое число пикселей от 4 до 128, а не «${tile.value}»`);
        return;
      }
      this.v.tile = n;
      this.rebuild();
    });
    const modes = el('div', { class: 'view-toggle', role: 'group', 'aria-label': t('tile z', 'z плитки') }, ...(['farthest', 'average'] as const).map((m) => {
      const b = el('button', { type: 'button', class: m === v.mode ? 'active' : '', 'data-testid': `hiz-mode-${m}` },
        m === 'farthest' ? t('farthest z (safe)', 'дальний z (надёжно)') : t('average z (the slide)', 'средний z (как на слайде)'));
      b.addEventListener('click', () => { this.v.mode = m; this.modeButtons.forEach((x) => x.classList.toggle('active', x === b)); this.rebuild(); });
      this.modeButtons.push(b);
      return b;
    }));
    const legend = el('p', { class: 'hiz-legend' },
      el('span', { style: '--c: rgba(155, 227, 122, 0.9)' }, t('node drawn', 'узел нарисован')),
      el('span', { style: '--c: rgba(140, 150, 170, 0.8)' }, t('node culled (hidden)', 'узел отсечён (скрыт)')),
      el('span', { style: '--c: #ff6b6b' }, t('culled wrongly: holds visible triangles', 'отсечён ошибочно: в нём видимые треугольники')),
      el('span', { style: '--c: rgba(95, 179, 255, 0.6)' }, t('tile with a z', 'плитка с z')));
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget hiz', 'data-widget': 'hiz' },
      el('p', { class: 'widget-lead' }, t(
        'A wall leaning back hides a torus knot and a teapot; thin plaques sit just in front of its upper part. The octree is drawn front to back; a node whose nearest corner is farther than the z of every tile under it is skipped with all its triangles.',
        'Наклонённая назад стена закрывает тор-узел и чайник; тонкие таблички висят прямо перед её верхней частью. Октодерево рисуется спереди назад; узел, чей ближайший угол дальше z всех плиток под ним, пропускается вместе со всеми треугольниками.')),
      el('div', { class: 'operand-row' }, modes, el('label', { class: 'operand' }, el('span', {}, t('tile, px', 'плитка, пикс.')), tile), this.error),
      legend,
      el('div', { class: 'split-view' }, picture, el('div', { class: 'side' }, this.state.element)),
      this.stepper.element,
      this.summary,
      el('div', { class: 'panels' }, this.code.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rebuild();
    this.cursor.seek(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view?.dispose();
    this.view3d?.dispose();
  }

  private rebuild(): void {
    try {
      this.check = checkHierarchicalZ(octree().data, hizScene().mesh, hizViewProjection(), {
        width: HIZ_WIDTH, height: HIZ_HEIGHT, tileSize: this.v.tile, mode: this.v.mode as 'farthest' | 'average',
      });
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.wrongNodes = new Set(this.check.wrong.map((w) => w.node));
    this.image = depthImage(this.check.result.depth);
    const r = this.check.result;
    const wrong = this.check.wrong;
    this.summary.replaceChildren(
      t(`Whole run (${this.v.mode}): ${r.visibleNodes} nodes drawn, ${r.hizCulledSubtrees} subtrees culled by the tiles (${r.culledNodes} nodes in all culled subtrees, the view frustum's included), ${r.culledPrimitives} of ${octree().data.triangleCount} triangles never drawn. `,
        `Весь прогон (${choiceName(this.v.mode)}): узлов нарисовано ${r.visibleNodes}, поддеревьев отсечено плитками ${r.hizCulledSubtrees} (узлов во всех отсечённых поддеревьях, включая отсечённые пирамидой видимости, ${r.culledNodes}), треугольников не нарисовано ${r.culledPrimitives} из ${octree().data.triangleCount}. `),
      el('span', { class: wrong.length ? 'hiz-wrong' : '', 'data-testid': 'hiz-wrong', 'data-count': wrong.length },
        wrong.length
          ? t(`${wrong.length} node(s) culled wrongly: ${wrong.reduce((n, w) => n + w.triangles.length, 0)} visible triangle(s) are missing from the image.`, `ошибочно отсечено узлов: ${wrong.length}; из изображения пропали видимые треугольники: ${wrong.reduce((n, w) => n + w.triangles.length, 0)}.`)
          : t('No visible triangle was culled: every cull was right.', 'Ни один видимый треугольник не отсечён: все отсечения верны.')));
    this.stepper.events(kindsOfSteps(this.check.events));
    this.cursor.reset(this.check.events.length, this.cursor.index);
    this.show();
  }

  private event(): HiZEvent | null {
    return this.cursor.index === 0 || !this.check ? null : this.check.events[this.cursor.index - 1];
  }

  private show(): void {
    const e = this.event();
    this.code.show(e?.step ?? null);
    // The last step says how the whole run ended, not only what its last triangle did.
    const last = e !== null && this.cursor.index === this.cursor.length;
    this.stepper.caption(last ? `${this.caption(e)} ${this.result()}` : this.caption(e));
    let visible = 0, culledHiz = 0, culledFrustum = 0, culledNodes = 0, drawn = 0, writes = 0, wrong = 0;
    for (const x of this.check?.events.slice(0, this.cursor.index) ?? []) {
      if (x.step === 'node-visible') visible++;
      else if (x.step === 'node-culled') {
        culledNodes += x.subtreeNodes;
        if (x.reason === 'hiz') culledHiz++; else culledFrustum++;
        if (this.wrongNodes.has(x.node) && x.reason === 'hiz') wrong++;
      } else if (x.step === 'draw-triangle') drawn++;
      else if (x.step === 'tile-write') writes++;
    }
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('tile z rule', 'z плитки'), this.v.mode],
      [t('nodes drawn', 'узлов нарисовано'), visible],
      [t('subtrees culled by tiles', 'поддеревьев отсечено плитками'), culledHiz],
      [t('subtrees outside the view', 'поддеревьев вне обзора'), culledFrustum],
      [t('nodes inside culled subtrees', 'узлов в отсечённых поддеревьях'), culledNodes],
      [t('triangles drawn', 'треугольников нарисовано'), drawn],
      [t('tile writes', 'записей в плитки'), writes],
      [t('culled wrongly (red)', 'отсечено ошибочно (красные)'), wrong],
      [t('node nearest z', 'ближайший z узла'), e && 'nearZ' in e ? fmt(e.nearZ, 4) : '—'],
      [t('tiles\' z under it', 'z плиток под ним'), e && 'tileZ' in e ? fmt(e.tileZ, 4) : '—'],
    ]);
    this.view?.requestDraw();
    this.update3d();
    this.ctx.onState?.({ ...this.v, step: this.cursor.index });
  }

  /** The run's result, said at its last step: nodes drawn and culled, triangles never drawn, wrong culls. */
  private result(): string {
    const r = this.check!.result, wrong = this.check!.wrong.length;
    return t(`Done: ${r.visibleNodes} nodes drawn, ${r.hizCulledSubtrees} subtrees culled by the tiles, ${r.culledPrimitives} of ${octree().data.triangleCount} triangles never drawn; ${wrong === 0 ? 'no cull was wrong' : `${wrong} node(s) culled wrongly`}.`,
      `Готово: узлов нарисовано ${r.visibleNodes}, поддеревьев отсечено плитками ${r.hizCulledSubtrees}, не нарисовано треугольников ${r.culledPrimitives} из ${octree().data.triangleCount}; ${wrong === 0 ? 'ошибочных отсечений нет' : `ошибочно отсечено узлов: ${wrong}`}.`);
  }

  private caption(e: HiZEvent | null): string {
    if (!e) return t('Press → to test the root node against the (still empty) tiles.', 'Нажмите →, чтобы проверить корень по (пока пустым) плиткам.');
    switch (e.step) {
      case 'node-visible': return t(`Node #${e.node} (depth ${e.depth}): its nearest corner z = ${fmt(e.nearZ, 4)} is not behind the tiles under it (farthest ${fmt(e.tileZ, 4)}): ${e.leaf ? 'draw its triangles' : 'go into its children, near ones first'}.`,
        `Узел #${e.node} (глубина ${e.depth}): его ближайший угол z = ${fmt(e.nearZ, 4)} не за плитками под ним (дальняя ${fmt(e.tileZ, 4)}): ${e.leaf ? 'рисуем его треугольники' : 'идём в потомков, ближние первыми'}.`);
      case 'node-culled': {
        if (e.reason === 'frustum') return t(`Node #${e.node} lies outside the view: skip its ${e.subtreeNodes} node(s).`, `Узел #${e.node} вне обзора: пропускаем его узлы (${e.subtreeNodes}).`);
        const wrong = this.wrongNodes.has(e.node);
        return wrong
          ? t(`Node #${e.node}: nearest z = ${fmt(e.nearZ, 4)} > tile z = ${fmt(e.tileZ, 4)}, culled. WRONG: the tile's average z is nearer than the wall in part of the tile, and this node holds triangles that are in plain sight.`,
            `Узел #${e.node}: ближайший z = ${fmt(e.nearZ, 4)} > z плитки = ${fmt(e.tileZ, 4)}, отсечён. ОШИБКА: средний z плитки ближе стены в части плитки, а в узле — треугольники, которые видны.`)
          : t(`Node #${e.node}: nearest z = ${fmt(e.nearZ, 4)} > the tiles' z = ${fmt(e.tileZ, 4)}: everything in it is hidden. Skip ${e.subtreeNodes} node(s), ${e.references} triangle reference(s).`,
            `Узел #${e.node}: ближайший z = ${fmt(e.nearZ, 4)} > z плиток = ${fmt(e.tileZ, 4)}: всё в нём скрыто. Пропускаем узлов: ${e.subtreeNodes}, ссылок на треугольники: ${e.references}.`);
      }
      case 'draw-triangle': return t(`Draw triangle #${e.triangle} into the depth buffer: ${e.pixels} pixel(s) got nearer.`, `Рисуем треугольник #${e.triangle} в буфер глубины: ближе стало пикселей: ${e.pixels}.`);
      case 'tile-write': return t(`Tile (${e.tileX}, ${e.tileY}) is fully covered: its z becomes ${fmt(e.z, 4)} (${this.v.mode === 'farthest' ? 'the farthest pixel' : 'the average of its pixels'}).`,
        `Плитка (${e.tileX}, ${e.tileY}) покрыта целиком: её z = ${fmt(e.z, 4)} (${this.v.mode === 'farthest' ? 'самый дальний пиксель' : 'среднее по пикселям'}).`);
    }
  }

  private draw(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const check = this.check;
    if (!check) return;
    const { tilesX, tilesY, tileSize } = check.result;
    // The image this run ends with (nearer is brighter), under everything.
    if (this.image) {
      const [ax, ay] = view.toScreen(0, HIZ_HEIGHT), [bx, by] = view.toScreen(HIZ_WIDTH, 0);
      g.save();
      g.imageSmoothingEnabled = false;
      g.globalAlpha = 0.85;
      g.drawImage(this.image, ax, ay, bx - ax, by - ay);
      g.restore();
    }
    const tileZ = new Float64Array(tilesX * tilesY).fill(Infinity);
    const events = check.events.slice(0, this.cursor.index);
    for (const e of events) if (e.step === 'tile-write') tileZ[e.tile] = e.z;
    let lo = Infinity, hi = -Infinity;
    for (const z of tileZ) if (z !== Infinity) { lo = Math.min(lo, z); hi = Math.max(hi, z); }
    const cellPx = view.scale * tileSize;
    for (let ty = 0; ty < tilesY; ty++) {
      for (let tx = 0; tx < tilesX; tx++) {
        const z = tileZ[tx + tilesX * ty];
        const x0 = tx * tileSize, y0 = ty * tileSize, x1 = Math.min(HIZ_WIDTH, x0 + tileSize), y1 = Math.min(HIZ_HEIGHT, y0 + tileSize);
        if (z !== Infinity) {
          const f = hi > lo ? (z - lo) / (hi - lo) : 0.5;
          fillRect(g, view, x0, y0, x1, y1, `rgba(${Math.round(95 + 100 * f)}, ${Math.round(179 - 60 * f)}, 255, 0.28)`);
          if (cellPx > 44) label(g, view, (x0 + x1) / 2, (y0 + y1) / 2, z.toFixed(3).slice(1), '#cfe6ff', Math.min(12, cellPx / 5));
        }
        fillRect(g, view, x0, y0, x1, y1, null, 'rgba(95, 179, 255, 0.35)', 1);
      }
    }
    // Nodes tested so far: culled ones grey, wrong ones red; the current one bold.
    const rect = (r: number[], fill: string | null, stroke: string, width: number) => fillRect(g, view, r[0], r[1], r[2], r[3], fill, stroke, width);
    for (const e of events) {
      if (e.step !== 'node-culled' || e.reason !== 'hiz') continue;
      if (this.wrongNodes.has(e.node)) rect(e.rect, 'rgba(255, 107, 107, 0.35)', '#ff6b6b', 2);
      else rect(e.rect, 'rgba(140, 150, 170, 0.28)', 'rgba(140, 150, 170, 0.7)', 1);
    }
    const e = this.event();
    if (e && (e.step === 'node-visible' || e.step === 'node-culled') && e.rect[2] > e.rect[0] && !(e.step === 'node-culled' && e.reason === 'frustum')) {
      // The tiles the node is compared with: those its rectangle covers.
      const tx0 = Math.floor(e.rect[0] / tileSize), tx1 = Math.ceil(e.rect[2] / tileSize) - 1;
      const ty0 = Math.floor(e.rect[1] / tileSize), ty1 = Math.ceil(e.rect[3] / tileSize) - 1;
      g.save();
      g.setLineDash([5, 4]);
      fillRect(g, view, tx0 * tileSize, ty0 * tileSize, Math.min(HIZ_WIDTH, (tx1 + 1) * tileSize), Math.min(HIZ_HEIGHT, (ty1 + 1) * tileSize), null, '#ffcb6b', 1.5);
      g.restore();
    }
    if (e && (e.step === 'node-visible' || e.step === 'node-culled') && e.rect[2] > e.rect[0]) {
      const wrong = e.step === 'node-culled' && this.wrongNodes.has(e.node);
      rect(e.rect, null, e.step === 'node-visible' ? '#9be37a' : wrong ? '#ff6b6b' : '#c9d1dc', 3);
    }
    if (e?.step === 'tile-write') {
      const x0 = e.tileX * tileSize, y0 = e.tileY * tileSize;
      fillRect(g, view, x0, y0, Math.min(HIZ_WIDTH, x0 + tileSize), Math.min(HIZ_HEIGHT, y0 + tileSize), null, '#ffb454', 3);
    }
    // At the end, every wrong cull is outlined whatever the step.
    if (this.cursor.index === this.cursor.length) for (const w of check.wrong) rect(w.rect, null, '#ff6b6b', 2.5);
  }

  /** The world: the scene (the wall see-through), the Z-buffer's camera as a frustum. */
  private build3d(): void {
    const view = this.view3d!;
    const group = new THREE.Group();
    group.add(meshObject(hizScene().mesh, 0.55));
    const camera = hizCamera();
    camera.far = 7.5;
    camera.updateProjectionMatrix();
    const helper = new THREE.CameraHelper(camera);
    helper.setColors(new THREE.Color(0x5fb3ff), new THREE.Color(0x5fb3ff), new THREE.Color(0x5fb3ff), new THREE.Color(0x56627a), new THREE.Color(0x56627a));
    group.add(helper);
    view.scene.add(group, this.dynamic);
    const b = octree().data.bounds;
    group.add(boxEdges(b, 0x3a4558));
    view.frameBox(new THREE.Vector3(b.min[0], b.min[1], b.min[2]), new THREE.Vector3(b.max[0], b.max[1], 6));
  }

  /** Nodes tested so far: leaves drawn green, subtrees culled grey, wrong culls red, the current node orange. */
  private update3d(): void {
    const view = this.view3d;
    if (!view || !this.check) return;
    view.clearGroup(this.dynamic);
    for (const e of this.check.events.slice(0, this.cursor.index)) {
      // Drawn leaves that hold triangles (empty ones draw nothing and would only clutter the picture).
      if (e.step === 'node-visible' && e.leaf && octreeLeafCount(octree().data.nodes, e.node) > 0) this.dynamic.add(boxEdges({ min: e.min, max: e.max }, 0x5f8f4a));
      else if (e.step === 'node-culled' && e.reason === 'hiz') {
        this.dynamic.add(this.wrongNodes.has(e.node) ? voxel(e.min, e.max, 0xff6b6b, 0.75, true) : voxel(e.min, e.max, 0x8c96aa, 0.22, false));
      }
    }
    const e = this.event();
    if (e && (e.step === 'node-visible' || e.step === 'node-culled')) this.dynamic.add(boxEdges({ min: e.min, max: e.max }, 0xffb454));
    view.requestRender();
  }
}

/** The depth buffer as a grey image (nearer brighter), flipped so that pixel row 0 is at the bottom as in NDC. */
function depthImage(depth: Float64Array): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.width = HIZ_WIDTH;
  canvas.height = HIZ_HEIGHT;
  const g = canvas.getContext('2d')!;
  const img = g.createImageData(HIZ_WIDTH, HIZ_HEIGHT);
  let lo = Infinity, hi = -Infinity;
  for (const z of depth) if (z !== Infinity) { lo = Math.min(lo, z); hi = Math.max(hi, z); }
  for (let y = 0; y < HIZ_HEIGHT; y++) {
    for (let x = 0; x < HIZ_WIDTH; x++) {
      const z = depth[x + HIZ_WIDTH * y];
      const o = 4 * (x + HIZ_WIDTH * (HIZ_HEIGHT - 1 - y));
      const v = z === Infinity ? 16 : Math.round(230 - 170 * (hi > lo ? (z - lo) / (hi - lo) : 0));
      img.data[o] = v; img.data[o + 1] = v; img.data[o + 2] = z === Infinity ? 29 : v; img.data[o + 3] = 255;
    }
  }
  g.putImageData(img, 0, 0);
  return canvas;
}
