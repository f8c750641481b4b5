/**
 * The grid DDA widget (Amanatides & Woo 1987): a ray walked through a regular
 * grid cell by cell. 2D: a room of walls in one layer of cells, the cells lit
 * in walk order, the next crossings tMax.x and tMax.y marked on the ray, the
 * mailbox skips named; drag the ray's origin or direction. 3D: a small mesh,
 * the voxels walked so far as translucent cubes; click the model to aim.
 * Code: traverse.ts (the walk and the triangle tests) and dda.ts (the step).
 * The machinery (stepper, panels, ray, rebuilds) is the kit's SteppedWidget.
 */
import type * as THREE from 'three';
import traverseText from '../../core/grid/traverse.ts?raw';
import ddaText from '../../core/grid/dda.ts?raw';
import { UniformGrid, gridDdaSource, gridTraverseSource, type GridTraversalEvent } from '../../core/grid';
import { record } from '../../core/trace';
import type { AABB, Ray, Vec3 } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { fmt } from '../base/draw2d';
import { el } from '../base/dom';
import { RAY_LINK_PARAMS, rayAcross } from '../base/ray-link';
import { EXERCISE_PARAMS, type ExerciseValues, type Question } from '../kit/exercise';
import { SteppedWidget, type Frame, type SteppedValues } from '../kit/stepped-widget';
import { defineWidget, type WidgetContext } from '../widget';
import { drawGrid2d } from './draw2d';
import type * as Draw3d from './draw3d';
import { GRID_RAY_2D, gridMesh, wallMesh, type GridMeshName } from './scenes';
import { S } from './strings';
import { AXES, gridWalk, type GridWalk } from './walk';

export const gridDdaWidget = defineWidget({
  name: 'grid-dda',
  title: S.title,
  has3d: true,
  schema: {
    resolution: { kind: 'int', default: 8, min: 1, max: 64 },
    mesh: { kind: 'enum', default: 'teapot', values: ['teapot', 'torus'] },
    ...RAY_LINK_PARAMS,
    ...EXERCISE_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create: (values, ctx) => new GridDdaWidget(values, ctx),
});

type Values = SteppedValues & ExerciseValues & { resolution: number; mesh: string };

const WORLD = { minX: -0.22, minY: -0.04, maxX: 1.04, maxY: 1.04 };

class GridDdaWidget extends SteppedWidget<Values, GridTraversalEvent[], typeof Draw3d> {
  private grid: UniformGrid | null = null;

  constructor(v: Values, ctx: WidgetContext) {
    const slide = ctx.keyboard === 'focus';
    super(v, ctx, {
      name: 'grid-dda', errorId: 'grid-error', keepStep: true,
      sources: [{ path: gridTraverseSource, text: traverseText }, { path: gridDdaSource, text: ddaText }],
      view2d: { world: WORLD, label: S.picture2d(), height: slide ? 420 : 540 },
      view3d: { label: S.picture3d(), height: slide ? 400 : 460 },
      load3d: () => import('./draw3d'),
    }, []);
    this.ray = GRID_RAY_2D;
    const [traverseCode, ddaCode] = this.code;
    this.mount(this.is3d ? S.lead3d() : S.lead2d(), [
      this.wholeNumber('resolution', {
        label: S.cellsPerAxis(), aria: S.resolution(), min: 1, max: 64, step: true, testId: 'grid-resolution',
        invalid: S.badResolution, sceneChanged: false,
      }),
      this.is3d ? this.select('mesh', S.mesh(), ['teapot', 'torus'], 'grid-mesh') : null,
    ],
    this.picture,
    this.stepper.element,
    el('div', { class: 'panels' }, traverseCode.element, el('div', { class: 'grid-side' }, this.state.element, ddaCode.element)));
  }

  /** 3D: a grid over the mesh (a new mesh takes the default ray); 2D: over the room's walls, one layer of cells. */
  protected build(sceneChanged: boolean): Ray {
    const r = this.v.resolution;
    if (this.is3d) {
      this.grid = new UniformGrid(gridMesh(this.v.mesh as GridMeshName), { resolution: r });
      const fallback = rayAcross(this.grid.data.bounds, [-1.0, 0.45, 0.7], [0.1, 0.05, 0]);
      return sceneChanged ? fallback : this.linkRay(fallback);
    }
    this.grid = new UniformGrid(wallMesh(), { resolution: r, nz: 1 });
    return this.linkRay(this.ray);
  }

  protected record(ray: Ray): GridTraversalEvent[] {
    return record<GridTraversalEvent, unknown>((trace) => this.grid!.intersectTraced(ray, trace)).events;
  }

  protected frame(index: number): Frame {
    const s = gridWalk(this.recording, index), e = s.event;
    const dims = this.is3d ? 3 : 2;
    const vec = (x: Vec3 | null) => (x ? `(${x.slice(0, dims).map((n) => fmt(n)).join(', ')})` : '—');
    const cell = (c: Vec3 | null) => (c ? `(${c.slice(0, dims).join(', ')})` : '—');
    const list = (tris: number[]) => tris.map((x) => `#${x}`).join(' ');
    const here = s.skipped.length ? ` (${S.row.here()}: ${list(s.skipped)})` : '';
    return {
      caption: this.caption(s),
      // The DDA's own lines: its set-up, and the branch of the axis stepped.
      steps: [e?.step ?? null, e?.step === 'enter-grid' ? 'dda-setup' : e?.step === 'step' ? `dda-step-${AXES[e.axis]}` : null],
      rows: [
        [S.row.step(), e?.step ?? S.row.start()],
        [S.row.cell(), cell(s.current)],
        [S.row.cellsVisited(), s.cells.length],
        ['tEnter', fmt(s.tEnter)],
        ['tMax', vec(s.tMax)],
        ['tDelta', vec(s.tDelta)],
        [S.row.axisStepped(), s.stepAxis >= 0 ? AXES[s.stepAxis] : '—'],
        [S.row.testedHere(), s.tested.length ? list(s.tested) : '—'],
        [S.row.mailboxSkips(), `${s.skipsSoFar}${here}`],
        [S.row.triangleTests(), s.testsSoFar],
        [S.row.bestHit(), s.best ? `${fmt(s.best.t)} (#${s.best.triangle})` : '—'],
      ],
    };
  }

  private caption(s: GridWalk): string {
    const c = S.caption, e = s.event;
    const dims = this.is3d ? 3 : 2;
    const cell = (x: Vec3) => `(${x.slice(0, dims).join(', ')})`;
    const tri = (x: number) => S.triangle(x, this.is3d);
    if (!e) return c.start();
    switch (e.step) {
      case 'miss-grid': return c.missGrid();
      case 'enter-grid': return c.enterGrid(fmt(e.tEnter), cell(e.cell));
      case 'visit-cell': return e.triangles.length
        ? c.visitCell(cell(e.cell), e.triangles.length, fmt(e.tEnter), fmt(e.tExit)) : c.emptyCell(cell(e.cell));
      case 'mailbox-skip': return c.mailboxSkip(tri(e.triangle));
      case 'test-triangle': return e.hit ? c.testHit(tri(e.triangle), fmt(e.t)) : c.testMiss(tri(e.triangle));
      case 'hit-found': return e.t >= s.tExit ? c.hitBeyond(fmt(e.t), fmt(s.tExit)) : c.hit(fmt(e.t), tri(e.triangle));
      case 'stop': return c.stop(fmt(e.t), fmt(e.tExit));
      case 'step': {
        const other = [0, 1, 2].filter((k) => k !== e.axis && k < dims).map((k) => `tMax.${AXES[k]}`).join(', ');
        return c.step(AXES[e.axis], other, cell(e.cell), fmt(e.tMax[e.axis]));
      }
      case 'leave-grid': return c.leaveGrid(cell(e.cell), s.best !== null);
    }
  }

  /** The exercise: before each DDA step, the cells one step along each axis the ray moves on; the trace's step is the answer. */
  protected override question(index: number): Question | null {
    const next = this.recording[index];
    if (next?.step !== 'step') return null;
    const dims = this.is3d ? 3 : 2;
    const cell = (c: readonly number[]) => `(${c.slice(0, dims).join(', ')})`;
    const choices = [0, 1, 2].slice(0, dims).filter((k) => this.ray.direction[k] !== 0).map((k) => {
      const to = next.from.slice() as number[];
      to[k] += Math.sign(this.ray.direction[k]);
      return { id: String(k), label: S.exercise.along(AXES[k], cell(to)) };
    });
    return { prompt: S.exercise.prompt(cell(next.from)), choices, answer: String(next.axis) };
  }

  /** A click in the picture while a question is open: the axis whose neighbour cell was clicked, if any. */
  protected override pick(x: number, y: number): string | null {
    const next = this.recording[this.cursor.index];
    if (!this.grid || next?.step !== 'step' || this.is3d) return null;
    const { min } = this.grid.data.bounds, [cx, cy] = this.grid.data.cellSize;
    const i = Math.floor((x - min[0]) / cx), j = Math.floor((y - min[1]) / cy);
    for (const k of [0, 1]) {
      const to = [next.from[0], next.from[1]];
      to[k] += Math.sign(this.ray.direction[k]);
      if (this.ray.direction[k] !== 0 && to[0] === i && to[1] === j) return String(k);
    }
    return null;
  }

  protected override outcome(): string {
    const best = gridWalk(this.recording, this.recording.length).best;
    return best ? S.caption.done(S.triangle(best.triangle, this.is3d), fmt(best.t), this.pointAt(best.t)) : S.caption.done(null, '', '');
  }

  private walkNow(): GridWalk {
    return gridWalk(this.recording, this.cursor.index);
  }

  /** The tooltip: a cell's triangles. */
  protected override hover(x: number, y: number): string | null {
    const g = this.grid;
    if (!g) return null;
    const { min, max } = g.data.bounds;
    if (x < min[0] || x > max[0] || y < min[1] || y > max[1]) return null;
    const [i, j] = g.cellOf([x, y, 0]);
    return S.hover(i, j, Array.from(g.cellTriangles(i, j, 0)).map((tri) => `#${tri}`).join(' '));
  }

  protected override draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (this.grid) drawGrid2d(g, view, this.grid, this.ray, this.walkNow());
  }

  protected override build3d(group: THREE.Group, d: typeof Draw3d): AABB {
    return d.buildGrid3d(group, gridMesh(this.v.mesh as GridMeshName), this.grid!);
  }

  protected override draw3d(group: THREE.Group, d: typeof Draw3d): void {
    if (this.grid) d.drawGrid3d(group, gridMesh(this.v.mesh as GridMeshName), this.grid, this.ray, this.walkNow());
  }
}
