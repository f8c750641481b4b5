/** three.js objects shared by the 3D views of the tree structures: the mesh and wireframe boxes. */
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
