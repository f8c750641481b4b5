/**
 * Input checks shared by every structure. A build or query with bad input
 * throws here, before any tree is touched, with a message naming the culprit.
 */
import type { Ray, TriangleMesh, Vec3 } from '../types';
import { describe } from '../errors';
import { RAW_EXPONENT_LIMIT, exponentOf, rayInRawRange, rayRangeMessage, requireRawRange } from './range';

/**
 * Checks a mesh: xyz triples of finite numbers, three indices a triangle, each inside the vertex array,
 * and (unless `checkRange` is false: the registry rescales such scenes first) coordinates within
 * the range where a structure answers exactly (geometry/range.ts). Returns the largest |coordinate|
 * (largestMagnitude's number, measured on the way), so a caller needs no second pass for it.
 */
export function validateMesh(mesh: TriangleMesh, name = 'mesh', checkRange = true): number {
  if (mesh === null || typeof mesh !== 'object') throw new TypeError(`${name} must be { positions, indices }, got ${describe(mesh)}`);
  const { positions, indices } = mesh;
  if (!(positions instanceof Float32Array || positions instanceof Float64Array)) {
    throw new TypeError(`${name}.positions must be a Float32Array or Float64Array`);
  }
  if (!(indices instanceof Uint32Array)) throw new TypeError(`${name}.indices must be a Uint32Array`);
  if (positions.length % 3 !== 0) {
    throw new RangeError(`${name}.positions holds ${positions.length} numbers, which is not a whole number of xyz vertices`);
  }
  if (indices.length % 3 !== 0) {
    throw new RangeError(`${name}.indices holds ${indices.length} indices, which is not a whole number of triangles (3 each)`);
  }
  let largest = 0;
  for (let i = 0; i < positions.length; i++) {
    const a = Math.abs(positions[i]);
    if (a > largest) largest = a;
    if (!Number.isFinite(positions[i])) {
      const vertex = Math.floor(i / 3);
      throw new RangeError(`${name}: vertex ${vertex} has a non-finite ${'xyz'[i % 3]} coordinate (${describe(positions[i])})`);
    }
  }
  if (checkRange && largest > 0 && Math.abs(exponentOf(largest)) >= RAW_EXPONENT_LIMIT) requireRawRange(largest);
  const vertexCount = positions.length / 3;
  for (let i = 0; i < indices.length; i++) {
    if (indices[i] >= vertexCount) {
      throw new RangeError(
        `${name}: triangle ${Math.floor(i / 3)} uses vertex index ${indices[i]}, past the ${vertexCount} vertices of the mesh`,
      );
    }
  }
  return largest;
}

/** `name` and `part` are joined only for a message: validating runs once a ray, and must not build strings. */
function requireVec3(name: string, part: string, v: unknown): Vec3 {
  if (!Array.isArray(v) || v.length !== 3) throw new TypeError(`${name}${part} must be an array [x, y, z]`);
  for (let i = 0; i < 3; i++) {
    if (typeof v[i] !== 'number' || !Number.isFinite(v[i])) {
      throw new RangeError(`${name}${part}[${i}] must be a finite number, got ${describe(v[i])}`);
    }
  }
  return v as Vec3;
}

/** Checks a ray: finite origin, a finite non-zero direction, and tMin <= tMax (not NaN). */
export function validateRay(ray: Ray, name = 'ray'): void {
  if (ray === null || typeof ray !== 'object') throw new TypeError(`${name} must be { origin, direction }, got ${describe(ray)}`);
  requireVec3(name, '.origin', ray.origin);
  const d = requireVec3(name, '.direction', ray.direction);
  if (d[0] === 0 && d[1] === 0 && d[2] === 0) {
    throw new RangeError(`${name}.direction is the zero vector: a ray needs a direction`);
  }
  const tMin = ray.tMin ?? 0;
  const tMax = ray.tMax ?? Infinity;
  // typeof, not only NaN: the string '10' compares with numbers as text would not, but wrongly all the same.
  if (typeof tMin !== 'number') throw new TypeError(`${name}.tMin must be a number, got ${describe(tMin)}`);
  if (typeof tMax !== 'number') throw new TypeError(`${name}.tMax must be a number, got ${describe(tMax)}`);
  if (Number.isNaN(tMin) || Number.isNaN(tMax)) throw new RangeError(`${name}.tMin and ${name}.tMax must not be NaN`);
  if (tMin > tMax) throw new RangeError(`${name}.tMin (${tMin}) is greater than ${name}.tMax (${tMax})`);
  const o = ray.origin;
  if (!rayInRawRange(o[0], o[1], o[2], d[0], d[1], d[2])) throw new RangeError(rayRangeMessage(name, o, d));
}
