/**
 * The BIH traversal in 3D: the mesh in its scene box, and at each step the ray
 * (cut at the best hit), the current node's box, its two planes as
 * translucent quads, and the hit point.
 */
import * as THREE from 'three';
import type { BihTree } from '../../core/bih';
import type { AABB, Ray, TriangleMesh } from '../../core/types';
import { boxEdges, meshObject } from '../base/three-parts';
import { LEFT_COLOUR, RIGHT_COLOUR } from './draw2d';
import { bihBounds, type BihWalk } from './walk';

/** The mesh and the scene box; returns the box to frame. */
export function buildBih3d(group: THREE.Group, mesh: TriangleMesh, tree: BihTree): AABB {
  group.add(meshObject(mesh));
  const box = bihBounds(tree);
  group.add(boxEdges(box, 0x56627a));
  return box;
}

export function drawBih3d(group: THREE.Group, tree: BihTree, nodeBoxes: Float64Array, ray: Ray, w: BihWalk): void {
  const b = tree.bounds;
  const far = Math.max(b[3] - b[0], b[4] - b[1], b[5] - b[2]) * 4;
  const len = Math.hypot(...ray.direction);
  const end = w.hit ? w.hit.t : far / len;
  const o = new THREE.Vector3(...ray.origin), d = new THREE.Vector3(...ray.direction);
  const points = [o, o.clone().addScaledVector(d, end)];
  group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: 0xff6b6b })));
  if (w.event) {
    const nb = nodeBoxes, n = w.event.node;
    const box: AABB = { min: [nb[6 * n], nb[6 * n + 1], nb[6 * n + 2]], max: [nb[6 * n + 3], nb[6 * n + 4], nb[6 * n + 5]] };
    if (nb[6 * n] <= nb[6 * n + 3]) group.add(boxEdges(box, 0xffb454));
    if (!tree.isLeaf(n)) {
      for (const [value, colour] of [[tree.clipL(n), LEFT_COLOUR], [tree.clipR(n), RIGHT_COLOUR]] as const) {
        if (Number.isFinite(value)) group.add(planeQuad(box, tree.axis(n), value, colour));
      }
    }
  }
  if (w.hit) {
    const dot = new THREE.Mesh(new THREE.SphereGeometry(far / 300, 12, 8), new THREE.MeshBasicMaterial({ color: 0x9be37a }));
    dot.position.copy(o.clone().addScaledVector(d, w.hit.t));
    group.add(dot);
  }
}

/** A plane at `value` on `axis`, filling the node's box. */
function planeQuad(box: AABB, axis: number, value: number, colour: string): THREE.Mesh {
  const { min, max } = box;
  const size = [0, 1, 2].map((k) => Math.max(max[k] - min[k], 1e-6));
  const centre = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
  centre[axis] = Math.min(max[axis], Math.max(min[axis], value));
  // PlaneGeometry lies in XY; turned about Y its width runs along z, turned about X its height does.
  const geometry = axis === 0 ? new THREE.PlaneGeometry(size[2], size[1])
    : axis === 1 ? new THREE.PlaneGeometry(size[0], size[2]) : new THREE.PlaneGeometry(size[0], size[1]);
  if (axis === 0) geometry.rotateY(Math.PI / 2);
  if (axis === 1) geometry.rotateX(Math.PI / 2);
  const quad = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({
    color: colour, transparent: true, opacity: 0.3, side: THREE.DoubleSide, depthWrite: false,
  }));
  quad.position.set(centre[0], centre[1], centre[2]);
  return quad;
}
