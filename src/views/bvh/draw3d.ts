/**
 * The BVH walks in 3D: the mesh with its boxes down to a depth, and at each
 * step the boxes each walk has gone into, its current box (filled in its colour
 * side by side), its closest hit, and the ray cut at the nearest hit.
 */
import * as THREE from 'three';
import type { AABB, Ray, TriangleMesh } from '../../core/types';
import { boxEdges, meshObject } from '../base/three-parts';
import { WALK_COLOUR } from './draw2d';
import { depthColor, type BvhViewNode } from './model';
import type { TrackKind, TrackState } from './tracks';

/** The mesh and the boxes down to `depth`, faint; returns the root box to frame. */
export function buildBvh3d(group: THREE.Group, mesh: TriangleMesh, nodes: BvhViewNode[], depth: number): AABB {
  group.add(meshObject(mesh, 0.6));
  for (const n of nodes) if (n.depth <= depth) {
    const box = boxEdges(n.box, new THREE.Color(depthColor(n.depth)).getHex());
    (box.material as THREE.LineBasicMaterial).transparent = true;
    (box.material as THREE.LineBasicMaterial).opacity = 0.35;
    group.add(box);
  }
  return nodes[0].box;
}

/** The walks' steps; `dual`: two walks side by side, each in its colour. */
export function drawBvh3d(group: THREE.Group, nodes: BvhViewNode[], ray: Ray, walks: [TrackKind, TrackState][], dual: boolean): void {
  const root = nodes[0].box;
  const far = Math.max(...[0, 1, 2].map((k) => root.max[k] - root.min[k])) * 4;
  const bests = walks.map(([, s]) => s.best).filter((b) => b !== null);
  const nearest = bests.length ? Math.min(...bests.map((b) => b.t)) : null;
  const len = Math.hypot(...ray.direction);
  const o = new THREE.Vector3(...ray.origin), d = new THREE.Vector3(...ray.direction);
  const points = [o, o.clone().addScaledVector(d, nearest ?? far / len)];
  group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({ color: 0xff6b6b })));
  for (const [kind, s] of walks) {
    const colour = WALK_COLOUR[kind].hex;
    // The boxes this walk has gone into so far: the ray's path down the tree.
    for (const n of s.entered) {
      if (n === s.current) continue;
      const edges = boxEdges(nodes[n].box, dual ? colour : 0xffcb6b);
      (edges.material as THREE.LineBasicMaterial).transparent = true;
      (edges.material as THREE.LineBasicMaterial).opacity = 0.9;
      group.add(edges);
    }
    if (s.current >= 0) {
      const box = nodes[s.current].box;
      group.add(boxEdges(box, dual ? colour : 0xffffff));
      // A translucent fill: the walks' colours are also two of the depth colours, so the edges alone do not stand out.
      if (dual) group.add(fill(box, colour));
    }
    if (s.best) {
      const ringed = dual && kind === 'stack';
      const material = new THREE.MeshBasicMaterial({ color: dual ? colour : 0x9be37a, wireframe: ringed });
      const dot = new THREE.Mesh(new THREE.SphereGeometry(far / (ringed ? 220 : 300), 12, 8), material);
      dot.position.copy(o.clone().addScaledVector(d, s.best.t));
      group.add(dot);
    }
  }
}

function fill(box: AABB, colour: number): THREE.Mesh {
  const size = [0, 1, 2].map((k) => Math.max(box.max[k] - box.min[k], 1e-6)) as [number, number, number];
  const material = new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.28, depthWrite: false });
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(...size), material);
  mesh.position.set(...([0, 1, 2].map((k) => (box.min[k] + box.max[k]) / 2) as [number, number, number]));
  return mesh;
}
