/**
 * The 3D meshes the structure widgets show, built once and cached: small
 * enough to rebuild a structure at once on a laptop, large enough to look real.
 * They are made with three.js's geometry (src/scenes/meshes.ts), so they load
 * with the 3D view: `await loadMeshes()` first (the kit's 3D view does), then
 * `mesh(name)` answers at once. A 2D page never downloads three.js for them.
 */
import type { TriangleMesh } from '../../core/types';
import type * as Scenes from '../../scenes/meshes';

/** The meshes of the tree structures' 3D views (a few thousand triangles). */
export type MeshName = 'torus' | 'teapot' | 'bunny';
/** The smaller meshes of the grid and octree walks (a few hundred triangles: each test is a step). */
export type GridMeshName = 'teapot' | 'torus';

let scenes: typeof Scenes | null = null;

/** Loads the mesh generators (and three.js with them); resolves at once when they are loaded. */
export async function loadMeshes(): Promise<void> {
  scenes ??= await import('../../scenes/meshes');
}

function generators(): typeof Scenes {
  if (!scenes) throw new Error('The 3D meshes are not loaded yet: await loadMeshes() before mesh().');
  return scenes;
}

const meshes = new Map<string, TriangleMesh>();

function cached(key: string, make: () => TriangleMesh): TriangleMesh {
  let m = meshes.get(key);
  if (!m) { m = make(); meshes.set(key, m); }
  return m;
}

export function mesh(name: MeshName): TriangleMesh {
  const { stanfordBunny, teapot, torusKnot } = generators();
  return cached(`tree:${name}`, () => (name === 'torus' ? torusKnot(3000) : name === 'teapot' ? teapot(4) : stanfordBunny()));
}

export function gridMesh(name: GridMeshName): TriangleMesh {
  const { teapot, torusKnot } = generators();
  return cached(`grid:${name}`, () => (name === 'teapot' ? teapot(2) : torusKnot(600)));
}
