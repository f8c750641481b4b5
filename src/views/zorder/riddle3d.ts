/**
 * The riddle's 3D picture: the cube of cells, the Z-curve through it drawn up to
 * the code so far, the cell the operands name and the cell of the code. Its own
 * module, imported only for the 3D view (base/lazy-3d.ts), because it needs three.js.
 */
import * as THREE from 'three';
import { mortonDecode3 } from '../../core/zorder';
import { ThreeView } from '../base/three-view';
import { mortonPath3 } from './curves';

export class RiddleCube {
  readonly view: ThreeView;
  private readonly group = new THREE.Group();

  constructor(label: string, height: number) {
    this.view = new ThreeView(label, height);
    this.view.scene.add(this.group);
    this.view.frameBox(new THREE.Vector3(0, 0, 0), new THREE.Vector3(1, 1, 1));
  }

  /** The cube and the whole curve for operands of `bits` bits (at most order 4: 4096 cells). */
  build(bits: number): void {
    this.view.clearGroup(this.group);
    const order = Math.min(bits, 4);
    const n = 2 ** order;
    const cube = new THREE.LineSegments(
      new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1)),
      new THREE.LineBasicMaterial({ color: 0x56627a }));
    cube.position.set(0.5, 0.5, 0.5);
    this.group.add(cube);
    const path = mortonPath3(order);
    const points = path.map(([x, y, z]) => new THREE.Vector3((x + 0.5) / n, (y + 0.5) / n, (z + 0.5) / n));
    const faint = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: 0x3a4458 }));
    this.group.add(faint);
    const solid = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: 0xe8ecf3 }));
    solid.name = 'solid';
    this.group.add(solid);
    const target = new THREE.Mesh(new THREE.BoxGeometry(1 / n, 1 / n, 1 / n), new THREE.MeshStandardMaterial({ color: 0xffb454, transparent: true, opacity: 0.8 }));
    target.name = 'target';
    this.group.add(target);
    const current = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(1 / n, 1 / n, 1 / n)), new THREE.LineBasicMaterial({ color: 0xffffff }));
    current.name = 'current';
    this.group.add(current);
  }

  /** The curve drawn up to `code`, the operands' cell (x = b, y = a, z = c) and the code's cell. */
  update(bits: number, code: number, a: number, b: number, c: number): void {
    const order = Math.min(bits, 4);
    const n = 2 ** order;
    const solid = this.group.getObjectByName('solid') as THREE.Line | undefined;
    solid?.geometry.setDrawRange(0, Math.min(code, n ** 3 - 1) + 1);
    const target = this.group.getObjectByName('target');
    const inRange = a < n && b < n && c < n;
    if (target) {
      target.visible = inRange;
      target.position.set((b + 0.5) / n, (a + 0.5) / n, (c + 0.5) / n);
    }
    const current = this.group.getObjectByName('current');
    if (current) {
      current.visible = code < n ** 3;
      if (current.visible) {
        const [x, y, z] = mortonDecode3(code);
        current.position.set((x + 0.5) / n, (y + 0.5) / n, (z + 0.5) / n);
      }
    }
    this.view.requestRender();
  }

  dispose(): void {
    this.view.dispose();
  }
}
