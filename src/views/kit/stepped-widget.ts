/**
 * The stepped widget: the machinery every traversal widget shares, so that the
 * widget itself says only what it shows. This class owns the cursor over the
 * recorded timeline and the stepper under the picture, the code panels and the
 * state panel, the picture (a 2D canvas whose ray is dragged, or a 3D view whose
 * ray is aimed by a click), the parameter controls (a change rebuilds the
 * structure or records the walk again), the link state and the teardown.
 *
 * A traversal widget extends it and declares
 *   build(sceneChanged)  the structure from its parameters; returns the ray to walk
 *   record(ray)          the walk recorded as events (or several walks in lockstep)
 *   frame(index)         what the panels say at a position: caption, lit steps, state rows
 *   draw2d(g, view)      the picture at the cursor in 2D
 *   build3d(group, d)    the structure's 3D objects (once a build); returns the box to frame
 *   draw3d(group, d)     the objects of the step at the cursor in 3D
 * and lays its parts out with mount(lead, controls, ...body). docs/widgets.md
 * walks through one. Optional:
 *   kinds()              the event kind of each event, for the stepper's jumps and
 *                        marks (by default the core step names of kit/events.ts)
 *   question(index)      with `exercise=1`, what to ask before the next event (kit/exercise.ts)
 *   pick(x, y)           the choice a click at world (x, y) means while a question is open
 *
 * The ray is dragged, moved with the keyboard on the focused canvas (arrows move
 * the origin, Shift+arrows turn it) and typed in the ray fields under the controls.
 *
 * The 3D half loads only when it is shown. three.js, ThreeView, the 3D meshes
 * and the widget's own 3D drawing (`load3d: () => import('./draw3d')`, whose
 * module is the `d` given to build3d and draw3d) are imported when the view is
 * 3D, so a 2D page never downloads them. Meanwhile the picture's place says
 * "Loading 3D…", and the build, the walk and the link's step and ray wait for
 * them; the panels and the stepper are there at once.
 *
 * Ready: the root's data-ready is false while a walk is recorded and until every
 * picture has drawn the new step (base/ready.ts), then true; tests wait for it.
 * In 3D it stays false until the 3D view has loaded and drawn its first step.
 */
import type * as THREE from 'three';
import type { AABB, Ray } from '../../core/types';
import { Canvas2D, type WorldRect } from '../base/canvas2d';
import { Cursor } from '../base/cursor';
import { el, selectField } from '../base/dom';
import { t } from '../base/i18n';
import { rayDrag, rayKey } from '../base/ray2d';
import { rayFromLink, type RayLinkValues } from '../base/ray-link';
import { loadMeshes } from '../base/meshes';
import { lazy3d, type Lazy3d } from '../base/lazy-3d';
import { markBusy } from '../base/ready';
import type { ThreeView } from '../base/three-view';
import { CodePanel, type SourceFile } from '../panels/code-panel';
import { StatePanel, type StateRow } from '../panels/state-panel';
import { Stepper } from '../panels/stepper';
import type { Widget, WidgetContext } from '../widget';
import { kindOfStep, type EventKind } from './events';
import { Exercise, type ExerciseValues, type Question } from './exercise';

/** The parameters every traversal widget has: the ray of its link and the step. */
export type SteppedValues = RayLinkValues & { step: number };

/** A picture's frame: a 2D canvas's world, label and height, or a 3D view's label and height. */
export interface Picture2D { world: WorldRect; label: string; height: number }
export interface Picture3D { label: string; height: number }

export interface SteppedOptions<D = unknown> {
  /** The registered name: the root's class and data-widget. */
  name: string;
  /** The code panels, in the order of Frame.steps. */
  sources: SourceFile[];
  /** data-testid of the line under the controls where a bad parameter or a failed build says why. */
  errorId?: string;
  /** The 2D canvas; left out by a widget that makes its own canvases (canvas2d()). */
  view2d?: Picture2D;
  view3d: Picture3D;
  /** The widget's 3D drawing, imported when the 3D view is shown: `() => import('./draw3d')` (given to build3d and draw3d). */
  load3d?: () => Promise<D>;
  /** A parameter change that keeps the scene keeps the step too (rebuild(false)); otherwise it goes back to 0. */
  keepStep?: boolean;
}

/** What the panels show at a position of the timeline. */
export interface Frame {
  /** The sentence under the stepper. */
  caption: string;
  /** The step each code panel lights (null: none); left out, the panels keep theirs. */
  steps?: (string | null)[];
  /** The state panel's rows; left out, the panel is not used. */
  rows?: StateRow[];
}

/** The event at a position of one walk: null at 0 (before the first), else event index - 1. */
export function eventAt<E>(events: readonly E[], index: number): E | null {
  return index === 0 ? null : events[Math.min(index, events.length) - 1] ?? null;
}

export abstract class SteppedWidget<V extends SteppedValues, R extends { length: number }, D = unknown> implements Widget {
  readonly element: HTMLElement;
  protected readonly is3d: boolean;
  protected readonly cursor = new Cursor();
  protected readonly stepper: Stepper;
  protected readonly code: CodePanel[];
  protected readonly state = new StatePanel(t('State', 'Состояние'));
  protected readonly lead = el('p', { class: 'widget-lead' });
  protected readonly error: HTMLElement;
  protected readonly view2d: Canvas2D | null = null;
  /** The 3D view, once it has loaded (until then `loading3d` holds its place). */
  protected view3d: ThreeView | null = null;
  /** The 3D objects of the structure (made again with it) and of the current step (made again every step). */
  private structure3d: THREE.Group | null = null;
  private step3d: THREE.Group | null = null;
  /** The place of the 3D picture while three.js and the widget's 3D drawing load: "Loading 3D…" (base/lazy-3d.ts). */
  private loading3d: Lazy3d | null = null;
  /** What the 3D half loaded: three.js itself and the widget's 3D drawing module. */
  private three: typeof THREE | null = null;
  private drawing3d: D | null = null;
  protected ray: Ray = { origin: [0, 0, 0], direction: [1, 0, 0] };
  /** With `exercise=1` and a widget that asks questions: the "predict the next step" panel under the stepper. */
  protected readonly exercise: Exercise | null = null;
  private readonly canvases = new Set<Canvas2D>();
  private readonly rayFields: HTMLInputElement[] = [];

  /** `recording` is the timeline before the first recording (an empty walk). */
  constructor(protected readonly v: V, protected readonly ctx: WidgetContext, private readonly options: SteppedOptions<D>,
    protected recording: R) {
    this.is3d = ctx.view === '3d';
    this.element = el('div', { class: `widget ${options.name}`, 'data-widget': options.name });
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.error = el('p', { class: 'field-error', role: 'alert', 'data-testid': options.errorId });
    this.code = options.sources.map((file) => new CodePanel(file.text, file.path));
    if (this.is3d) {
      // three.js, ThreeView, the meshes and the widget's 3D drawing; then the build, the walk and the link's step.
      this.loading3d = lazy3d(options.view3d.height,
        () => Promise.all([import('three'), import('../base/three-view'), options.load3d?.() ?? null, loadMeshes()]),
        ([three, { ThreeView: View }, drawing]) => this.open3d(three, new View(options.view3d.label, options.view3d.height), drawing));
    } else if (options.view2d) {
      this.view2d = this.canvas2d(options.view2d, (g, view) => this.draw2d?.(g, view));
      if (this.hover) this.view2d.hover = (x, y) => this.hover!(x, y);
    }
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    const ex = v as Partial<ExerciseValues>;
    if (ex.exercise && this.question) {
      this.exercise = new Exercise(options.name, this.cursor, {
        ask: (index) => this.question!(index),
        // The next step's caption; frame() fills the side panels too, so put them back at the cursor's step.
        explain: (index) => { const next = this.frame(index + 1).caption; this.frame(this.cursor.index); return next; },
      }, ex.class === true);
    }
  }

  // What a traversal widget declares.
  protected abstract build(sceneChanged: boolean): Ray;
  protected abstract record(ray: Ray): R;
  protected abstract frame(index: number): Frame;
  protected draw2d?(g: CanvasRenderingContext2D, view: Canvas2D): void;
  protected hover?(x: number, y: number): string | null;
  protected build3d?(group: THREE.Group, d: D): AABB;
  protected draw3d?(group: THREE.Group, d: D): void;
  protected question?(index: number): Question | null;
  protected pick?(x: number, y: number): string | null;
  /** The walk's result (what was hit and where, or that nothing was), said after the caption of the last step. */
  protected outcome?(): string;

  /** The point of the ray at parameter t, "(x, y)" in 2D or "(x, y, z)" in 3D, for the outcome sentence. */
  protected pointAt(t: number): string {
    const { origin: o, direction: d } = this.ray;
    return `(${[0, 1, 2].slice(0, this.is3d ? 3 : 2).map((k) => (o[k] + d[k] * t).toFixed(3)).join(', ')})`;
  }

  /** The kind of each event of the recording (stepper jumps and slider marks): a trace of core events by their step names. */
  protected kinds(): (EventKind | null)[] {
    const r = this.recording as unknown;
    return Array.isArray(r) ? r.map((e) => (typeof e?.step === 'string' ? kindOfStep(e.step) : null)) : [];
  }

  /** The picture of the view the page asked for (the 3D view, or its place while it loads, or the 2D canvas). */
  protected get picture(): HTMLElement {
    return (this.view3d?.element ?? this.loading3d?.place ?? this.view2d?.element)!;
  }

  /** Fills the root (lead sentence, controls with the error line, the widget's parts), then builds, records and seeks the link's step. */
  protected mount(lead: string, controls: (HTMLElement | null)[], ...body: HTMLElement[]): void {
    this.lead.textContent = lead;
    this.element.append(this.lead, el('div', { class: 'operand-row' }, ...controls, this.rayControls(), this.error), ...body);
    if (this.exercise) this.stepper.element.after(this.exercise.element);
    this.cursor.onChange(() => this.show());
    // In 3D the start waits for the 3D half (open3d).
    if (!this.is3d) this.start();
  }

  /** Builds, records and goes to the link's step (in 3D once the 3D half has loaded). */
  private start(): void {
    this.rebuild(false);
    this.cursor.seek(this.v.step);
    if (this.exercise && this.v.step === 0) this.exercise.toFirstQuestion();
    this.exercise?.show();
  }

  /** The 3D half has loaded: its view takes the place of "Loading 3D…", and the widget starts. */
  private open3d(three: typeof THREE, view: ThreeView, drawing: D | null): HTMLElement {
    this.three = three;
    this.drawing3d = drawing;
    this.structure3d = new three.Group();
    this.step3d = new three.Group();
    view.scene.add(this.structure3d, this.step3d);
    view.renderer.domElement.addEventListener('click', (event) => this.aim(view.rayThroughPixel(event)));
    this.view3d = view;
    this.start();
    return view.element;
  }

  dispose(): void {
    this.loading3d?.cancel();
    this.cursor.dispose();
    this.stepper.dispose();
    this.exercise?.dispose();
    for (const canvas of this.canvases) canvas.dispose();
    this.view3d?.dispose();
  }

  /** The link's ray when it gives one, otherwise `fallback`. */
  protected linkRay(fallback: Ray): Ray {
    return rayFromLink(this.v, this.is3d, fallback);
  }

  /** Builds the structure again; on success records the walk (at step 0, or the same step if options.keepStep and the scene stays). */
  protected rebuild(sceneChanged: boolean): void {
    if (this.is3d && !this.view3d) return;   // a field changed while the 3D half loads: the start builds with it
    try {
      this.ray = this.build(sceneChanged);
      if (this.view3d && this.build3d) this.rebuild3d();
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    }
    this.error.textContent = '';
    this.rerecord(sceneChanged || !this.options.keepStep ? 0 : this.cursor.index);
  }

  /** Records the walk of the current ray again; a ray that cannot be walked keeps the last good timeline. */
  protected rerecord(step: number): void {
    if (this.is3d && !this.view3d) return;
    markBusy(this.element, true);
    try {
      this.recording = this.record(this.ray);
      this.error.textContent = '';
    } catch (error) {
      this.error.textContent = (error as Error).message;
      return;
    } finally {
      markBusy(this.element, false);
    }
    this.stepper.events(this.kinds());
    this.cursor.reset(this.recording.length, step);
    this.show();
  }

  /** Shows the position of the cursor: panels, pictures, and the link. */
  protected show(): void {
    if (this.is3d && !this.view3d) return;   // nothing is built before the 3D half has loaded
    const frame = this.frame(this.cursor.index);
    frame.steps?.forEach((step, i) => this.code[i].show(step));
    const last = this.outcome && this.recording.length > 0 && this.cursor.index === this.cursor.length;
    this.stepper.caption(last ? `${frame.caption} ${this.outcome!()}` : frame.caption);
    if (frame.rows) this.state.show(frame.rows);
    for (const canvas of this.canvases) canvas.requestDraw();
    if (this.view3d && this.step3d && this.draw3d) {
      this.view3d.clearGroup(this.step3d);
      this.draw3d(this.step3d, this.drawing3d as D);
      this.view3d.requestRender();
    }
    const [ox, oy, oz] = this.ray.origin, [dx, dy, dz] = this.ray.direction;
    [ox, oy, oz, dx, dy, dz].forEach((x, i) => {
      const field = this.rayFields[i];
      // Only a changed value is written: an equal write still costs the browser a layout every step.
      const text = String(Number(x.toFixed(4)));
      if (field && document.activeElement !== field && field.value !== text) field.value = text;
    });
    const values = this.v as unknown as Record<string, string | number | boolean>;
    this.ctx.onState?.({ ...values, ox, oy, oz, dx, dy, dz, step: this.cursor.index });
  }

  /** Makes the structure's 3D objects again and frames them (a build, or a change of what is shown of it). */
  protected rebuild3d(): void {
    const view = this.view3d, group = this.structure3d, three = this.three;
    if (!view || !group || !three) return;
    view.clearGroup(group);
    const { min, max } = this.build3d!(group, this.drawing3d as D);
    view.frameBox(new three.Vector3(...min), new three.Vector3(...max));
  }

  /** A new ray (dragged in 2D, aimed in 3D): the walk is recorded again and shown at its end. */
  protected aim(ray: Ray): void {
    this.ray = ray;
    this.rerecord(Number.MAX_SAFE_INTEGER);
  }

  /** A 2D canvas drawn on every step, whose ray is dragged by its origin and direction handles. */
  protected canvas2d(picture: Picture2D, draw: (g: CanvasRenderingContext2D, view: Canvas2D) => void): Canvas2D {
    const view = new Canvas2D({ world: picture.world, yUp: true, label: picture.label, height: picture.height });
    view.draw = draw;
    const drag = rayDrag(view, () => this.ray, (ray) => this.aim(ray));
    // While a question is open, a click in the picture answers it (when the widget reads a choice from a point).
    view.drag = {
      start: (x, y) => {
        const choice = this.exercise?.open && this.pick ? this.pick(x, y) : null;
        if (choice !== null) { this.exercise!.answer(choice); return true; }
        return drag.start(x, y);
      },
      move: (x, y) => drag.move(x, y),
      end: () => drag.end(),
    };
    // The keyboard's drag: arrows on the focused canvas move the origin, Shift+arrows turn the ray.
    const stride = (picture.world.maxX - picture.world.minX) / 50;
    view.canvas.tabIndex = 0;
    view.canvas.setAttribute('aria-keyshortcuts', 'ArrowLeft ArrowRight ArrowUp ArrowDown Shift+ArrowLeft Shift+ArrowRight');
    view.canvas.title = t('Drag the ray, or focus the picture and use the arrows (move the origin) and Shift+arrows (turn the ray)',
      'Тяните луч мышью или, выбрав рисунок, нажимайте стрелки (сдвиг начала) и Shift+стрелки (поворот луча)');
    view.canvas.addEventListener('keydown', (event) => {
      if (!rayKey(event, this.ray, stride, (ray) => this.aim(ray))) return;
      event.preventDefault();
      event.stopPropagation();
    });
    this.canvases.add(view);
    return view;
  }

  /** The ray typed in: origin and direction fields (x, y in 2D; x, y, z in 3D), kept current as the ray moves. */
  private rayControls(): HTMLElement {
    const axes = this.is3d ? ['x', 'y', 'z'] : ['x', 'y'];
    const names = ['ox', 'oy', 'oz', 'dx', 'dy', 'dz'];
    const field = (i: number) => {
      const input = el('input', { type: 'number', step: 'any', 'aria-label': names[i], 'data-testid': `ray-${names[i]}`, style: 'width: 5.5em' });
      input.addEventListener('change', () => this.typedRay());
      this.rayFields[i] = input;
      return el('label', { class: 'operand' }, el('span', {}, names[i]), input);
    };
    const origin = axes.map((_, k) => field(k)), direction = axes.map((_, k) => field(3 + k));
    return el('fieldset', { class: 'ray-fields' }, el('legend', {}, t('ray: origin, direction', 'луч: начало, направление')), ...origin, ...direction);
  }

  private typedRay(): void {
    const read = (i: number) => (this.rayFields[i] ? Number(this.rayFields[i].value) : 0);
    const o = [read(0), read(1), this.is3d ? read(2) : 0], d = [read(3), read(4), this.is3d ? read(5) : 0];
    if (![...o, ...d].every(Number.isFinite) || d.every((x) => x === 0)) {
      this.error.textContent = t('The ray needs six numbers (the direction not all zero).', 'Лучу нужны числа (направление — не все нули).');
      return;
    }
    this.error.textContent = '';
    this.aim({ origin: o as Ray['origin'], direction: d as Ray['direction'] });
  }

  /** Frees a canvas made by canvas2d() (a widget that lays itself out again). */
  protected dropCanvas(view: Canvas2D): void {
    this.canvases.delete(view);
    view.dispose();
  }

  /** A drop-down for parameter `key`: a choice rebuilds the structure (sceneChanged: a new scene, so the default ray). */
  protected select(key: keyof V & string, label: string, values: readonly string[], testId: string, sceneChanged = true): HTMLElement {
    return selectField(label, values, String(this.v[key]), (value) => {
      (this.v as Record<string, unknown>)[key] = value;
      this.rebuild(sceneChanged);
    }, testId);
  }

  /**
   * A whole-number field for parameter `key`: a value in [min, max] rebuilds the structure, anything else
   * leaves it and says why (`invalid(text)`, the sentence under the controls).
   */
  protected wholeNumber(key: keyof V & string, o: {
    label: string; aria?: string; min: number; max: number; testId: string; invalid: (text: string) => string;
    sceneChanged: boolean; step?: boolean; width?: string;
  }): HTMLElement {
    const input = el('input', {
      type: 'number', min: o.min, max: o.max, step: o.step ? 1 : undefined, value: Number(this.v[key]),
      'aria-label': o.aria ?? o.label, 'data-testid': o.testId, style: o.width ? `width: ${o.width}` : undefined,
    });
    input.addEventListener('change', () => {
      const x = Number(input.value);
      if (!Number.isInteger(x) || x < o.min || x > o.max) {
        this.error.textContent = o.invalid(input.value);
        return;
      }
      (this.v as Record<string, unknown>)[key] = x;
      this.rebuild(o.sceneChanged);
    });
    return el('label', { class: 'operand' }, el('span', {}, o.label), input);
  }
}
