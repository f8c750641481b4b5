/**
 * Voxel rendering of the octree: every occupied leaf drawn as a solid cube,
 * coloured by how many triangles it references, with the lecture's claims
 * counted beside it (empty leaves, references per primitive, depth). A depth
 * slider rebuilds the tree, so the class watches the voxels refine the shape.
 */
import * as THREE from 'three';
import { Octree, octreeCells } from '../../core/octree';
import { ThreeView } from '../base/three-view';
import { el, selectField } from '../base/dom';
import { formatNumber, t } from '../base/i18n';
import { StatePanel } from '../panels/state-panel';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { mesh, type MeshName } from '../base/meshes';
import { meshObject } from '../base/three-parts';

export const octreeVoxelsWidget = defineWidget({
  name: 'octree-voxels',
  title: { en: 'Voxel rendering of the leaves', ru: 'Воксельное изображение листьев' },
  has3d: true,
  only3d: true,
  schema: {
    mesh: { kind: 'enum', default: 'bunny', values: ['bunny', 'teapot', 'torus'] },
    depth: { kind: 'int', default: 5, min: 1, max: 8 },
    surface: { kind: 'bool', default: false },
  },
  create(values, ctx) {
    return new OctreeVoxelsWidget(values, ctx);
  },
});

interface Values { mesh: string; depth: number; surface: boolean }

class OctreeVoxelsWidget implements Widget {
  readonly element: HTMLElement;
  private readonly view = new ThreeView(t('The occupied leaves of the octree as voxels', 'Занятые листья октодерева как воксели'), 460);
  private readonly group = new THREE.Group();
  private readonly state = new StatePanel(t('The octree', 'Октодерево'));

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    this.view.scene.add(this.group);
    const depth = el('input', { type: 'range', min: 1, max: 8, value: v.depth, 'aria-label': t('depth limit', 'предел глубины'), 'data-testid': 'voxels-depth' });
    const depthLabel = el('span', {}, `${t('depth limit', 'предел глубины')} ${v.depth}`);
    depth.addEventListener('input', () => { this.v.depth = Number(depth.value); depthLabel.textContent = `${t('depth limit', 'предел глубины')} ${this.v.depth}`; this.rebuild(); });
    const surface = el('input', { type: 'checkbox', checked: v.surface, 'aria-label': t('show the mesh', 'показать модель') });
    surface.addEventListener('change', () => { this.v.surface = surface.checked; this.rebuild(); });
    this.element = el('div', { class: 'widget octree-voxels', 'data-widget': 'octree-voxels' },
      el('p', { class: 'widget-lead' }, t('Each occupied leaf is a cube, brighter the more triangles it holds. Raise the depth limit and the voxels refine the shape; the empty leaves, never drawn, are counted on the right.', 'Каждый занятый лист — куб, тем ярче, чем больше в нём треугольников. Поднимите предел глубины, и воксели уточнят форму; пустые листья не рисуются, но считаются справа.')),
      el('div', { class: 'operand-row' }, selectField(t('mesh', 'модель'), ['bunny', 'teapot', 'torus'], v.mesh, (value) => { this.v.mesh = value; this.rebuild(true); }), el('label', { class: 'operand' }, depthLabel, depth), el('label', { class: 'operand' }, el('span', {}, t('show the mesh', 'показать модель')), surface)),
      el('div', { class: 'split-view' }, this.view.element, el('div', { class: 'side' }, this.state.element)));
    this.rebuild(true);
  }

  dispose(): void {
    this.view.dispose();
  }

  private rebuild(frame = false): void {
    const m = mesh(this.v.mesh as MeshName);
    const started = performance.now();
    // leafSize 1: split while a cell holds anything, down to the depth limit, as voxelisation does.
    const tree = new Octree(m, { maxDepth: this.v.depth, leafSize: 1 });
    const buildMs = performance.now() - started;
    const cells = octreeCells(tree.data, true);
    this.view.clearGroup(this.group);
    let occupied = 0, maxOcc = 1;
    for (let i = 0; i < cells.count; i++) if (cells.occupancy[i] > 0) { occupied++; maxOcc = Math.max(maxOcc, cells.occupancy[i]); }
    // One instanced cube for all voxels: thousands of leaves, one draw call.
    const cube = new THREE.BoxGeometry(1, 1, 1);
    const voxels = new THREE.InstancedMesh(cube, new THREE.MeshStandardMaterial({ roughness: 0.8 }), Math.max(1, occupied));
    const matrix = new THREE.Matrix4(), colour = new THREE.Color();
    let k = 0;
    for (let i = 0; i < cells.count; i++) {
      if (cells.occupancy[i] === 0) continue;
      const b = cells.boxes.subarray(6 * i, 6 * i + 6);
      const s = (b[3] - b[0]) * 0.92;
      matrix.makeScale(s, s, s).setPosition((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2);
      voxels.setMatrixAt(k, matrix);
      colour.setHSL(0.58 - 0.5 * Math.sqrt(cells.occupancy[i] / maxOcc), 0.7, 0.55);
      voxels.setColorAt(k++, colour);
    }
    voxels.count = occupied;
    this.group.add(voxels);
    if (this.v.surface) this.group.add(meshObject(m, 0.35));
    const stats = tree.stats();
    const b = tree.data.bounds;
    if (frame) this.view.frameBox(new THREE.Vector3(...b.min), new THREE.Vector3(...b.max));
    this.view.requestRender();
    this.state.show([
      [t('build', 'построение'), `${formatNumber(buildMs)} ${t('ms', 'мс')}`],
      [t('leaves', 'листьев'), stats.leaves],
      [t('occupied (drawn)', 'занятых (нарисовано)'), occupied],
      [t('empty leaves', 'пустых листьев'), `${stats.leaves - occupied} (${formatNumber(100 * (stats.leaves - occupied) / stats.leaves)}${t('%', ' %')})`],
      [t('references per triangle', 'ссылок на треугольник'), formatNumber(stats.referencesPerPrimitive, 2)],
      [t('depth', 'глубина'), stats.maxDepth],
      [t('memory', 'память'), `${formatNumber(stats.bytes / 1024, 1)} ${t('KiB', 'КиБ')}`],
    ]);
    this.ctx.onState?.({ ...this.v });
  }
}
