/**
 * The octree traversal widget: the parametric algorithm of Revelles, Ureña &
 * Lastra 2000 stepped. 2D: the quadtree version over segments (the plane where
 * the paper draws it), the ray with tx0, ty0, txm, tym, tx1, ty1 marked;
 * 3D: nested cubes of an octree over a small mesh. Both: the exit table drawn
 * from the core's constant with the row (current sub-node) and column (exit
 * plane) lit, and the mirroring bits a. Code: traverse.ts or quadtreeTraverse.ts.
 * The machinery (stepper, panels, ray, rebuilds) is the kit's SteppedWidget.
 */
import type * as THREE from 'three';
import octreeText from '../../core/octree/traverse.ts?raw';
import quadText from '../../core/octree/quadtreeTraverse.ts?raw';
import {
  Octree, buildQuadtree, octreeCells, quadtreeCells, traverseQuadtree, exitTable, quadExitTable, END, QUAD_END, EXIT_PLANES,
  octreeTraverseSource, quadtreeTraverseSource, type QuadtreeData, type QuadtreeCell, type Ray2,
} from '../../core/octree';
import { randomSegments2 } from '../../core/scenes/scenes2d';
import { record } from '../../core/trace';
import type { AABB, Ray, Vec3 } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { fmt } from '../base/draw2d';
import { gridMesh, type GridMeshName } from '../base/meshes';
import { RAY_LINK_PARAMS } from '../base/ray-link';
import { EXERCISE_PARAMS, type ExerciseValues, type Question } from '../kit/exercise';
import { SteppedWidget, type Frame, type SteppedValues } from '../kit/stepped-widget';
import { defineWidget, type WidgetContext } from '../widget';
import { drawQuadtree2d } from './draw2d';
import type * as Draw3d from './draw3d';
import type { OctreeBox } from './draw3d';
import { ExitTablePanel } from './exit-table';
import { S } from './strings';
import { octreeWalk, type OctreeAnyEvent, type OctreeWalk } from './walk';

export const octreeTraversalWidget = defineWidget({
  name: 'octree-traversal',
  title: S.title,
  has3d: true,
  schema: {
    depth: { kind: 'int', default: 3, min: 1, max: 6 },
    mesh: { kind: 'enum', default: 'teapot', values: ['teapot', 'torus'] },
    ...RAY_LINK_PARAMS,
    ...EXERCISE_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create: (values, ctx) => new OctreeTraversalWidget(values, ctx),
});

type Values = SteppedValues & ExerciseValues & { depth: number; mesh: string };

const SEGMENTS = randomSegments2(14, 11, 0.28);
const RAY_2D: Ray = { origin: [-0.12, 0.08, 0], direction: [1, 0.62, 0] };
const WORLD = { minX: -0.16, minY: -0.04, maxX: 1.06, maxY: 1.06 };

class OctreeTraversalWidget extends SteppedWidget<Values, OctreeAnyEvent[], typeof Draw3d> {
  private readonly table: ExitTablePanel;
  private readonly aBits = el('div', { class: 'octree-abits', 'data-testid': 'octree-abits' });
  private quad: QuadtreeData | null = null;
  private quadCells: QuadtreeCell[] = [];
  private octree: Octree | null = null;
  private readonly boxes = new Map<number, OctreeBox>();

  constructor(v: Values, ctx: WidgetContext) {
    const height = ctx.keyboard === 'focus' ? 400 : 460;
    super(v, ctx, {
      name: 'octree-traversal', errorId: 'octree-error', keepStep: true,
      sources: [ctx.view === '3d' ? { path: octreeTraverseSource, text: octreeText } : { path: quadtreeTraverseSource, text: quadText }],
      view2d: { world: WORLD, label: S.picture2d(), height }, view3d: { label: S.picture3d(), height },
      load3d: () => import('./draw3d'),
    }, []);
    this.ray = RAY_2D;
    this.table = this.is3d
      ? new ExitTablePanel(S.table3d(), exitTable, EXIT_PLANES, END, 3, S.tableNote3d())
      : new ExitTablePanel(S.table2d(), quadExitTable, ['x', 'y'], QUAD_END, 2, S.tableNote2d());
    this.mount(this.is3d ? S.lead3d() : S.lead2d(), [
      this.wholeNumber('depth', {
        label: S.maxDepth(), aria: S.depth(), min: 1, max: 6, step: true, testId: 'octree-depth', invalid: S.badDepth, sceneChanged: false,
      }),
      this.is3d ? this.select('mesh', S.mesh(), ['teapot', 'torus'], 'octree-mesh') : null,
    ],
    el('div', { class: 'split-view' }, this.picture, el('div', { class: 'side' }, this.table.element, this.aBits)),
    this.stepper.element,
    el('div', { class: 'panels' }, this.code[0].element, this.state.element));
  }

  /** 3D: an octree over the mesh (a new mesh takes the default ray); 2D: a quadtree over seeded segments. */
  protected build(sceneChanged: boolean): Ray {
    if (this.is3d) {
      this.octree = new Octree(gridMesh(this.v.mesh as GridMeshName), { maxDepth: this.v.depth, leafSize: 4 });
      const cells = octreeCells(this.octree.data, false);
      this.boxes.clear();
      for (let i = 0; i < cells.count; i++) {
        const min = Array.from(cells.boxes.subarray(6 * i, 6 * i + 3)), max = Array.from(cells.boxes.subarray(6 * i + 3, 6 * i + 6));
        this.boxes.set(cells.nodes[i], { min, max, leaf: cells.leaf[i] === 1, depth: cells.depths[i] });
      }
      return sceneChanged ? this.defaultRay3() : this.linkRay(this.defaultRay3());
    }
    this.quad = buildQuadtree(SEGMENTS, { maxDepth: this.v.depth, leafSize: 1 });
    this.quadCells = quadtreeCells(this.quad);
    return this.linkRay(this.ray);
  }

  /** From the upper left front, down and to the right: mirrored on y, so a shows a bit. */
  private defaultRay3(): Ray {
    const b = this.octree!.data.bounds;
    const c = [0, 1, 2].map((k) => (b.min[k] + b.max[k]) / 2);
    const size = b.max[0] - b.min[0];
    const origin: Vec3 = [c[0] - size * 1.1, c[1] + size * 0.5, c[2] + size * 0.9];
    return { origin, direction: [c[0] + size * 0.08 - origin[0], c[1] - size * 0.04 - origin[1], c[2] - size * 0.02 - origin[2]] };
  }

  protected record(ray: Ray): OctreeAnyEvent[] {
    if (this.is3d) return record<OctreeAnyEvent, unknown>((trace) => this.octree!.intersectTraced(ray, trace)).events;
    const ray2: Ray2 = { origin: [ray.origin[0], ray.origin[1]], direction: [ray.direction[0], ray.direction[1]] };
    return record<OctreeAnyEvent, unknown>((trace) => traverseQuadtree(this.quad!, ray2, trace)).events;
  }

  protected frame(index: number): Frame {
    const f = octreeWalk(this.recording, index), e = f.event;
    const dims = this.is3d ? 3 : 2;
    const names = ['x', 'y', 'z'].slice(0, dims);
    const tm = f.tm.get(f.parent >= 0 ? f.parent : f.node) ?? (e?.step === 'enter-child' && 'tm' in e ? e.tm : null);
    const column = this.is3d ? EXIT_PLANES[f.column] : names[f.column];
    const next = f.next === (this.is3d ? END : QUAD_END) ? 'End' : f.next;
    this.table.light(f.row, f.column);
    this.showBits(f.a, dims);
    return {
      caption: this.caption(f),
      steps: [e?.step ?? null],
      rows: [
        [S.row.step(), e?.step ?? S.row.start()],
        [S.row.node(), f.node >= 0 ? `#${f.node}` : '—'],
        ...names.map((n, k) => [`t${n}0, t${n}1`, f.t0 && f.t1 ? `${fmt(f.t0[k])}, ${fmt(f.t1[k])}` : '—'] as [string, string]),
        ...names.map((n, k) => [`t${n}m`, tm ? fmt(tm[k]) : '—'] as [string, string]),
        ['a', `${f.a.toString(2).padStart(dims, '0')} (${f.a})`],
        [S.row.parent(), f.parent >= 0 ? `#${f.parent}` : '—'],
        [S.row.childEntry(), Number.isNaN(f.childEntry) ? '—' : fmt(f.childEntry, 6)],
        [S.row.exitTable(), f.row >= 0 ? `[${f.row}][${column}] = ${next}` : '—'],
        [S.row.hit(), f.hit ? `t = ${fmt(f.hit.t)} (#${f.hit.id})` : '—'],
      ],
    };
  }

  /** The mirroring bits a, one box an axis: lit where that direction component is negative. */
  private showBits(a: number, dims: number): void {
    const weights = dims === 3 ? [4, 2, 1] : [2, 1];
    this.aBits.replaceChildren(
      el('header', { class: 'panel-title' }, S.bits.title()),
      el('div', { class: 'octree-abits-row' }, ...['x', 'y', 'z'].slice(0, dims).map((n, k) => {
        const on = (a & weights[k]) !== 0;
        return el('span', { class: `octree-abit${on ? ' on' : ''}`, title: on ? S.bits.on(n) : S.bits.off(n) },
          el('b', {}, on ? '1' : '0'), el('small', {}, `${n} (${weights[k]})`));
      })),
      el('p', { class: 'octree-exit-note' }, S.bits.note()));
  }

  private caption(f: OctreeWalk): string {
    const c = S.caption, e = f.event;
    const bin = (x: number) => x.toString(2).padStart(this.is3d ? 3 : 2, '0');
    const end = this.is3d ? END : QUAD_END;
    const entry = (t0: number[]) => fmt(Math.max(...t0));
    if (!e) return c.start();
    switch (e.step) {
      case 'mirror': return e.a ? c.mirrored(bin(e.a)) : c.notMirrored();
      case 'miss-root': return c.missRoot();
      case 'enter-node': return e.leaf ? c.enterLeaf(e.node, e.depth, entry(e.t0))
        : c.enterNode(e.node, e.depth, e.t0.map((x) => fmt(x)).join(', '), e.t1.map((x) => fmt(x)).join(', '));
      case 'skip-node': return c.skipNode(e.node);
      case 'stop': return c.stop(e.node, fmt(e.tEntry), fmt(e.t));
      case 'leaf-test': return 'segments' in e ? c.leafSegments(e.node, e.segments.length) : c.leafTriangles(e.node, e.triangles.length);
      case 'mailbox-skip': return c.mailboxSkip(e.triangle);
      case 'test-triangle': return e.hit ? c.testHit(e.triangle, fmt(e.t)) : c.testMiss(e.triangle);
      case 'hit': return c.hit(fmt(e.t));
      case 'first-node': {
        const plane = 'entryPlane' in e ? e.entryPlane : e.entry === 'x' ? c.lineX() : c.lineY();
        return c.firstNode(plane, e.child, bin(e.child), e.realChild);
      }
      case 'exit-table': {
        const col = this.is3d ? EXIT_PLANES[e.column] : ['x', 'y'][e.column];
        return c.exitTable(e.row, col, e.next === end ? 'End' : String(e.next), e.next === end);
      }
      case 'enter-child': return c.enterChild(e.child, e.realChild, e.childNode, entry(e.t0));
      case 'exit-node': return c.exitNode(e.node);
    }
    return '';
  }

  /** The exercise: before each exit-table lookup, which entry of the current sub-node's row comes next. */
  protected override question(index: number): Question | null {
    const next = this.recording[index];
    if (next?.step !== 'exit-table') return null;
    const end = this.is3d ? END : QUAD_END;
    const row = (this.is3d ? exitTable : quadExitTable)[next.row];
    const values = [...new Set(row)].sort((a, b) => a - b);
    if (values.length < 2) return null;   // the last sub-node: only End, nothing to predict
    return {
      prompt: S.exercise.prompt(next.row),
      choices: values.map((v) => ({ id: String(v), label: v === end ? 'End' : S.exercise.subNode(v) })),
      answer: String(next.next),
    };
  }

  protected override outcome(): string {
    const hit = octreeWalk(this.recording, this.recording.length).hit, c = S.caption;
    if (!hit) return c.done(null, '', '');
    return c.done(this.is3d ? c.triangle(hit.id) : c.segment(hit.id), fmt(hit.t), this.pointAt(hit.t));
  }

  protected override draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (this.quad) drawQuadtree2d(g, view, this.quadCells, SEGMENTS, this.ray, octreeWalk(this.recording, this.cursor.index));
  }

  protected override build3d(group: THREE.Group, d: typeof Draw3d): AABB {
    return d.buildOctree3d(group, gridMesh(this.v.mesh as GridMeshName), this.octree!);
  }

  protected override draw3d(group: THREE.Group, d: typeof Draw3d): void {
    const mesh = gridMesh(this.v.mesh as GridMeshName);
    if (this.octree) d.drawOctree3d(group, mesh, this.octree, this.boxes, this.ray, octreeWalk(this.recording, this.cursor.index));
  }
}
