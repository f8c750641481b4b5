/**
 * The kd-tree traversal widget: a ray stepped through the tree by the
 * lecture's three cases, with the stack drawn beside the tree and the source
 * line of traverse.ts lit. 2D: boxes or segments (the lecture's worked example
 * by default), drag the ray's origin or direction handle. 3D: a mesh, the
 * current cell and its split plane; click the model to shoot a ray from the eye.
 * The machinery (stepper, panels, ray, rebuilds) is the kit's SteppedWidget.
 */
import type * as THREE from 'three';
import traverseText from '../../core/kdtree/traverse.ts?raw';
import {
  KD_STRATEGIES, kdTraverseSource, type KdScene2, type KdStrategy, type KdTraversalEvent, type KdTreeAccelerator,
} from '../../core/kdtree';
import { record } from '../../core/trace';
import type { AABB, Ray } from '../../core/types';
import type { Canvas2D } from '../base/canvas2d';
import { t } from '../base/i18n';
import { el } from '../base/dom';
import { RAY_LINK_PARAMS, rayAcross } from '../base/ray-link';
import { EXERCISE_PARAMS, type ExerciseValues, type Question } from '../kit/exercise';
import { SteppedWidget, eventAt, type Frame, type SteppedValues } from '../kit/stepped-widget';
import { StackPanel } from '../panels/stack-panel';
import { TreeDiagram, type NodeMark } from '../panels/tree-diagram';
import { defineWidget, type WidgetContext } from '../widget';
import { drawKdTraversal2d } from './draw2d';
import type * as Draw3d from './draw3d';
import { decodeKdTree, diagramNodes, type KdViewNode } from './model';
import { buildMesh, buildScene2, mesh, scene2, type MeshName, type Scene2, type Scene2Name } from './scenes';
import { S } from './strings';

const STRATEGIES = KD_STRATEGIES.filter((s) => s !== 'vvh');

export const kdTraversalWidget = defineWidget({
  name: 'kd-traversal',
  title: S.title,
  has3d: true,
  schema: {
    scene: { kind: 'enum', default: 'lecture', values: ['lecture', 'boxes', 'segments'] },
    mesh: { kind: 'enum', default: 'torus', values: ['torus', 'teapot', 'bunny'] },
    // The lecture's worked example is an object-median tree, so median is the default build.
    strategy: { kind: 'enum', default: 'median', values: STRATEGIES },
    count: { kind: 'int', default: 24, min: 1, max: 400 },
    seed: { kind: 'int', default: 3, min: 0, max: 2 ** 31 - 1 },
    ...RAY_LINK_PARAMS,
    ...EXERCISE_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create: (values, ctx) => new KdTraversalWidget(values, ctx),
});

type Values = SteppedValues & ExerciseValues & { scene: string; mesh: string; strategy: string; count: number; seed: number };

const WORLD = { minX: -0.1, minY: -0.05, maxX: 1.05, maxY: 1.05 };
const fmt = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : String(x));

class KdTraversalWidget extends SteppedWidget<Values, KdTraversalEvent[], typeof Draw3d> {
  private readonly stack = new StackPanel(S.stack(), S.empty());
  private readonly diagram = new TreeDiagram(S.tree());
  private scene: Scene2 | null = null;
  private kd2: KdScene2 | null = null;
  private kd3: KdTreeAccelerator | null = null;
  private nodes: KdViewNode[] = [];

  constructor(v: Values, ctx: WidgetContext) {
    super(v, ctx, {
      name: 'kd-traversal', errorId: 'kd-error', sources: [{ path: kdTraverseSource, text: traverseText }],
      view2d: { world: WORLD, label: S.picture2d(), height: 440 }, view3d: { label: S.picture3d(), height: 440 },
      load3d: () => import('./draw3d'),
    }, []);
    this.mount(this.is3d ? S.lead3d() : S.lead2d(), [
      this.is3d ? this.select('mesh', S.mesh(), ['torus', 'teapot', 'bunny'], 'kd-mesh')
        : this.select('scene', S.scene(), ['lecture', 'boxes', 'segments'], 'kd-scene'),
      this.select('strategy', S.build(), STRATEGIES, 'kd-strategy'),
    ],
    el('div', { class: 'split-view' }, this.picture, el('div', { class: 'side' }, this.stack.element, this.diagram.element)),
    this.stepper.element,
    el('div', { class: 'panels' }, this.code[0].element, this.state.element));
  }

  /** Builds the tree for the chosen scene and build; keeps the ray from the link unless the scene changed. */
  protected build(sceneChanged: boolean): Ray {
    let ray: Ray;
    if (this.is3d) {
      this.kd3 = buildMesh(this.v.mesh as MeshName, this.v.strategy as KdStrategy);
      this.nodes = decodeKdTree(this.kd3.tree);
      const fallback = rayAcross(this.kd3.tree.bounds, [-1.1, 0.35, 0.8], [0.05, 0.02, 0]);
      ray = sceneChanged ? fallback : this.linkRay(fallback);
    } else {
      this.scene = scene2(this.v.scene as Scene2Name, this.v.count, this.v.seed, this.v.strategy as KdStrategy);
      // The lecture's example keeps its own options (one box a leaf) but takes the chosen build.
      this.kd2 = buildScene2(this.scene, { ...this.scene.options, strategy: this.v.strategy as KdStrategy });
      this.nodes = decodeKdTree(this.kd2.tree);
      ray = sceneChanged ? this.scene.ray : this.linkRay(this.scene.ray);
    }
    this.diagram.setTree(diagramNodes(this.nodes));
    return ray;
  }

  protected record(ray: Ray): KdTraversalEvent[] {
    const walk = (trace: (e: KdTraversalEvent) => void) =>
      (this.is3d ? this.kd3!.intersectTraced(ray, trace) : this.kd2!.intersect(ray, trace));
    return record<KdTraversalEvent, unknown>(walk).events;
  }

  protected frame(index: number): Frame {
    const e = eventAt(this.recording, index);
    const prev = index >= 2 ? this.recording[index - 2] : null;
    const popped = e?.step === 'pop' && prev ? prev.stack[prev.stack.length - 1] ?? null : null;
    this.stack.show((e?.stack ?? []).map((label) => ({ label: label === '' ? t('root', 'корень') : label })), popped);
    const marks = new Map<number, NodeMark>();
    for (const past of this.recording.slice(0, index)) marks.set(past.node, 'visited');
    for (const n of e?.stackNodes ?? []) marks.set(n, 'stack');
    if (e) marks.set(e.node, e.step === 'hit' ? 'hit' : 'current');
    this.diagram.mark(marks);
    return {
      caption: this.caption(e),
      steps: [e?.step ?? null],
      rows: [
        [S.row.step(), e?.step ?? S.row.start()],
        [S.row.node(), e ? e.path || t('root', 'корень') : '—'],
        ['tNear', e ? fmt(e.tNear) : '—'],
        ['tSplit', e && !Number.isNaN(e.tSplit) ? fmt(e.tSplit) : '—'],
        ['tFar', e ? fmt(e.tFar) : '—'],
        [S.row.stack(), StackPanel.lectureNotation(e?.stack.map((s) => s || t('root', 'корень')) ?? [])],
        [S.row.bestHit(), e && e.hitPrimitive >= 0 ? `${fmt(e.hitT)} (#${e.hitPrimitive})` : '—'],
      ],
    };
  }

  private caption(e: KdTraversalEvent | null): string {
    const c = S.caption;
    if (!e) return c.start();
    const node = e.path || t('root', 'корень');
    const n = this.nodes[e.node];
    const near = n && !n.leaf ? this.nearChild(n)?.path : undefined;
    const stack = StackPanel.lectureNotation(e.stack);
    const count = e.primitives?.length ?? 0;
    switch (e.step) {
      case 'enter': return c.enter(e.tNear.toFixed(3), e.tFar.toFixed(3));
      case 'push-far': return c.pushFar(node, near, stack);
      case 'near-only': return c.nearOnly(node, near);
      case 'far-only': return c.farOnly(node);
      case 'leaf-test': return e.hitPrimitive >= 0 && e.hitT <= e.tFar
        ? c.leafHit(node, count, e.hitT.toFixed(3)) : c.leafMiss(node, count);
      case 'pop': return c.pop(node, e.tNear.toFixed(3), e.tFar.toFixed(3), stack);
      case 'hit': return c.hit(e.hitT.toFixed(3), e.hitPrimitive);
      case 'miss': return c.miss();
    }
  }

  /** The exercise: before each of the three cases, which one it is (the trace's next step says). */
  protected override question(index: number): Question | null {
    const next = this.recording[index];
    if (!next || !['near-only', 'far-only', 'push-far'].includes(next.step)) return null;
    const x = S.exercise;
    return {
      prompt: x.prompt(next.path || t('root', 'корень'), fmt(next.tNear), fmt(next.tFar)),
      choices: [{ id: 'near-only', label: x.nearOnly() }, { id: 'far-only', label: x.farOnly() }, { id: 'push-far', label: x.pushFar() }],
      answer: next.step,
    };
  }

  /** The child on the ray's side of the split: 'A' (below) when the direction on the axis is positive, else 'B'. */
  private nearChild(n: KdViewNode): KdViewNode | undefined {
    const children = this.nodes.filter((c) => c && c.parent === n.index);
    const positive = 1 / this.ray.direction[n.axis] > 0;
    return children.find((c) => c.path.endsWith(positive ? 'A' : 'B'));
  }

  protected override draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    if (!this.scene || this.nodes.length === 0) return;
    const visited = new Set(this.recording.slice(0, this.cursor.index).map((x) => x.node));
    drawKdTraversal2d(g, view, this.nodes, this.scene, this.ray, visited, eventAt(this.recording, this.cursor.index));
  }

  protected override build3d(group: THREE.Group, d: typeof Draw3d): AABB {
    return d.buildKd3d(group, mesh(this.v.mesh as MeshName), this.kd3!.tree.bounds);
  }

  protected override draw3d(group: THREE.Group, d: typeof Draw3d): void {
    if (this.kd3) d.drawKd3d(group, this.nodes, this.kd3.tree.bounds, this.ray, eventAt(this.recording, this.cursor.index));
  }
}
