/**
 * What the kd builders see of a scene: a count, a dimension and one box a
 * primitive. Triangles (3D meshes), 2D boxes, 2D segments and points all
 * become boxes here; the traversal tests the real primitive through a
 * leaf-test callback, so ONE build and ONE traversal serve 2D and 3D.
 *
 * 2D scenes are kept in the plane z = 0 as boxes and segments (not as
 * triangles: a ray lying in z = 0 never hits a triangle lying in z = 0 under
 * the watertight test, whose determinant is then 0). A 2D tree is built with
 * dims = 2, so only axes 0 and 1 are split, and the ray's z direction is 0.
 */
import type { TriangleMesh, Vec2, Vec3 } from '../types';
import { validateMesh } from '../geometry/validate';
import { triangleBounds } from '../geometry/mesh';
import type { Box2, Segment2 } from '../scenes/scenes2d';
import { describe } from '../errors';

export interface KdPrimitives {
  count: number;
  /** The dimension of the scene: 3 for meshes, 2 for scenes in the plane z = 0. */
  dims: 2 | 3;
  /** minX, minY, minZ, maxX, maxY, maxZ for each primitive. */
  bounds: Float64Array;
}

export function meshPrimitives(mesh: TriangleMesh): KdPrimitives {
  validateMesh(mesh);
  return { count: mesh.indices.length / 3, dims: 3, bounds: triangleBounds(mesh) };
}

export function boxPrimitives2(boxes: Box2[], name = 'boxes'): KdPrimitives {
  if (!Array.isArray(boxes)) throw new TypeError(`${name} must be an array of { min: [x, y], max: [x, y] }`);
  const bounds = new Float64Array(boxes.length * 6);
  boxes.forEach((b, i) => {
    const min = vec2(`${name}[${i}].min`, b?.min), max = vec2(`${name}[${i}].max`, b?.max);
    if (min[0] > max[0] || min[1] > max[1]) throw new RangeError(`${name}[${i}] has min greater than max`);
    bounds.set([min[0], min[1], 0, max[0], max[1], 0], 6 * i);
  });
  return { count: boxes.length, dims: 2, bounds };
}

export function segmentPrimitives2(segments: Segment2[], name = 'segments'): KdPrimitives {
  if (!Array.isArray(segments)) throw new TypeError(`${name} must be an array of { a: [x, y], b: [x, y] }`);
  const bounds = new Float64Array(segments.length * 6);
  segments.forEach((s, i) => {
    const a = vec2(`${name}[${i}].a`, s?.a), b = vec2(`${name}[${i}].b`, s?.b);
    bounds.set([Math.min(a[0], b[0]), Math.min(a[1], b[1]), 0, Math.max(a[0], b[0]), Math.max(a[1], b[1]), 0], 6 * i);
  });
  return { count: segments.length, dims: 2, bounds };
}

/** A point set as flat xyz triples (z = 0 for 2D points) and its dimension. */
export interface KdPointSet {
  dims: 2 | 3;
  xyz: Float64Array;
  count: number;
}

/** Accepts [x, y][] (dims 2), [x, y, z][] (dims 3) or a Float64Array of xyz triples (dims 3). */
export function toPointSet(points: Vec2[] | Vec3[] | Float64Array, name = 'points'): KdPointSet {
  if (points instanceof Float64Array) {
    if (points.length % 3 !== 0) throw new RangeError(`${name} holds ${points.length} numbers, not a whole number of xyz points`);
    for (let i = 0; i < points.length; i++) {
      if (!Number.isFinite(points[i])) {
        throw new RangeError(`${name}: point ${Math.floor(i / 3)} has a non-finite ${'xyz'[i % 3]} coordinate (${describe(points[i])})`);
      }
    }
    return { dims: 3, xyz: points, count: points.length / 3 };
  }
  if (!Array.isArray(points)) throw new TypeError(`${name} must be an array of points or a Float64Array`);
  const dims = points.length > 0 && Array.isArray(points[0]) && points[0].length === 3 ? 3 : 2;
  const xyz = new Float64Array(points.length * 3);
  points.forEach((p, i) => {
    if (!Array.isArray(p) || p.length !== dims) throw new TypeError(`${name}[${i}] must be an array of ${dims} numbers`);
    for (let k = 0; k < dims; k++) {
      if (typeof p[k] !== 'number' || !Number.isFinite(p[k])) {
        throw new RangeError(`${name}[${i}][${k}] must be a finite number, got ${describe(p[k])}`);
      }
      xyz[3 * i + k] = p[k];
    }
  });
  return { dims, xyz, count: points.length };
}

/** Points as zero-size boxes (every event of a point is planar), times `scale` (a power of two: exact). */
export function pointPrimitives(set: KdPointSet, scale = 1): KdPrimitives {
  const bounds = new Float64Array(set.count * 6);
  for (let i = 0; i < set.count; i++) {
    for (let k = 0; k < 3; k++) {
      bounds[6 * i + k] = set.xyz[3 * i + k] * scale;
      bounds[6 * i + 3 + k] = set.xyz[3 * i + k] * scale;
    }
  }
  return { count: set.count, dims: set.dims, bounds };
}

function vec2(name: string, v: unknown): Vec2 {
  if (!Array.isArray(v) || v.length !== 2) throw new TypeError(`${name} must be an array [x, y]`);
  for (let k = 0; k < 2; k++) {
    if (typeof v[k] !== 'number' || !Number.isFinite(v[k])) throw new RangeError(`${name}[${k}] must be a finite number, got ${describe(v[k])}`);
  }
  return v as Vec2;
}
