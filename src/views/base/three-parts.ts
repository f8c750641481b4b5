/** three.js objects shared by the 3D views of the structures: the mesh, wireframe boxes, voxels, rays, points, picked triangles. */
import * as THREE from 'three';
import type { AABB, TriangleMesh } from '../../core/types';

const meshCache = new WeakMap<TriangleMesh, THREE.BufferGeometry>();

/** The scene's triangles as a lit, slightly see-through surface (so cells inside stay visible). */
export function meshObject(mesh: TriangleMesh, opacity = 0.55): THREE.Mesh {
  let geometry = meshCache.get(mesh);
  if (!geometry) {
    geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(mesh.positions), 3));
    geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
    geometry.computeVertexNormals();
    meshCache.set(mesh, geometry);
  }
  // A clone, so disposing the view's objects does not dispose the cached geometry.
  return new THREE.Mesh(geometry.clone(), new THREE.MeshStandardMaterial({
    color: 0x9aa7bd, roughness: 0.7, metalness: 0.05, transparent: opacity < 1, opacity, side: THREE.DoubleSide, depthWrite: opacity >= 1,
  }));
}

export function boxEdges(box: AABB, color: number): THREE.LineSegments {
  const size = [0, 1, 2].map((k) => Math.max(box.max[k] - box.min[k], 1e-9));
  const edges = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(size[0], size[1], size[2])), new THREE.LineBasicMaterial({ color }));
  edges.position.set((box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2);
  return edges;
}

export function orderColorHex(i: number, n: number): number {
  const c = new THREE.Color();
  const f = n <= 1 ? 0 : i / (n - 1);
  c.setHSL((205 - 150 * f) / 360, 0.8, 0.62);
  return c.getHex();
}

/** A translucent box (a voxel) with edges. */
export function voxel(min: number[], max: number[], color: number, opacity: number, edges = true): THREE.Object3D {
  const size = [0, 1, 2].map((k) => Math.max(max[k] - min[k], 1e-9));
  const geometry = new THREE.BoxGeometry(size[0], size[1], size[2]);
  const group = new THREE.Group();
  group.add(new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color, transparent: true, opacity, depthWrite: false })));
  if (edges) group.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry), new THREE.LineBasicMaterial({ color })));
  group.position.set((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2);
  return group;
}

export function rayLine(origin: number[], direction: number[], length: number, color = 0xff6b6b): THREE.Line {
  const o = new THREE.Vector3(origin[0], origin[1], origin[2]), d = new THREE.Vector3(direction[0], direction[1], direction[2]);
  return new THREE.Line(new THREE.BufferGeometry().setFromPoints([o, o.clone().addScaledVector(d, length)]), new THREE.LineBasicMaterial({ color }));
}

export function dot(p: number[], radius: number, color: number): THREE.Mesh {
  const m = new THREE.Mesh(new THREE.SphereGeometry(radius, 12, 8), new THREE.MeshBasicMaterial({ color }));
  m.position.set(p[0], p[1], p[2]);
  return m;
}

/** Some triangles of a mesh as one flat-coloured, double-sided object (the ones a step tests). */
export function trianglesObject(mesh: { positions: ArrayLike<number>; indices: ArrayLike<number> }, triangles: number[], color: number, opacity = 0.9): THREE.Mesh {
  const positions = new Float32Array(triangles.length * 9);
  triangles.forEach((tri, n) => {
    for (let v = 0; v < 3; v++) {
      const i = mesh.indices[3 * tri + v] * 3;
      positions[9 * n + 3 * v] = mesh.positions[i];
      positions[9 * n + 3 * v + 1] = mesh.positions[i + 1];
      positions[9 * n + 3 * v + 2] = mesh.positions[i + 2];
    }
  });
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  return new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color, transparent: opacity < 1, opacity, side: THREE.DoubleSide, depthTest: false }));
}
