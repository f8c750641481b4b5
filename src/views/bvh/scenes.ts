/** Scenes of the BVH widgets: seeded walls in 2D (extruded into thin quads) and small meshes in 3D. */
import { BVH, type BvhBuilder } from '../../core/bvh';
import { randomSegments2, type Segment2 } from '../../core/scenes/scenes2d';
import { extrudeWalls } from './model';
import { mesh, type MeshName } from '../base/meshes';

export interface WallScene {
  walls: Segment2[];
  bvh: BVH;
}

export function wallScene(count: number, seed: number, builder: BvhBuilder, leafSize = 2): WallScene {
  const walls = randomSegments2(count, seed, 0.25);
  return { walls, bvh: new BVH(extrudeWalls(walls), { builder, leafSize }) };
}

export function meshBvh(name: MeshName, builder: BvhBuilder): BVH {
  return new BVH(mesh(name), { builder });
}

export { mesh, type MeshName };
