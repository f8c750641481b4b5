/**
 * The octree traversal in 3D: the mesh in the root's cube, and at each step
 * the leaves entered (faint blue), the nested cubes down to the current node
 * (the current one orange), the triangles a leaf tests, the hit and the ray.
 */
import type * as THREE from 'three';
import type { Octree } from '../../core/octree';
import type { AABB, Ray, TriangleMesh, Vec3 } from '../../core/types';
import { boxEdges, dot, meshObject, rayLine, trianglesObject, voxel } from '../base/three-parts';
import type { OctreeWalk } from './walk';

/** A node's cube, as octreeCells gives it. */
export interface OctreeBox { min: number[]; max: number[]; leaf: boolean; depth: number }

/** The mesh and the root's cube; returns the box to frame. */
export function buildOctree3d(group: THREE.Group, mesh: TriangleMesh, octree: Octree): AABB {
  group.add(meshObject(mesh, 0.45));
  const b = octree.data.bounds;
  group.add(boxEdges(b, 0x56627a));
  return b;
}

export function drawOctree3d(
  group: THREE.Group, mesh: TriangleMesh, octree: Octree, boxes: Map<number, OctreeBox>, ray: Ray, f: OctreeWalk,
): void {
  for (const n of f.leaves) {
    const b = boxes.get(n);
    if (b) group.add(voxel(b.min, b.max, 0x5fb3ff, 0.08, false));
  }
  f.path.forEach((n, i) => {
    const b = boxes.get(n);
    if (!b) return;
    if (i === f.path.length - 1) group.add(voxel(b.min, b.max, 0xffb454, 0.14, true));
    else group.add(boxEdges({ min: b.min as Vec3, max: b.max as Vec3 }, 0x8a6a3a));
  });
  // The current leaf's triangles while they are tested, and the hit.
  const e = f.event;
  if (e && e.step === 'leaf-test' && 'triangles' in e && e.triangles.length) group.add(trianglesObject(mesh, e.triangles, 0xffcb6b, 0.8));
  if (f.hit) group.add(trianglesObject(mesh, [f.hit.id], 0x9be37a, 1));
  const b = octree.data.bounds;
  const size = b.max[0] - b.min[0];
  const len = Math.hypot(...ray.direction);
  group.add(rayLine(ray.origin, ray.direction, f.hit ? f.hit.t : (size * 3) / len));
  if (f.hit) group.add(dot([0, 1, 2].map((k) => ray.origin[k] + ray.direction[k] * f.hit!.t), size / 90, 0x9be37a));
}
