/**
 * The scenes of the grid widgets. 2D: a small hand-made room of walls in the
 * unit square; each wall is a vertical quad (two triangles) standing on the
 * z = 0 plane, so a 2D ray (z = 0, dz = 0) hits it where it crosses the wall
 * and the grid is the real 3D grid with one layer of cells. 3D: small meshes.
 */
import type { Ray, TriangleMesh, Vec3 } from '../../core/types';
import type { Vec2 } from '../../core/types';

export interface Wall2 { a: Vec2; b: Vec2 }

/** The walls of the 2D scene (they reach x = 0, x = 1, y = 0 and y = 1, so the grid covers the unit square). */
export const GRID_WALLS: Wall2[] = [
  { a: [0.05, 1.0], b: [0.42, 0.66] },
  { a: [0.56, 0.12], b: [0.96, 0.44] },
  { a: [0.24, 0.0], b: [0.34, 0.36] },
  { a: [0.0, 0.32], b: [0.12, 0.56] },
  { a: [0.62, 0.74], b: [1.0, 0.97] },
  // A long wall the default ray runs beside: it sits in many cells, so the mailbox skips it.
  { a: [0.18, 0.52], b: [0.9, 0.62] },
];

/** Half height of a wall quad below and above z = 0 (unequal, so the quads' diagonals do not cross z = 0 at their middles). */
const Z_LOW = -0.35, Z_HIGH = 0.45;

/** The walls as triangles: wall w is triangles 2w and 2w + 1. */
export function wallMesh(walls: Wall2[] = GRID_WALLS): TriangleMesh {
  const positions = new Float64Array(walls.length * 12);
  const indices = new Uint32Array(walls.length * 6);
  walls.forEach((w, i) => {
    positions.set([w.a[0], w.a[1], Z_LOW, w.b[0], w.b[1], Z_LOW, w.b[0], w.b[1], Z_HIGH, w.a[0], w.a[1], Z_HIGH], 12 * i);
    indices.set([4 * i, 4 * i + 1, 4 * i + 2, 4 * i, 4 * i + 2, 4 * i + 3], 6 * i);
  });
  return { positions, indices };
}

export const GRID_RAY_2D: Ray = { origin: [-0.18, 0.15, 0], direction: [1, 0.45, 0] };

export { gridMesh, type GridMeshName } from '../base/meshes';

export function vec(x: number, y: number, z: number): Vec3 {
  return [x, y, z];
}
