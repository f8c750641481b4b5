/**
 * The 3D meshes the structure widgets show, built once and cached: small
 * enough to rebuild a structure at once on a laptop, large enough to look real.
 */
import type { TriangleMesh } from '../../core/types';
import { stanfordBunny, teapot, torusKnot } from '../../scenes/meshes';

/** The meshes of the tree structures' 3D views (a few thousand triangles). */
export type MeshName = 'torus' | 'teapot' | 'bunny';
/** The smaller meshes of the grid and octree walks (a few hundred triangles: each test is a step). */
export type GridMeshName = 'teapot' | 'torus';

const meshes = new Map<string, TriangleMesh>();

function cached(key: string, make: () => TriangleMesh): TriangleMesh {
  let m = meshes.get(key);
  if (!m) { m = make(); meshes.set(key, m); }
  return m;
}

export function mesh(name: MeshName): TriangleMesh {
  return cached(`tree:${name}`, () => (name === 'torus' ? torusKnot(3000) : name === 'teapot' ? teapot(4) : stanfordBunny()));
}

export function gridMesh(name: GridMeshName): TriangleMesh {
  return cached(`grid:${name}`, () => (name === 'teapot' ? teapot(2) : torusKnot(600)));
}
