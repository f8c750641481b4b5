/**
 * The grid DDA widget (Amanatides & Woo 1987): a ray walked through a regular
 * grid cell by cell. 2D: a room of walls in one layer of cells, the cells lit
 * in walk order, the next crossings tMax.x and tMax.y marked on the ray, the
 * mailbox skips named; drag the ray's origin or direction. 3D: a small mesh,
 * the voxels walked so far as translucent cubes; click the model to aim.
 * Code: traverse.ts (the walk and the triangle tests) and dda.ts (the step).
 */
import * as THREE from 'three';
import traverseSource from '../../core/grid/traverse.ts?raw';
import ddaSource from '../../core/grid/dda.ts?raw';
import { UniformGrid, type GridTraversalEvent } from '../../core/grid';
import { record } from '../../core/trace';
import type { Ray, Vec3 } from '../../core/types';
import { RAY_LINK_PARAMS, rayAcross, rayFromLink } from '../base/ray-link';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { ThreeView } from '../base/three-view';
import { el, selectField } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { drawRay, rayDrag } from '../base/ray2d';
import { meshObject, boxEdges, dot, orderColorHex, rayLine, trianglesObject, voxel } from '../base/three-parts';
import { GRID_RAY_2D, GRID_WALLS, gridMesh, wallMesh, type GridMeshName } from './scenes';
import { fillRect, fmt, label, line, orderColor } from '../base/draw2d';

export const gridDdaWidget = defineWidget({
  name: 'grid-dda',
  title: { en: 'The 3D DDA: cell by cell along the ray', ru: 'Трёхмерный DDA: от ячейки к ячейке вдоль луча' },
  has3d: true,
  schema: {
    resolution: { kind: 'int', default: 8, min: 1, max: 64 },
    mesh: { kind: 'enum', default: 'teapot', values: ['teapot', 'torus'] },
    ...RAY_LINK_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new GridDdaWidget(values, ctx);
  },
});

interface Values { resolution: number; mesh: string; ox: number; oy: number; oz: number; dx: number; dy: number; dz: number; step: number }

/** What the picture shows after a given event: derived from the timeline up to there. */
interface WalkState {
  cells: Vec3[];
  current: Vec3 | null;
  tEnter: number;
  tExit: number;
  tMax: Vec3 | null;
  tDelta: Vec3 | null;
  tested: number[];
  skipped: number[];
  skipsSoFar: number;
  testsSoFar: number;
  best: { t: number; triangle: number } | null;
  stepAxis: number;
}

const AXES = ['x', 'y', 'z'];

class GridDdaWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(traverseSource, 'src/core/grid/traverse.ts');
  private readonly ddaCode = new CodePanel(ddaSource, 'src/core/grid/dda.ts');
  private readonly state = new StatePanel(t('State', 'Состояние'));
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'grid-error' });
  private view2d: Canvas2D | null = null;
  private view3d: ThreeView | null = null;
  private readonly group = new THREE.Group();
  private readonly dynamic = new THREE.Group();
  private grid: UniformGrid | null = null;
  private events: GridTraversalEvent[] = [];
  private ray: Ray = GRID_RAY_2D;
  private readonly is3d: boolean;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.is3d = ctx.view === '3d';
    const resolution = el('input', { type: 'number', min: 1, max: 64, step: 1, value: v.resolution, 'aria-label': t('resolution', 'разрешение'), 'data-testid': 'grid-resolution' });
    resolution.addEventListener('change', () => {
      const n = Number(resolution.value);
      if (!Number.isInteger(n) || n < 1 || n > 64) {
        this.error.textContent = t(`resolution must be a whole number from 1 to 64, got "${resolution.value}"`, `разрешение — целое число от 1 до 64, а не «${resolution.value}»`);
        return;
      }
      this.v.resolution = n;
      this.rebuild(false);
    });
    const controls = el('div', { class: 'operand-row' },
      el('label', { class: 'operand' }, el('span', {}, t('cells per axis', 'ячеек по оси')), resolution));
    if (this.is3d) {
      controls.append(selectField(t('mesh', 'модель'), ['teapot', 'torus'], v.mesh, (value) => { this.v.mesh = value; this.rebuild(true); }, 'grid-mesh'));
    }
    controls.append(this.error);
    let picture: HTMLElement;
    if (this.is3d) {
      this.view3d = new ThreeView(t('The mesh, the grid and the voxels the ray has walked', 'Модель, сетка и вокселы, пройденные лучом'), ctx.keyboard === 'focus' ? 400 : 460);
      this.view3d.scene.add(this.group, this.dynamic);
      this.view3d.renderer.domElement.addEventListener('click', (e) => this.aim(e));
      picture = this.view3d.element;
    } else {
      this.view2d = new Canvas2D({ world: { minX: -0.22, minY: -0.04, maxX: 1.04, maxY: 1.04 }, yUp: true, label: t('The grid, the walls and the ray', 'Сетка, стены и луч'), height: ctx.keyboard === 'focus' ? 420 : 540 });
      this.view2d.draw = (g, view) => this.draw2d(g, view);
      this.view2d.hover = (x, y) => this.hover(x, y);
      this.view2d.drag = rayDrag(this.view2d, () => this.ray, (ray) => { this.ray = ray; this.rerecord(Number.MAX_SAFE_INTEGER); });
      picture = this.view2d.element;
    }
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget grid-dda', 'data-widget': 'grid-dda' },
      el('p', { class: 'widget-lead' }, this.is3d
        ? t('Each step of the walk is one comparison of tMax values and one addition. Click the model to shoot a ray from the eye; drag to orbit.',
          'Каждый шаг обхода — одно сравнение значений tMax и одно сложение. Щёлкните по модели, чтобы пустить луч из глаза; тяните — вращение.')
        : t('Each step of the walk is one comparison of tMax.x with tMax.y and one addition of tDelta. Drag the red dot (origin) or the ring (direction).',
          'Каждый шаг обхода — одно сравнение tMax.x с tMax.y и одно сложение tDelta. Тяните красную точку (начало) или кольцо (направление).')),
      controls,
      picture,
      this.stepper.element,
      el('div', { class: 'panels' }, this.code.element, el('div', { class: 'grid-side' }, this.state.element, this.ddaCode.element)));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rebuild(false);
    this.cursor.seek(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view2d?.dispose();
    this.view3d?.dispose();
  }

  private rebuild(sceneChanged: boolean): void {
    try {
      const r = this.v.resolution;
      if (this.is3d) {
        this.grid = new UniformGrid(gridMesh(this.v.mesh as GridMeshName), { resolution: r });
        this.ray = sceneChanged ? this.defaultRay3() : this.linkRay(this.defaultRay3());
        this.build3d();
      } else {
        this.grid = new UniformGrid(wallMesh(), { resolution: r, nz: 1 });
        this.ray = this.linkRay(this.ray);
      }
      this.error.textContent = '';
      this.rerecord(sceneChanged ? 0 : this.cursor.index);
    } catch (error) {
      this.error.textContent = (error as Error).message;
    }
  }

  private linkRay(fallback: Ray): Ray {
    return rayFromLink(this.v, this.is3d, fallback);
  }

  private defaultRay3(): Ray {
    return rayAcross(this.grid!.data.bounds, [-1.0, 0.45, 0.7], [0.1, 0.05, 0]);
  }

  private rerecord(step: number): void {
    try {
      this.events = record<GridTraversalEvent, unknown>((trace) => this.grid!.intersectTraced(this.ray, trace)).events;
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private event(): GridTraversalEvent | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  /** Folds the events up to the cursor into what is drawn (no algorithm: only bookkeeping of the recorded steps). */
  private walkState(): WalkState {
    const s: WalkState = { cells: [], current: null, tEnter: NaN, tExit: NaN, tMax: null, tDelta: null, tested: [], skipped: [], skipsSoFar: 0, testsSoFar: 0, best: null, stepAxis: -1 };
    for (const e of this.events.slice(0, this.cursor.index)) {
      switch (e.step) {
        case 'enter-grid': s.current = e.cell; s.tEnter = e.tEnter; s.tMax = e.tMax; s.tDelta = e.tDelta; break;
        case 'visit-cell': s.cells.push(e.cell); s.current = e.cell; s.tEnter = e.tEnter; s.tExit = e.tExit; s.tMax = e.tMax; s.tDelta = e.tDelta; s.tested = []; s.skipped = []; s.stepAxis = -1; break;
        case 'mailbox-skip': s.skipped.push(e.triangle); s.skipsSoFar++; break;
        case 'test-triangle': s.tested.push(e.triangle); s.testsSoFar++; break;
        case 'hit-found': s.best = { t: e.t, triangle: e.triangle }; break;
        case 'step': s.current = e.cell; s.tMax = e.tMax; s.tDelta = e.tDelta; s.stepAxis = e.axis; break;
        default: break;
      }
    }
    return s;
  }

  private show(): void {
    const e = this.event();
    const s = this.walkState();
    this.code.show(e?.step ?? null);
    this.ddaCode.show(e?.step === 'enter-grid' ? 'dda-setup' : e?.step === 'step' ? `dda-step-${AXES[e.axis]}` : null);
    this.stepper.caption(this.caption(e, s));
    const dims = this.is3d ? 3 : 2;
    const vec = (x: Vec3 | null) => (x ? `(${x.slice(0, dims).map((n) => fmt(n)).join(', ')})` : '—');
    const cell = (c: Vec3 | null) => (c ? `(${c.slice(0, dims).join(', ')})` : '—');
    const rows: [string, string | number][] = [
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('cell', 'ячейка'), cell(s.current)],
      [t('cells visited', 'ячеек пройдено'), s.cells.length],
      ['tEnter', fmt(s.tEnter)],
      ['tMax', vec(s.tMax)],
      ['tDelta', vec(s.tDelta)],
      [t('axis stepped', 'шаг по оси'), s.stepAxis >= 0 ? AXES[s.stepAxis] : '—'],
      [t('tested here', 'проверено здесь'), s.tested.length ? s.tested.map((x) => `#${x}`).join(' ') : '—'],
      [t('mailbox skips', 'пропуски по mailbox'), `${s.skipsSoFar}${s.skipped.length ? ` (${t('here', 'здесь')}: ${s.skipped.map((x) => `#${x}`).join(' ')})` : ''}`],
      [t('triangle tests', 'проверок треугольников'), s.testsSoFar],
      [t('best hit t', 'лучшее попадание t'), s.best ? `${fmt(s.best.t)} (#${s.best.triangle})` : '—'],
    ];
    this.state.show(rows);
    this.view2d?.requestDraw();
    this.update3d(s);
    const [ox, oy, oz] = this.ray.origin, [dx, dy, dz] = this.ray.direction;
    this.ctx.onState?.({ ...this.v, ox, oy, oz, dx, dy, dz, step: this.cursor.index });
  }

  private caption(e: GridTraversalEvent | null, s: WalkState): string {
    const dims = this.is3d ? 3 : 2;
    const cell = (c: Vec3) => `(${c.slice(0, dims).join(', ')})`;
    const wall = (tri: number) => (this.is3d ? `#${tri}` : t(`#${tri} (wall ${tri >> 1})`, `#${tri} (стена ${tri >> 1})`));
    if (!e) return t('Press → to clip the ray to the grid and find its first cell.', 'Нажмите →, чтобы обрезать луч по сетке и найти первую ячейку.');
    switch (e.step) {
      case 'miss-grid': return t('The ray misses the grid box: nothing to walk.', 'Луч не попадает в коробку сетки: обходить нечего.');
      case 'enter-grid': return t(
        `Set-up: the ray enters the grid at t = ${fmt(e.tEnter)} in cell ${cell(e.cell)}. tMax = where it crosses the next face on each axis; tDelta = the t between two faces.`,
        `Подготовка: луч входит в сетку при t = ${fmt(e.tEnter)} в ячейке ${cell(e.cell)}. tMax — где он пересечёт следующую грань по каждой оси; tDelta — t между двумя гранями.`);
      case 'visit-cell': return e.triangles.length
        ? t(`Cell ${cell(e.cell)} holds ${e.triangles.length} triangle(s); the ray is inside it for t in [${fmt(e.tEnter)}, ${fmt(e.tExit)}].`, `В ячейке ${cell(e.cell)} треугольников: ${e.triangles.length}; луч в ней при t из [${fmt(e.tEnter)}, ${fmt(e.tExit)}].`)
        : t(`Cell ${cell(e.cell)} is empty: go on.`, `Ячейка ${cell(e.cell)} пуста: идём дальше.`);
      case 'mailbox-skip': return t(`Triangle ${wall(e.triangle)} was already tested against this ray in an earlier cell: its mailbox holds this ray's id, so it is skipped.`,
        `Треугольник ${wall(e.triangle)} уже проверялся с этим лучом в прежней ячейке: в его «почтовом ящике» номер этого луча, пропускаем.`);
      case 'test-triangle': return e.hit
        ? t(`Test ${wall(e.triangle)}: hit at t = ${fmt(e.t)}.`, `Проверка ${wall(e.triangle)}: попадание при t = ${fmt(e.t)}.`)
        : t(`Test ${wall(e.triangle)}: no hit.`, `Проверка ${wall(e.triangle)}: мимо.`);
      case 'hit-found': return e.t >= s.tExit
        ? t(`The nearest hit so far, t = ${fmt(e.t)}, lies beyond this cell (exit ${fmt(s.tExit)}): a nearer one may still come in the next cells.`, `Ближайшее пока попадание, t = ${fmt(e.t)}, лежит за этой ячейкой (выход ${fmt(s.tExit)}): в следующих ячейках может найтись ближе.`)
        : t(`The nearest hit so far: t = ${fmt(e.t)}, triangle ${wall(e.triangle)}.`, `Ближайшее пока попадание: t = ${fmt(e.t)}, треугольник ${wall(e.triangle)}.`);
      case 'stop': return t(`The hit t = ${fmt(e.t)} lies before this cell's exit ${fmt(e.tExit)}: no later cell can hold a nearer one. Stop.`,
        `Попадание t = ${fmt(e.t)} раньше выхода из ячейки ${fmt(e.tExit)}: ни одна следующая ячейка не даст ближе. Стоп.`);
      case 'step': {
        const a = AXES[e.axis];
        const other = [0, 1, 2].filter((k) => k !== e.axis && k < dims).map((k) => `tMax.${AXES[k]}`).join(', ');
        return t(`tMax.${a} was the smallest (vs ${other}): step along ${a} to cell ${cell(e.cell)}, and tMax.${a} += tDelta.${a} = ${fmt(e.tMax[e.axis])}.`,
          `tMax.${a} меньше всех (против ${other}): шаг по ${a} в ячейку ${cell(e.cell)}, и tMax.${a} += tDelta.${a} = ${fmt(e.tMax[e.axis])}.`);
      }
      case 'leave-grid': return t(`The next step leaves the grid from ${cell(e.cell)}: the ray hits nothing${s.best ? ' nearer' : ''}.`, `Следующий шаг выводит из сетки из ${cell(e.cell)}: луч ни во что не попал.`);
    }
  }

  private hover(x: number, y: number): string | null {
    const g = this.grid;
    if (!g) return null;
    const { min, max } = g.data.bounds;
    if (x < min[0] || x > max[0] || y < min[1] || y > max[1]) return null;
    const [i, j] = g.cellOf([x, y, 0]);
    const tris = Array.from(g.cellTriangles(i, j, 0));
    return t(`cell (${i}, ${j}): ${tris.length ? tris.map((x) => `#${x}`).join(' ') : 'empty'}`, `ячейка (${i}, ${j}): ${tris.length ? tris.map((x) => `#${x}`).join(' ') : 'пусто'}`);
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const grid = this.grid;
    if (!grid) return;
    const s = this.walkState();
    const { min, max } = grid.data.bounds;
    const [nx, ny] = grid.data.resolution;
    const [cx, cy] = grid.data.cellSize;
    fillRect(g, view, min[0], min[1], max[0], max[1], 'rgba(255,255,255,0.02)');
    // Cells walked so far, numbered in order.
    s.cells.forEach((c, n) => {
      fillRect(g, view, min[0] + c[0] * cx, min[1] + c[1] * cy, min[0] + (c[0] + 1) * cx, min[1] + (c[1] + 1) * cy, orderColor(n, Math.max(2, s.cells.length), 0.28));
    });
    for (let i = 0; i <= nx; i++) line(g, view, min[0] + i * cx, min[1], min[0] + i * cx, max[1], '#3a4558', 1);
    for (let j = 0; j <= ny; j++) line(g, view, min[0], min[1] + j * cy, max[0], min[1] + j * cy, '#3a4558', 1);
    if (s.current) {
      const c = s.current;
      fillRect(g, view, min[0] + c[0] * cx, min[1] + c[1] * cy, min[0] + (c[0] + 1) * cx, min[1] + (c[1] + 1) * cy, null, '#ffb454', 3);
    }
    const size = Math.min(14, Math.max(9, view.scale * Math.min(cx, cy) * 0.28));
    s.cells.forEach((c, n) => label(g, view, min[0] + (c[0] + 0.5) * cx, min[1] + (c[1] + 0.5) * cy, String(n + 1), '#e6edf3', size));
    // The walls: tested ones yellow, mailbox-skipped ones violet and dashed, the best hit green.
    const tested = new Set(s.tested.map((x) => x >> 1));
    const skipped = new Set(s.skipped.map((x) => x >> 1));
    GRID_WALLS.forEach((w, i) => {
      const hit = s.best !== null && s.best.triangle >> 1 === i;
      const color = hit ? '#9be37a' : skipped.has(i) ? '#c792ea' : tested.has(i) ? '#ffcb6b' : '#c9d1dc';
      line(g, view, w.a[0], w.a[1], w.b[0], w.b[1], color, hit || tested.has(i) || skipped.has(i) ? 4 : 2.5, skipped.has(i) && !hit && !tested.has(i) ? [8, 5] : []);
      const mx = (w.a[0] + w.b[0]) / 2, my = (w.a[1] + w.b[1]) / 2;
      label(g, view, mx, my + 0.025, skipped.has(i) ? t(`wall ${i}: mailbox skip`, `стена ${i}: пропуск`) : `wall ${i}`.replace('wall', t('wall', 'стена')), color, 11);
    });
    // The ray with the next crossings: tMax.x and tMax.y (and tDelta as the gap to the crossing after).
    const e = this.event();
    const marks: { t: number; label: string; color: string }[] = [];
    if (!Number.isNaN(s.tEnter)) marks.push({ t: s.tEnter, label: 'tEnter', color: '#89ddff' });
    if (s.tMax && s.tDelta) {
      marks.push({ t: s.tMax[0], label: 'tMax.x', color: '#f07178' });
      marks.push({ t: s.tMax[1], label: 'tMax.y', color: '#5fb3ff' });
    }
    if (s.best) marks.push({ t: s.best.t, label: `hit ${fmt(s.best.t, 2)}`, color: '#9be37a' });
    const len = Math.hypot(this.ray.direction[0], this.ray.direction[1]) || 1;
    const end = e?.step === 'stop' && s.best ? Math.max(s.best.t, 0) : 2.2 / len;
    drawRay(g, view, this.ray, end, marks);
    // tDelta: a bracket from each tMax to the crossing after it, dashed, on the ray.
    if (s.tMax && s.tDelta) {
      const [ox, oy] = this.ray.origin, [dx, dy] = this.ray.direction;
      const colors = ['#f07178', '#5fb3ff'];
      for (let a = 0; a < 2; a++) {
        const t0 = s.tMax[a], t1 = t0 + s.tDelta[a];
        if (!Number.isFinite(t0) || !Number.isFinite(t1)) continue;
        // Above the ray for x, below it for y, so the two brackets never cover each other or the marks.
        const off = a === 0 ? 0.045 : -0.045;
        const px = -dy * off / len, py = dx * off / len;
        line(g, view, ox + dx * t0 + px, oy + dy * t0 + py, ox + dx * t1 + px, oy + dy * t1 + py, colors[a], 2, [5, 3]);
        line(g, view, ox + dx * t0, oy + dy * t0, ox + dx * t0 + px, oy + dy * t0 + py, colors[a], 1);
        line(g, view, ox + dx * t1, oy + dy * t1, ox + dx * t1 + px, oy + dy * t1 + py, colors[a], 1);
        label(g, view, ox + dx * (t0 + t1) / 2 + px * 1.6, oy + dy * (t0 + t1) / 2 + py * 1.6, `tDelta.${AXES[a]} = ${fmt(s.tDelta[a], 3)}`, colors[a], 11);
      }
    }
  }

  private build3d(): void {
    const view = this.view3d!;
    view.clearGroup(this.group);
    this.group.add(meshObject(gridMesh(this.v.mesh as GridMeshName), 0.5));
    const b = this.grid!.data.bounds;
    this.group.add(boxEdges(b, 0x56627a));
    view.frameBox(new THREE.Vector3(...b.min), new THREE.Vector3(...b.max));
  }

  private update3d(s: WalkState): void {
    const view = this.view3d;
    const grid = this.grid;
    if (!view || !grid) return;
    view.clearGroup(this.dynamic);
    const { min } = grid.data.bounds;
    const size = grid.data.cellSize;
    const box = (c: Vec3) => ({ lo: [0, 1, 2].map((k) => min[k] + c[k] * size[k]), hi: [0, 1, 2].map((k) => min[k] + (c[k] + 1) * size[k]) });
    s.cells.forEach((c, n) => {
      const { lo, hi } = box(c);
      this.dynamic.add(voxel(lo, hi, orderColorHex(n, Math.max(2, s.cells.length)), 0.16, true));
    });
    if (s.current) {
      const { lo, hi } = box(s.current);
      this.dynamic.add(boxEdges({ min: lo as Vec3, max: hi as Vec3 }, 0xffb454));
    }
    // The triangles this cell's step tested (yellow) and skipped by the mailbox (violet).
    const mesh = gridMesh(this.v.mesh as GridMeshName);
    if (s.tested.length) this.dynamic.add(trianglesObject(mesh, s.tested, 0xffcb6b, 0.85));
    if (s.skipped.length) this.dynamic.add(trianglesObject(mesh, s.skipped, 0xc792ea, 0.85));
    if (s.best) this.dynamic.add(trianglesObject(mesh, [s.best.triangle], 0x9be37a, 1));
    const b = grid.data.bounds;
    const extent = Math.max(...[0, 1, 2].map((k) => b.max[k] - b.min[k]));
    const len = Math.hypot(...this.ray.direction);
    const e = this.event();
    const end = e?.step === 'stop' && s.best ? s.best.t : (extent * 3) / len;
    this.dynamic.add(rayLine(this.ray.origin, this.ray.direction, end));
    if (s.best) {
      const p = [0, 1, 2].map((k) => this.ray.origin[k] + this.ray.direction[k] * s.best!.t);
      this.dynamic.add(dot(p, extent / 90, 0x9be37a));
    }
    view.requestRender();
  }

  private aim(event: MouseEvent): void {
    this.ray = this.view3d!.rayThroughPixel(event);
    this.rerecord(Number.MAX_SAFE_INTEGER);
  }
}
