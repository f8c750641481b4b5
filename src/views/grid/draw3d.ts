/**
 * The grid DDA in 3D: the mesh in the grid's box, and at each step the voxels
 * walked so far (translucent cubes in walk colours), the current cell, the
 * triangles tested (yellow) and skipped by the mailbox (violet) in this cell,
 * the best hit (green) and the ray.
 */
import type * as THREE from 'three';
import type { UniformGrid } from '../../core/grid';
import type { AABB, Ray, TriangleMesh, Vec3 } from '../../core/types';
import { boxEdges, dot, meshObject, orderColorHex, rayLine, trianglesObject, voxel } from '../base/three-parts';
import type { GridWalk } from './walk';

/** The mesh and the grid's box; returns the box to frame. */
export function buildGrid3d(group: THREE.Group, mesh: TriangleMesh, grid: UniformGrid): AABB {
  group.add(meshObject(mesh, 0.5));
  const b = grid.data.bounds;
  group.add(boxEdges(b, 0x56627a));
  return b;
}

export function drawGrid3d(group: THREE.Group, mesh: TriangleMesh, grid: UniformGrid, ray: Ray, s: GridWalk): void {
  const { min } = grid.data.bounds;
  const size = grid.data.cellSize;
  const box = (c: Vec3) => ({ lo: [0, 1, 2].map((k) => min[k] + c[k] * size[k]), hi: [0, 1, 2].map((k) => min[k] + (c[k] + 1) * size[k]) });
  s.cells.forEach((c, n) => {
    const { lo, hi } = box(c);
    group.add(voxel(lo, hi, orderColorHex(n, Math.max(2, s.cells.length)), 0.16, true));
  });
  if (s.current) {
    const { lo, hi } = box(s.current);
    group.add(boxEdges({ min: lo as Vec3, max: hi as Vec3 }, 0xffb454));
  }
  // The triangles this cell's step tested (yellow) and skipped by the mailbox (violet).
  if (s.tested.length) group.add(trianglesObject(mesh, s.tested, 0xffcb6b, 0.85));
  if (s.skipped.length) group.add(trianglesObject(mesh, s.skipped, 0xc792ea, 0.85));
  if (s.best) group.add(trianglesObject(mesh, [s.best.triangle], 0x9be37a, 1));
  const b = grid.data.bounds;
  const extent = Math.max(...[0, 1, 2].map((k) => b.max[k] - b.min[k]));
  const len = Math.hypot(...ray.direction);
  const end = s.event?.step === 'stop' && s.best ? s.best.t : (extent * 3) / len;
  group.add(rayLine(ray.origin, ray.direction, end));
  if (s.best) {
    const p = [0, 1, 2].map((k) => ray.origin[k] + ray.direction[k] * s.best!.t);
    group.add(dot(p, extent / 90, 0x9be37a));
  }
}
