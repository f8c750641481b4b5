/**
 * The shared 3D test meshes, as `{ positions, indices }` and nothing more:
 * three.js's TorusKnot and Teapot geometries (pure math, so Node can run them
 * too) and the Stanford bunny from the npm package `bunny`. Lives outside
 * src/core because it uses three.js; benchmarks, tests and the app import it.
 */
import { BufferGeometry, TorusKnotGeometry } from 'three';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import bunny from 'bunny';
import type { TriangleMesh } from '../core/types';
import { requireInteger } from '../core/errors';

/** Converts an indexed or non-indexed BufferGeometry to a TriangleMesh (positions as float32). */
export function fromBufferGeometry(geometry: BufferGeometry): TriangleMesh {
  const position = geometry.getAttribute('position');
  const positions = new Float32Array(position.count * 3);
  for (let i = 0; i < position.count; i++) {
    positions[3 * i] = position.getX(i);
    positions[3 * i + 1] = position.getY(i);
    positions[3 * i + 2] = position.getZ(i);
  }
  const index = geometry.getIndex();
  let indices: Uint32Array;
  if (index) {
    indices = new Uint32Array(index.count);
    for (let i = 0; i < index.count; i++) indices[i] = index.getX(i);
  } else {
    indices = new Uint32Array(position.count);
    for (let i = 0; i < position.count; i++) indices[i] = i;
  }
  geometry.dispose();
  return { positions, indices };
}

/**
 * A torus knot of about `triangles` triangles (three's TorusKnotGeometry makes
 * 2 * tubular * radial of them; radial is fixed near tubular / 8).
 */
export function torusKnot(triangles = 10_000): TriangleMesh {
  requireInteger('triangles', triangles, 8, 1 << 24);
  const radial = Math.max(3, Math.round(Math.sqrt(triangles / 16)));
  const tubular = Math.max(8, Math.round(triangles / (2 * radial)));
  return fromBufferGeometry(new TorusKnotGeometry(1, 0.3, tubular, radial));
}

/** The Utah teapot; `segments` per patch edge sets the resolution (6 gives 2,256 triangles, 10 gives 6,320). */
export function teapot(segments = 6, size = 1): TriangleMesh {
  requireInteger('segments', segments, 1, 64);
  return fromBufferGeometry(new TeapotGeometry(size, segments));
}

/** The Stanford bunny (low-resolution version from the npm package `bunny`, 3674 triangles). */
export function stanfordBunny(): TriangleMesh {
  const positions = new Float32Array(bunny.positions.length * 3);
  bunny.positions.forEach((p, i) => positions.set(p, 3 * i));
  const indices = new Uint32Array(bunny.cells.length * 3);
  bunny.cells.forEach((c, i) => indices.set(c, 3 * i));
  return { positions, indices };
}
