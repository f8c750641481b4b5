/**
 * The kd-tree traversal in 3D: the mesh in the root cell, and at each step the
 * ray (cut at the hit), the current cell, the stacked cells, the split plane of
 * an inner node as a translucent quad, and the best hit.
 */
import * as THREE from 'three';
import type { KdTraversalEvent } from '../../core/kdtree';
import type { AABB, Ray, TriangleMesh } from '../../core/types';
import { boxEdges, meshObject } from '../base/three-parts';
import { depthColor, type KdViewNode } from './model';

/** The mesh and the root cell; returns the box to frame. */
export function buildKd3d(group: THREE.Group, mesh: TriangleMesh, bounds: AABB): AABB {
  group.add(meshObject(mesh));
  group.add(boxEdges(bounds, 0x56627a));
  return bounds;
}

export function drawKd3d(group: THREE.Group, nodes: KdViewNode[], bounds: AABB, ray: Ray, e: KdTraversalEvent | null): void {
  const far = Math.max(...[0, 1, 2].map((k) => bounds.max[k] - bounds.min[k])) * 4;
  const len = Math.hypot(...ray.direction);
  const end = e && e.hitPrimitive >= 0 && e.step === 'hit' ? e.hitT : far / len;
  const o = new THREE.Vector3(...ray.origin), d = new THREE.Vector3(...ray.direction);
  const points = [o, o.clone().addScaledVector(d, end)];
  group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: 0xff6b6b })));
  if (!e) return;
  const node = nodes[e.node];
  group.add(boxEdges(node.cell, 0xffb454));
  for (const id of e.stackNodes) group.add(boxEdges(nodes[id].cell, 0x8a6a3a));
  if (!node.leaf) group.add(splitQuad(node));
  if (e.hitPrimitive >= 0) {
    const dot = new THREE.Mesh(new THREE.SphereGeometry(far / 300, 12, 8), new THREE.MeshBasicMaterial({ color: 0x9be37a }));
    dot.position.copy(o.clone().addScaledVector(d, e.hitT));
    group.add(dot);
  }
}

/** The split plane of an inner node as a translucent quad filling its cell. */
function splitQuad(node: KdViewNode): THREE.Mesh {
  const { min, max } = node.cell;
  const size = [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
  const centre = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
  centre[node.axis] = node.split;
  const dims = [0, 1, 2].filter((k) => k !== node.axis);
  const geometry = new THREE.PlaneGeometry(size[dims[0]], size[dims[1]]);
  // PlaneGeometry lies in XY: turn it so that its normal is the split axis.
  if (node.axis === 0) geometry.rotateY(Math.PI / 2);
  if (node.axis === 1) geometry.rotateX(Math.PI / 2);
  const quad = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({
    color: depthColor(node.depth), transparent: true, opacity: 0.28, side: THREE.DoubleSide, depthWrite: false,
  }));
  quad.position.set(centre[0], centre[1], centre[2]);
  return quad;
}
