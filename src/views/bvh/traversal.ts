/**
 * The BVH traversal widget: the same tree walked two ways. 'stack': ordered
 * by entry distance, the far child pushed (Kay & Kajiya 1986). 'skip': no stack
 * at all, strictly left to right through the depth-first node array, following
 * a node's skip link on a miss (Smits 1998). 'both' (the default): the two
 * walks side by side on the same tree and the same ray, one stepper driving
 * both recordings in lockstep (step k shows event min(k, length) of each, the
 * shorter one resting on its 'done'), each with its own picture, code, state,
 * and the stack under the stack walk; the node strip and the tree mark where
 * each walk is. 2D: walls and their nested boxes; 3D: a mesh with its boxes.
 * The machinery (stepper, ray, rebuilds) is the kit's SteppedWidget; each walk
 * on screen is a Track with its own code and state panels and 2D canvas.
 */
import type * as THREE from 'three';
import { traverseBvhSkip, traverseBvhStack, type BVH, type BvhBuilder, type BvhSkipEvent, type BvhStackEvent } from '../../core/bvh';
import { record } from '../../core/trace';
import type { AABB, Ray } from '../../core/types';
import type { Canvas2D, WorldRect } from '../base/canvas2d';
import { el, selectField } from '../base/dom';
import { RAY_LINK_PARAMS, rayAcross } from '../base/ray-link';
import { kindsOfSteps, type EventKind } from '../kit/events';
import { EXERCISE_PARAMS, type ExerciseValues, type Question } from '../kit/exercise';
import { SteppedWidget, type Frame, type SteppedValues } from '../kit/stepped-widget';
import { TreeDiagram } from '../panels/tree-diagram';
import { defineWidget, type WidgetContext } from '../widget';
import { drawWalk2d, WALK_COLOUR } from './draw2d';
import type * as Draw3d from './draw3d';
import { markDual, markSingle } from './marks';
import { decodeBvh, diagramNodes, type BvhViewNode } from './model';
import { NodeStrip } from './strip';
import { meshBvh, mesh, wallScene, type MeshName, type WallScene } from './scenes';
import { S } from './strings';
import { dualLayout, makeTrack, showTrack, singleLayout, type Track } from './track-panels';
import { comparisonLine, eventCaption, trackState, type TrackKind, type TrackState, type TraversalEvent } from './tracks';

const MODES = ['both', 'stack', 'skip'];
const BUILDERS = ['median', 'binned', 'sweep', 'lbvh'];

export const bvhTraversalWidget = defineWidget({
  name: 'bvh-traversal',
  title: S.title,
  has3d: true,
  schema: {
    mode: { kind: 'enum', default: 'both', values: MODES },
    builder: { kind: 'enum', default: 'binned', values: BUILDERS },
    count: { kind: 'int', default: 14, min: 1, max: 300 },
    seed: { kind: 'int', default: 4, min: 0, max: 2 ** 31 - 1 },
    mesh: { kind: 'enum', default: 'bunny', values: ['torus', 'teapot', 'bunny'] },
    depth: { kind: 'int', default: 3, min: 0, max: 30 },
    ...RAY_LINK_PARAMS,
    ...EXERCISE_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create: (values, ctx) => new BvhTraversalWidget(values, ctx),
});

type Values = SteppedValues & ExerciseValues & { mode: string; builder: string; count: number; seed: number; mesh: string; depth: number };

/** The walks of one recording, by kind (the ones on screen), and the lockstep timeline's length. */
interface Recording { length: number; walks: Partial<Record<TrackKind, TraversalEvent[]>> }

const UNIT: WorldRect = { minX: -0.1, minY: -0.05, maxX: 1.05, maxY: 1.05 };
/** The 2D rays: the lessons' (one walk), and one where the two walks do different work (side by side). */
const LESSON_RAY: Ray = { origin: [-0.05, 0.18, 0], direction: [1, 0.55, 0] };
const DUAL_RAY: Ray = { origin: [-0.05, 0.9, 0], direction: [1, -0.6, 0] };

class BvhTraversalWidget extends SteppedWidget<Values, Recording, typeof Draw3d> {
  private readonly strip = new NodeStrip(S.strip());
  private readonly diagram = new TreeDiagram(S.tree());
  private readonly body = el('div', { class: 'bvh-body' });
  private scene: WallScene | null = null;
  private bvh: BVH | null = null;
  private nodes: BvhViewNode[] = [];
  private tracks: Track[] = [];

  constructor(v: Values, ctx: WidgetContext) {
    super(v, ctx, {
      name: 'bvh-traversal', sources: [], view3d: { label: S.picture3d(), height: 440 }, load3d: () => import('./draw3d'),
    }, { length: 0, walks: {} });
    // A new mode lays the page out again and records the walks it shows.
    const relayout = (value: string) => { this.v.mode = value; this.layout(); this.rerecord(0); };
    const controls = [
      selectField(S.traversal(), MODES, v.mode, relayout, 'bvh-mode'),
      this.select('builder', S.build(), BUILDERS, 'bvh-builder', false),
      this.is3d ? this.select('mesh', S.mesh(), ['torus', 'teapot', 'bunny'], 'bvh-mesh') : null,
      this.is3d ? this.depthSlider() : null,
    ];
    this.layout();
    this.mount(this.leadText(), controls, this.body);
  }

  private get dual(): boolean {
    return this.v.mode === 'both';
  }

  private leadText(): string {
    if (this.is3d) return (this.dual ? S.lead3dBoth() : '') + S.lead3d();
    return this.dual ? S.lead2dBoth() : S.lead2d();
  }

  /** Lays the page out for the mode: one walk (picture, tree, strip, stepper, code, state) or two side by side. */
  private layout(): void {
    for (const track of this.tracks) if (track.view) this.dropCanvas(track.view);
    this.tracks = (this.dual ? ['skip', 'stack'] as TrackKind[] : [this.v.mode as TrackKind]).map((kind) => this.track(kind));
    this.lead.textContent = this.leadText();
    const key = (kind: TrackKind) => el('span', { class: `bvh-key ${kind}` }, S.key[kind]());
    this.strip.setLegend(this.dual ? el('span', {}, key('skip'), key('stack'), el('span', { class: 'bvh-key-note' }, S.key.bars())) : null);
    if (this.nodes.length) this.setStructure();
    const parts = { view3d: this.is3d ? this.picture : null, diagram: this.diagram.element, strip: this.strip.element,
      stepper: this.stepper.element };
    this.body.replaceChildren(...(this.dual ? dualLayout(this.tracks, parts) : singleLayout(this.tracks[0], parts)));
  }

  private track(kind: TrackKind): Track {
    let view: Canvas2D | null = null;
    if (!this.is3d) {
      const picture = { world: this.nodes.length ? this.world() : UNIT, label: S.picture2d(kind), height: this.dual ? 290 : 440 };
      view = this.canvas2d(picture, (g, v) => this.drawTrack(g, v, kind));
    }
    return makeTrack(kind, this.dual, view);
  }

  private depthSlider(): HTMLElement {
    const input = el('input', { type: 'range', min: 0, max: 12, value: this.v.depth, 'aria-label': S.boxDepth() });
    const label = el('span', {}, S.boxesToDepth(this.v.depth));
    input.addEventListener('input', () => {
      this.v.depth = Number(input.value);
      label.textContent = S.boxesToDepth(this.v.depth);
      if (this.bvh) this.rebuild3d();
      this.show();
    });
    return el('label', { class: 'operand' }, label, input);
  }

  /** 3D: a BVH over the mesh; 2D: over seeded walls, with the lessons' ray alone or, side by side, one where the walks differ. */
  protected build(sceneChanged: boolean): Ray {
    if (this.is3d) {
      this.bvh = meshBvh(this.v.mesh as MeshName, this.v.builder as BvhBuilder);
      this.nodes = decodeBvh(this.bvh.nodes);
      const fallback = rayAcross(this.nodes[0].box, [-1.2, 0.3, 0.9]);
      this.ray = sceneChanged ? fallback : this.linkRay(fallback);
    } else {
      this.scene = wallScene(this.v.count, this.v.seed, this.v.builder as BvhBuilder);
      this.bvh = this.scene.bvh;
      this.nodes = decodeBvh(this.bvh.nodes);
      // Side by side the stack culls while the skip links walk the far side first; alone, the lessons' ray.
      this.ray = this.linkRay(this.dual ? DUAL_RAY : LESSON_RAY);
    }
    // Before setStructure: the 2D world takes in the ray's origin.
    this.setStructure();
    return this.ray;
  }

  /** The tree diagram and the node strip of the current BVH (the strip with both walks' marks side by side). */
  private setStructure(): void {
    const links = this.nodes.map((n) => [n.index, n.skip] as [number, number]).filter(([, s]) => s < this.nodes.length);
    this.diagram.setTree(diagramNodes(this.nodes), links);
    this.strip.setNodes(this.nodes.length <= 400 ? this.nodes : [], this.dual);
    this.strip.element.hidden = this.nodes.length > 400;
    if (!this.is3d) for (const track of this.tracks) track.view?.setWorld(this.world());
  }

  /** The 2D view's world: the root box and the ray's origin, with a margin (a tighter picture than the unit square). */
  private world(): WorldRect {
    const box = this.nodes[0].box, [ox, oy] = this.ray.origin, m = 0.05;
    const minX = Math.min(box.min[0], ox) - m, minY = Math.min(box.min[1], oy) - m;
    return { minX, minY, maxX: Math.max(box.max[0], ox) + m, maxY: Math.max(box.max[1], oy) + m };
  }

  protected record(ray: Ray): Recording {
    const bvh = this.bvh!, walks: Recording['walks'] = {};
    for (const { kind } of this.tracks) {
      walks[kind] = kind === 'stack'
        ? record<BvhStackEvent, unknown>((trace) => traverseBvhStack(bvh, ray, false, trace)).events
        : record<BvhSkipEvent, unknown>((trace) => traverseBvhSkip(bvh, ray, false, trace)).events;
    }
    return { length: Math.max(0, ...Object.values(walks).map((w) => w.length)), walks };
  }

  private stateOf(kind: TrackKind, index = this.cursor.index): TrackState {
    return trackState(this.recording.walks[kind] ?? [], index);
  }

  protected frame(index: number): Frame {
    const states = this.tracks.map((track) => this.stateOf(track.kind, index));
    this.tracks.forEach((track, i) => showTrack(track, states[i], index, this.nodes.length, this.is3d));
    if (this.dual) {
      const [skip, stack] = states;
      markDual(this.diagram, this.strip, skip, stack);
      return { caption: comparisonLine(skip, stack, this.is3d) };
    }
    markSingle(this.diagram, this.strip, states[0]);
    return { caption: eventCaption(states[0].event, this.nodes.length, this.is3d) };
  }

  /** The jumps and marks: the stack walk's events where it is shown (its pushes and pops), else the skip walk's. */
  protected override kinds(): (EventKind | null)[] {
    const { stack, skip } = this.recording.walks;
    const a = stack ? kindsOfSteps(stack) : [], b = skip ? kindsOfSteps(skip) : [];
    return Array.from({ length: this.recording.length }, (_, i) => a[i] ?? b[i] ?? null);
  }

  /** The exercise (on the stack walk): before a node's two children are tested, which one the walk goes into. */
  protected override question(index: number): Question | null {
    const next = this.recording.walks.stack?.[index];
    if (next?.step !== 'visit') return null;
    const x = S.exercise;
    const both = Number.isFinite(next.tLeft) && Number.isFinite(next.tRight);
    const answer = both ? (next.tLeft <= next.tRight ? 'left' : 'right')
      : Number.isFinite(next.tLeft) ? 'left' : Number.isFinite(next.tRight) ? 'right' : 'none';
    return {
      prompt: x.prompt(next.node, next.left, next.right),
      choices: [{ id: 'left', label: x.left(next.left) }, { id: 'right', label: x.right(next.right) }, { id: 'none', label: x.none() }],
      answer,
    };
  }

  private drawTrack(g: CanvasRenderingContext2D, view: Canvas2D, kind: TrackKind): void {
    if (!this.scene) return;
    drawWalk2d(g, view, this.scene, this.nodes, this.ray, this.stateOf(kind), this.dual ? WALK_COLOUR[kind] : WALK_COLOUR.skip);
  }

  protected override build3d(group: THREE.Group, d: typeof Draw3d): AABB {
    return d.buildBvh3d(group, mesh(this.v.mesh as MeshName), this.nodes, this.v.depth);
  }

  protected override draw3d(group: THREE.Group, d: typeof Draw3d): void {
    if (this.bvh) d.drawBvh3d(group, this.nodes, this.ray, this.tracks.map((track) => [track.kind, this.stateOf(track.kind)]), this.dual);
  }
}
