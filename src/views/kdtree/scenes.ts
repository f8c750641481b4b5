/** The scenes the kd-tree widgets offer, built from seeded generators (a link reproduces them exactly). */
import { kdLectureExample, KdScene2, KdTreeAccelerator, type KdBuildOptions, type KdStrategy } from '../../core/kdtree';
import { randomBoxes2, randomSegments2, type Box2, type Segment2 } from '../../core/scenes/scenes2d';
import type { Ray } from '../../core/types';
import { mesh, type MeshName } from '../base/meshes';

export { mesh, type MeshName };

export type Scene2Name = 'lecture' | 'boxes' | 'segments';

export interface Scene2 {
  boxes?: Box2[];
  segments?: Segment2[];
  ray: Ray;
  options: KdBuildOptions;
}

/** The 2D scene: the lecture's worked example (its own build options and ray), or seeded boxes or segments. */
export function scene2(name: Scene2Name, count: number, seed: number, strategy: KdStrategy): Scene2 {
  if (name === 'lecture') {
    const ex = kdLectureExample();
    return { boxes: ex.boxes, ray: ex.ray, options: ex.options };
  }
  const options: KdBuildOptions = { strategy, dims: 2 };
  const ray: Ray = { origin: [-0.05, 0.12, 0], direction: [1, 0.62, 0] };
  return name === 'boxes' ? { boxes: randomBoxes2(count, seed), ray, options } : { segments: randomSegments2(count, seed), ray, options };
}

export function buildScene2(scene: Scene2, options: KdBuildOptions = scene.options): KdScene2 {
  return new KdScene2(scene.boxes ? { boxes: scene.boxes } : { segments: scene.segments! }, options);
}


export function buildMesh(name: MeshName, strategy: KdStrategy): KdTreeAccelerator {
  return new KdTreeAccelerator(mesh(name), { strategy });
}
