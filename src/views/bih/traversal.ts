/**
 * The BIH traversal widget: a ray stepped through a Bounding Interval
 * Hierarchy. At each inner node its TWO planes are drawn on its axis (clipL,
 * the left child's max; clipR, the right child's min) and the slab between
 * them shaded: a gap (empty space a ray can fall through, visiting neither
 * child) or an overlap (a ray may visit both). The ray carries tNear / tFar and
 * the children's clipped intervals; the interval stack is drawn beside the tree.
 * 3D: a mesh, the current node's box and its two planes as translucent quads.
 * The machinery (stepper, panels, ray, rebuilds) is the kit's SteppedWidget.
 */
import type * as THREE from 'three';
import traverseText from '../../core/bih/traverse.ts?raw';
import { Bih, Bih2, bihTraverseSource, type BihTraverseEvent, type BihTree } from '../../core/bih';
import { randomBoxes2, type Box2 } from '../../core/scenes/scenes2d';
import { record } from '../../core/trace';
import type { AABB, Ray } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { mesh, type MeshName } from '../base/meshes';
import { RAY_LINK_PARAMS, rayAcross } from '../base/ray-link';
import { EXERCISE_PARAMS, type ExerciseValues, type Question } from '../kit/exercise';
import { SteppedWidget, type Frame, type SteppedValues } from '../kit/stepped-widget';
import { StackPanel } from '../panels/stack-panel';
import { TreeDiagram, type NodeMark } from '../panels/tree-diagram';
import { defineWidget, type WidgetContext } from '../widget';
import { drawBih2d, LEFT_COLOUR, RIGHT_COLOUR } from './draw2d';
import type * as Draw3d from './draw3d';
import { S } from './strings';
import { bihBounds, bihWalk, decodeBih, fmt3, fmt4, type BihWalk } from './walk';

const MESHES = ['torus', 'teapot', 'bunny'];

export const bihTraversalWidget = defineWidget({
  name: 'bih-traversal',
  title: S.title,
  has3d: true,
  schema: {
    count: { kind: 'int', default: 10, min: 1, max: 300 },
    seed: { kind: 'int', default: 1, min: 0, max: 2 ** 31 - 1 },
    leaf: { kind: 'int', default: 1, min: 1, max: 16 },
    mesh: { kind: 'enum', default: 'torus', values: MESHES },
    ...RAY_LINK_PARAMS,
    ...EXERCISE_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create: (values, ctx) => new BihTraversalWidget(values, ctx),
});

type Values = SteppedValues & ExerciseValues & { count: number; seed: number; leaf: number; mesh: string };

/** The 2D scene of the widget: seeded boxes (the same as the e2e test builds). */
export function bihBoxes(count: number, seed: number): Box2[] {
  return randomBoxes2(count, seed, 0.16);
}

export const DEFAULT_BIH_RAY: Ray = { origin: [-0.05, 0.12, 0], direction: [1, 0.62, 0] };

const WORLD = { minX: -0.1, minY: -0.05, maxX: 1.05, maxY: 1.05 };

class BihTraversalWidget extends SteppedWidget<Values, BihTraverseEvent[], typeof Draw3d> {
  private readonly stack = new StackPanel(S.stack(), S.empty());
  private readonly diagram = new TreeDiagram(S.tree());
  private boxes: Box2[] = [];
  private bih2: Bih2 | null = null;
  private bih3: Bih | null = null;
  private tree!: BihTree;
  private nodeBoxes: Float64Array = new Float64Array(0);
  private path: string[] = [];

  constructor(v: Values, ctx: WidgetContext) {
    super(v, ctx, {
      name: 'bih-traversal', errorId: 'bih-error', sources: [{ path: bihTraverseSource, text: traverseText }],
      view2d: { world: WORLD, label: S.picture2d(), height: 460 }, view3d: { label: S.picture3d(), height: 460 },
      load3d: () => import('./draw3d'),
    }, []);
    const count = { label: S.boxes(), min: 1, max: 300, testId: 'bih-count', width: '5em', sceneChanged: true };
    const seed = { label: t('seed', 'зерно'), min: 0, max: 2 ** 31 - 1, testId: 'bih-seed', width: '5em', sceneChanged: true };
    const swatch = (colour: string, text: string) => el('span', {}, el('i', { style: `background: ${colour}` }), text);
    this.mount(this.is3d ? S.lead3d() : S.lead2d(),
      this.is3d ? [this.select('mesh', S.mesh(), MESHES, 'bih-mesh')] : [
        this.wholeNumber('count', { ...count, invalid: () => S.wholeUpTo(count.label, count.max) }),
        this.wholeNumber('seed', { ...seed, invalid: () => S.wholeUpTo(seed.label, seed.max) }),
      ],
      el('div', { class: 'split-view' },
        el('div', {}, this.picture, el('p', { class: 'bsp-legend' },
          swatch(LEFT_COLOUR, S.legend.clipL()), swatch(RIGHT_COLOUR, S.legend.clipR()),
          swatch('rgba(155, 227, 122, 0.7)', S.legend.gap()), swatch('rgba(199, 146, 234, 0.8)', S.legend.overlap()))),
        el('div', { class: 'side' }, this.stack.element, this.diagram.element)),
      this.stepper.element,
      el('div', { class: 'panels' }, this.code[0].element, this.state.element));
  }

  /** 3D: a BIH over the mesh (a new mesh takes the default ray); 2D: over seeded boxes (a new scene keeps the ray). */
  protected build(sceneChanged: boolean): Ray {
    let ray: Ray;
    if (this.is3d) {
      this.bih3 = new Bih(mesh(this.v.mesh as MeshName), { maxLeafSize: 4 });
      this.tree = this.bih3.tree;
      const fallback = rayAcross(bihBounds(this.tree), [-1.1, 0.35, 0.8], [0.05, 0.02, 0]);
      ray = sceneChanged ? fallback : this.linkRay(fallback);
    } else {
      this.boxes = bihBoxes(this.v.count, this.v.seed);
      this.bih2 = new Bih2({ boxes: this.boxes }, { maxLeafSize: this.v.leaf });
      this.tree = this.bih2.tree;
      ray = sceneChanged ? this.ray : this.linkRay(DEFAULT_BIH_RAY);
    }
    this.nodeBoxes = this.tree.nodeBoxes();
    const { parent, path } = decodeBih(this.tree);
    this.path = path;
    const short = (n: number) => (path[n].length <= 3 ? path[n] : `…${path[n].slice(-2)}`);
    this.diagram.setTree(Array.from({ length: this.tree.nodeCount }, (_, n) => {
      const leaf = this.tree.isLeaf(n);
      return { id: n, parent: parent[n], label: n === 0 ? t('root', 'корень') : leaf && this.tree.leafCount(n) === 0 ? '∅' : short(n), leaf };
    }));
    return ray;
  }

  protected record(ray: Ray): BihTraverseEvent[] {
    const walk = (trace: (e: BihTraverseEvent) => void) =>
      (this.is3d ? this.bih3!.intersectTraced(ray, trace) : this.bih2!.intersect(ray, trace));
    return record<BihTraverseEvent, unknown>(walk).events;
  }

  private label(node: number): string {
    return this.path[node] || t('root', 'корень');
  }

  protected frame(index: number): Frame {
    const w = bihWalk(this.recording, index), e = w.event;
    const popped = e?.step === 'pop' ? this.label(e.node) : null;
    this.stack.show(w.stack.map((s) => ({ label: this.label(s.node), detail: `[${fmt4(s.tNear)}, ${fmt4(s.tFar)}]` })), popped);
    const marks = new Map<number, NodeMark>();
    for (const n of w.visited) marks.set(n, 'visited');
    for (const s of w.stack) marks.set(s.node, 'stack');
    if (e) marks.set(e.node, e.step === 'hit' ? 'hit' : 'current');
    this.diagram.mark(marks);
    const v = e?.step === 'visit' ? e : null;
    // The root's planes as the core stores them, for a test to compare.
    if (v) Object.assign(this.element.dataset, { clipL: String(v.clipL), clipR: String(v.clipR), node: String(v.node) });
    else for (const key of ['clipL', 'clipR', 'node']) delete this.element.dataset[key];
    const gap = v ? v.clipR - v.clipL : NaN;
    const between = !Number.isFinite(gap) ? S.row.emptyCut()
      : gap > 0 ? S.row.gap(fmt4(gap)) : gap < 0 ? S.row.overlap(fmt4(-gap)) : S.row.touching();
    return {
      caption: this.caption(e),
      steps: [e?.step ?? null],
      rows: [
        [S.row.step(), e?.step ?? S.row.start()],
        [S.row.node(), e ? this.label(e.node) : '—'],
        [S.row.axis(), v ? 'xyz'[v.axis] : '—'],
        ['clipL', v ? fmt4(v.clipL) : '—'],
        ['clipR', v ? fmt4(v.clipR) : '—'],
        [S.row.between(), v ? between : '—'],
        ['[tNear, tFar]', w.interval ? `[${fmt4(w.interval[0])}, ${fmt4(w.interval[1])}]` : '—'],
        [S.row.bestHit(), w.hit ? `t = ${fmt4(w.hit.t)} (#${w.hit.item})` : '—'],
      ],
    };
  }

  private caption(e: BihTraverseEvent | null): string {
    const c = S.caption;
    if (!e) return c.start();
    const node = this.label(e.node);
    switch (e.step) {
      case 'visit': {
        const between = !Number.isFinite(e.gap) ? c.emptyCut()
          : e.gap > 0 ? c.gap(fmt3(e.gap)) : e.gap < 0 ? c.overlap(fmt3(-e.gap)) : c.coincide();
        return c.visit(node, 'xyz'[e.axis], fmt3(e.clipL), fmt3(e.clipR), between, fmt3(e.tNear), fmt3(e.tFar));
      }
      case 'push': return c.push(node, fmt3(e.tNear), fmt3(e.tFar));
      case 'pop': return e.skipped ? c.popSkipped(node, fmt3(e.tNear)) : c.pop(node, fmt3(e.tNear), fmt3(e.tFar));
      case 'leaf-test': return c.leaf(node, e.items.length, fmt3(e.tNear), fmt3(e.tFar));
      case 'hit': return c.hit(e.item, fmt3(e.t));
    }
  }

  protected override draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (this.bih2) drawBih2d(g, view, { boxes: this.boxes, tree: this.tree, nodeBoxes: this.nodeBoxes }, this.ray, this.walkNow());
  }

  protected override build3d(group: THREE.Group, d: typeof Draw3d): AABB {
    return d.buildBih3d(group, mesh(this.v.mesh as MeshName), this.tree);
  }

  protected override draw3d(group: THREE.Group, d: typeof Draw3d): void {
    if (this.bih3) d.drawBih3d(group, this.tree, this.nodeBoxes, this.ray, this.walkNow());
  }

  /**
   * The exercise: after a node's two planes are shown, which children the ray's interval meets. The trace's
   * next step says: a push (both, the far one waits), a pop (neither), or the one child's own step.
   */
  protected override question(index: number): Question | null {
    const here = this.recording[index - 1], next = this.recording[index];
    if (here?.step !== 'visit' || !next) return null;
    const x = S.exercise;
    return {
      prompt: x.prompt(this.label(here.node), fmt3(here.tNear), fmt3(here.tFar)),
      choices: [{ id: 'both', label: x.both() }, { id: 'one', label: x.one() }, { id: 'none', label: x.none() }],
      answer: next.step === 'push' ? 'both' : next.step === 'pop' ? 'none' : 'one',
    };
  }

  protected override outcome(): string {
    const hit = bihWalk(this.recording, this.recording.length).hit;
    return S.caption.done(hit ? hit.item : null, hit ? fmt3(hit.t) : '', hit ? this.pointAt(hit.t) : '');
  }

  private walkNow(): BihWalk {
    return bihWalk(this.recording, this.cursor.index);
  }
}
