/**
 * View-frustum culling with the BVH: a camera's frustum against the node
 * boxes, top down. A box outside one plane culls its whole subtree; a box
 * inside every plane accepts all its triangles at once; only boxes that cross
 * a plane are opened. 2D: walls seen from above and a draggable camera whose
 * view cone is the frustum's footprint; 3D: a mesh and a second camera's
 * frustum drawn as lines, culled boxes grey.
 */
import * as THREE from 'three';
import frustumText from '../../core/bvh/frustum.ts?raw';
import { bvhFrustumSource, cullBvhFrustum, frustumFromCamera, type BVH, type BvhFrustumEvent, type FrustumCamera } from '../../core/bvh';
import { record } from '../../core/trace';
import type { Vec3 } from '../../core/types';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { ThreeView } from '../base/three-view';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { kindsOfSteps } from '../kit/events';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { decodeBvh, depthColor, type BvhViewNode } from './model';
import { mesh, meshBvh, wallScene, type WallScene } from './scenes';
import { boxEdges, meshObject } from '../base/three-parts';

export const bvhFrustumWidget = defineWidget({
  name: 'bvh-frustum',
  title: { en: 'View-frustum culling', ru: 'Отсечение пирамидой видимости' },
  has3d: true,
  schema: {
    count: { kind: 'int', default: 40, min: 1, max: 500 },
    seed: { kind: 'int', default: 8, min: 0, max: 2 ** 31 - 1 },
    fov: { kind: 'number', default: 50, min: 5, max: 150 },
    ex: { kind: 'number', default: 0.08, min: -2, max: 3 },
    ey: { kind: 'number', default: 0.1, min: -2, max: 3 },
    step: { kind: 'int', default: 0, min: 0, max: 1 << 20 },
  },
  create(values, ctx) {
    return new BvhFrustumWidget(values, ctx);
  },
});

interface Values { count: number; seed: number; fov: number; ex: number; ey: number; step: number }

class BvhFrustumWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(frustumText, bvhFrustumSource);
  private readonly state = new StatePanel(t('Culling', 'Отсечение'));
  private view2d: Canvas2D | null = null;
  private view3d: ThreeView | null = null;
  private readonly dynamic = new THREE.Group();
  private scene: WallScene | null = null;
  private bvh: BVH;
  private readonly nodes: BvhViewNode[];
  private events: BvhFrustumEvent[] = [];
  private target: [number, number] = [0.7, 0.65];
  private camera3: FrustumCamera | null = null;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    const is3d = ctx.view === '3d';
    if (is3d) {
      this.bvh = meshBvh('bunny', 'binned');
    } else {
      this.scene = wallScene(v.count, v.seed, 'binned', 1);
      this.bvh = this.scene.bvh;
    }
    this.nodes = decodeBvh(this.bvh.nodes);
    let picture: HTMLElement;
    if (is3d) {
      this.view3d = new ThreeView(t('The mesh, the culling camera\'s frustum, culled boxes grey', 'Модель, пирамида отсекающей камеры, отсечённые боксы серые'), 440);
      this.view3d.scene.add(meshObject(mesh('bunny'), 0.9), this.dynamic);
      // Frame the mesh and the culling camera together, so the frustum is seen from outside.
      const root = this.nodes[0].box;
      const eye = this.camera().position;
      this.view3d.frameBox(new THREE.Vector3(...root.min).min(new THREE.Vector3(...eye)), new THREE.Vector3(...root.max).max(new THREE.Vector3(...eye)));
      picture = this.view3d.element;
    } else {
      this.view2d = new Canvas2D({ world: { minX: -0.1, minY: -0.1, maxX: 1.1, maxY: 1.1 }, yUp: true, label: t('Walls from above and the camera\'s view cone', 'Стены сверху и конус обзора камеры'), height: 440 });
      this.view2d.draw = (g, view) => this.draw2d(g, view);
      let grabbed: 'eye' | 'target' | null = null;
      this.view2d.drag = {
        start: (x, y) => {
          grabbed = Math.hypot(x - this.v.ex, y - this.v.ey) < 0.04 ? 'eye' : Math.hypot(x - this.target[0], y - this.target[1]) < 0.04 ? 'target' : null;
          return grabbed !== null;
        },
        move: (x, y) => {
          if (grabbed === 'eye') { this.v.ex = x; this.v.ey = y; } else if (grabbed === 'target') this.target = [x, y];
          this.rerecord(Number.MAX_SAFE_INTEGER);
        },
        end: () => { grabbed = null; },
      };
      picture = this.view2d.element;
    }
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget bvh-frustum', 'data-widget': 'bvh-frustum' },
      el('p', { class: 'widget-lead' }, is3d
        ? t('A second camera (its frustum in white) culls the bunny\'s BVH; orbit to look at it from outside.', 'Вторая камера (её пирамида белая) отсекает BVH кролика; вращайте, чтобы посмотреть со стороны.')
        : t('Drag the camera (white dot) or the point it looks at (ring). Green: accepted whole, red: culled, orange: opened.', 'Тяните камеру (белая точка) или точку, куда она смотрит (кольцо). Зелёные — приняты целиком, красные — отсечены, оранжевые — раскрыты.')),
      picture, this.stepper.element,
      el('div', { class: 'panels' }, this.code.element, this.state.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.cursor.onChange(() => this.show());
    this.rerecord(v.step);
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.view2d?.dispose();
    this.view3d?.dispose();
  }

  /** The frustum camera: in 2D it stands in the plane z = 0 and looks along it, with z as "up". */
  private camera(): FrustumCamera {
    if (this.view3d) {
      const root = this.nodes[0].box;
      const c = [0, 1, 2].map((k) => (root.min[k] + root.max[k]) / 2) as Vec3;
      const size = Math.max(...[0, 1, 2].map((k) => root.max[k] - root.min[k]));
      this.camera3 = { position: [c[0] + size * 0.9, c[1] + size * 0.2, c[2] + size * 0.9], target: [c[0] + size * 0.15, c[1], c[2]], up: [0, 1, 0], fov: this.v.fov * 0.6, aspect: 1.3, near: size * 0.1, far: size * 1.6 };
      return this.camera3;
    }
    // Vertical field (about z) of 170 degrees: the walls' thin strips are always inside it, so only the
    // horizontal cone culls, as it would seen from above.
    return { position: [this.v.ex, this.v.ey, 0], target: [this.target[0], this.target[1], 0], up: [0, 0, 1], fov: 170, aspect: Math.tan((this.v.fov * Math.PI) / 360) / Math.tan((170 * Math.PI) / 360), near: 0.01, far: 3 };
  }

  private rerecord(step: number): void {
    const planes = frustumFromCamera(this.camera());
    this.events = record<BvhFrustumEvent, unknown>((trace) => cullBvhFrustum(this.bvh, planes, trace)).events;
    this.stepper.events(kindsOfSteps(this.events));
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  /** Node states up to the cursor: accepted whole, culled, opened; and the accepted triangles. */
  private status(): { nodes: Map<number, 'inside' | 'outside' | 'intersecting'>; accepted: Set<number> } {
    const nodes = new Map<number, 'inside' | 'outside' | 'intersecting'>();
    const accepted = new Set<number>();
    for (const e of this.events.slice(0, this.cursor.index)) {
      if (e.step === 'inside') {
        nodes.set(e.node, 'inside');
        for (let k = 0; k < e.count; k++) accepted.add(this.bvh.nodes.triangles[e.first + k]);
      } else if (e.step === 'outside') nodes.set(e.node, 'outside');
      else if (e.step === 'intersecting') nodes.set(e.node, 'intersecting');
      else if (e.step === 'leaf-test' && e.accepted) accepted.add(e.triangle);
    }
    return { nodes, accepted };
  }

  private show(): void {
    const e = this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
    this.code.show(e?.step ?? null);
    const { nodes, accepted } = this.status();
    const count = (s: string) => [...nodes.values()].filter((x) => x === s).length;
    const total = this.bvh.nodes.triangles.length;
    this.state.show([
      [t('step', 'шаг'), e?.step ?? t('(start)', '(начало)')],
      [t('nodes tested', 'проверено узлов'), nodes.size],
      [t('culled / accepted whole / opened', 'отсечено / принято целиком / раскрыто'), `${count('outside')} / ${count('inside')} / ${count('intersecting')}`],
      [t(this.view3d ? 'triangles accepted' : 'walls accepted', this.view3d ? 'принято треугольников' : 'принято стен'), `${this.view3d ? accepted.size : new Set([...accepted].map((x) => x >> 1)).size} / ${this.view3d ? total : total / 2}`],
      [t('nodes in the tree', 'узлов в дереве'), this.nodes.length],
    ]);
    this.stepper.caption(this.caption(e));
    this.view2d?.requestDraw();
    this.update3d(nodes);
    this.ctx.onState?.({ ...this.v, step: this.cursor.index });
  }

  private caption(e: BvhFrustumEvent | null): string {
    if (!e) return t('Press → to test the root box against the six planes.', 'Нажмите →, чтобы проверить бокс корня шестью плоскостями.');
    const planeNames = ['left', 'right', 'bottom', 'top', 'near', 'far'];
    const planeRu = ['левой', 'правой', 'нижней', 'верхней', 'ближней', 'дальней'];
    switch (e.step) {
      case 'outside': return t(`Node ${e.node} lies behind the ${planeNames[e.plane]} plane: the whole subtree is culled, unopened.`, `Узел ${e.node} лежит за ${planeRu[e.plane]} плоскостью: всё поддерево отсечено не раскрывая.`);
      case 'inside': return t(`Node ${e.node} is inside every plane: all ${e.count} of its primitives are accepted without a test.`, `Узел ${e.node} внутри всех плоскостей: все его примитивы (${e.count}) приняты без проверки.`);
      case 'intersecting': return e.leaf ? t(`Leaf ${e.node} crosses a plane: test its primitives one by one.`, `Лист ${e.node} пересекает плоскость: проверяем его примитивы по одному.`) : t(`Node ${e.node} crosses a plane: open it, test both children.`, `Узел ${e.node} пересекает плоскость: раскрываем, проверяем обоих потомков.`);
      case 'leaf-test': return e.accepted ? t(`Primitive ${e.triangle}'s box meets the frustum: draw it.`, `Бокс примитива ${e.triangle} задевает пирамиду: рисуем.`) : t(`Primitive ${e.triangle}'s box is outside: skip it.`, `Бокс примитива ${e.triangle} снаружи: пропускаем.`);
      case 'done': return t(`Done: ${e.accepted} primitives to draw; ${e.nodesTested} nodes tested, ${e.nodesCulled} culled.`, `Готово: рисовать примитивов: ${e.accepted}; проверено узлов: ${e.nodesTested}, отсечено: ${e.nodesCulled}.`);
    }
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const { nodes, accepted } = this.status();
    const cam = this.camera();
    const [ex, ey] = view.toScreen(cam.position[0], cam.position[1]);
    const angle = Math.atan2(this.target[1] - this.v.ey, this.target[0] - this.v.ex);
    const half = (this.v.fov * Math.PI) / 360;
    // The cone: the frustum's footprint in the plane.
    g.fillStyle = 'rgba(255, 255, 255, 0.06)';
    g.beginPath(); g.moveTo(ex, ey);
    for (const a of [angle - half, angle + half]) { const [x, y] = view.toScreen(this.v.ex + Math.cos(a) * 3, this.v.ey + Math.sin(a) * 3); g.lineTo(x, y); }
    g.closePath(); g.fill();
    for (const n of this.nodes) {
      const s = nodes.get(n.index);
      const [ax, ay] = view.toScreen(n.box.min[0], n.box.min[1]), [bx, by] = view.toScreen(n.box.max[0], n.box.max[1]);
      g.strokeStyle = s === 'inside' ? '#9be37a' : s === 'outside' ? '#f07178' : s === 'intersecting' ? '#ffb454' : depthColor(n.depth);
      g.globalAlpha = s ? 0.95 : 0.2;
      g.lineWidth = s ? 2 : 1;
      g.strokeRect(ax, by, bx - ax, ay - by);
      g.globalAlpha = 1;
    }
    const acceptedWalls = new Set([...accepted].map((x) => x >> 1));
    this.scene!.walls.forEach((w, i) => {
      const [ax, ay] = view.toScreen(w.a[0], w.a[1]), [bx, by] = view.toScreen(w.b[0], w.b[1]);
      g.strokeStyle = acceptedWalls.has(i) ? '#9be37a' : '#6b7486'; g.lineWidth = acceptedWalls.has(i) ? 3 : 2;
      g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
    });
    g.fillStyle = '#ffffff'; g.beginPath(); g.arc(ex, ey, 7, 0, Math.PI * 2); g.fill();
    const [tx, ty] = view.toScreen(this.target[0], this.target[1]);
    g.strokeStyle = '#ffffff'; g.lineWidth = 2; g.beginPath(); g.arc(tx, ty, 6, 0, Math.PI * 2); g.stroke();
  }

  private update3d(states: Map<number, 'inside' | 'outside' | 'intersecting'>): void {
    const view = this.view3d;
    if (!view || !this.camera3) return;
    view.clearGroup(this.dynamic);
    // Accepted-whole (green) and culled (grey) boxes; of the opened ones only the current node's, or the picture drowns.
    const e = this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
    const current = e && 'node' in e ? e.node : -1;
    for (const [node, s] of states) {
      if (s === 'intersecting' && node !== current) continue;
      this.dynamic.add(boxEdges(this.nodes[node].box, s === 'inside' ? 0x9be37a : s === 'outside' ? 0x6b7080 : 0xffb454));
    }
    const c = this.camera3;
    const cam = new THREE.PerspectiveCamera(c.fov, c.aspect, c.near, c.far);
    cam.position.set(...c.position);
    cam.up.set(...c.up);
    cam.lookAt(new THREE.Vector3(...c.target));
    cam.updateMatrixWorld();
    const helper = new THREE.CameraHelper(cam);
    const white = new THREE.Color(0xffffff);
    helper.setColors(white, white, new THREE.Color(0x89ddff), white, new THREE.Color(0x888888));
    this.dynamic.add(helper);
    view.requestRender();
  }
}
