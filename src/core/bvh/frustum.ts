/**
 * View-frustum culling with a BVH, for rasterization: which triangles may be
 * inside the camera's view? The frustum is six planes with inward normals
 * (a point p is inside a plane [a, b, c, d] when a*px + b*py + c*pz + d >= 0).
 * A box is tested against each plane by two corners (Greene 1994; Assarsson &
 * Moller 2000 "Optimized view frustum culling"): the p-vertex, the corner
 * farthest along the normal, and the n-vertex, the nearest.
 *   - p-vertex outside some plane: the whole box is outside   -> 'outside' (culled)
 *   - n-vertex inside every plane: the whole box is inside    -> 'inside' (all accepted)
 *   - otherwise                                                -> 'intersecting' (descend)
 * The test is conservative (a box near a frustum corner can be kept though it
 * misses), and leaves apply the SAME test to each triangle's own box, so the
 * result equals testing every triangle's box by brute force: the tree only
 * saves work. Because the subtree's triangles are consecutive in leaf order,
 * an 'inside' node adds them all without visiting its children.
 */
import type { Vec3 } from '../types';
import type { Tracer } from '../trace';
import { describe } from '../errors';
import { isLeaf, leafCount, leafFirst, skipLinkOf, rightChild, type BvhNodes } from './layout';
import type { BvhMeshData } from './bvh';

export const FRUSTUM_STEPS = ['outside', 'inside', 'intersecting', 'leaf-test', 'done'] as const;
export const frustumSource = 'src/core/bvh/frustum.ts';

/** [a, b, c, d]: inside where a*x + b*y + c*z + d >= 0. */
export type Plane = [number, number, number, number];

export interface FrustumCamera {
  position: Vec3;
  target: Vec3;
  up: Vec3;
  /** Vertical field of view in degrees, in (0, 180). */
  fov: number;
  /** Width / height. */
  aspect: number;
  near: number;
  far: number;
}

export type FrustumEvent =
  /** The node's box is outside `plane` (its p-vertex is behind it): the subtree is culled. */
  | { step: 'outside'; node: number; plane: number; stack: number[] }
  /** The node's box is inside all planes: triangles[first .. first + count) are accepted at once. */
  | { step: 'inside'; node: number; first: number; count: number; stack: number[] }
  /** The box crosses a plane: descend (children pushed) or, at a leaf, test each triangle's box. */
  | { step: 'intersecting'; node: number; leaf: boolean; stack: number[] }
  | { step: 'leaf-test'; node: number; triangle: number; accepted: boolean }
  | { step: 'done'; accepted: number; nodesTested: number; nodesCulled: number };

export interface FrustumResult {
  /** The accepted triangles, ascending. */
  triangles: Uint32Array;
  nodesTested: number;
  nodesCulled: number;
  nodesAccepted: number;
  trianglesTested: number;
}

export const OUTSIDE = 0;
export const INTERSECTING = 1;
export const INSIDE = 2;

/** The six inward planes (left, right, bottom, top, near, far) of a pinhole camera. */
export function frustumFromCamera(camera: FrustumCamera): Plane[] {
  if (camera === null || typeof camera !== 'object') throw new TypeError(`camera must be an object, got ${describe(camera)}`);
  const eye = vec3('camera.position', camera.position), target = vec3('camera.target', camera.target), up = vec3('camera.up', camera.up);
  const { fov, aspect, near, far } = camera;
  if (typeof fov !== 'number' || !(fov > 0 && fov < 180)) throw new RangeError(`camera.fov must be in (0, 180) degrees, got ${describe(fov)}`);
  if (typeof aspect !== 'number' || !(aspect > 0) || !Number.isFinite(aspect)) throw new RangeError(`camera.aspect must be a positive finite number, got ${describe(aspect)}`);
  if (typeof near !== 'number' || !(near > 0) || !Number.isFinite(near)) throw new RangeError(`camera.near must be a positive finite number, got ${describe(near)}`);
  if (typeof far !== 'number' || !(far > near) || !Number.isFinite(far)) throw new RangeError(`camera.far must be finite and greater than camera.near, got ${describe(far)}`);
  const f = normalize(sub(target, eye), 'camera.target - camera.position');
  const right = normalize(cross(f, up), 'camera.up x view direction (up must not be parallel to the view)');
  const u = cross(right, f);
  const th = Math.tan((fov * Math.PI) / 360), tw = th * aspect;
  // In camera coordinates (x right, y up, z forward) the sides are x >= -tw z, x <= tw z, ...
  const side = (n: Vec3): Plane => { const m = normalize(n, 'plane'); return [m[0], m[1], m[2], -dot(m, eye)]; };
  return [
    side(add(right, scale(f, tw))),
    side(add(scale(right, -1), scale(f, tw))),
    side(add(u, scale(f, th))),
    side(add(scale(u, -1), scale(f, th))),
    [f[0], f[1], f[2], -dot(f, eye) - near],
    [-f[0], -f[1], -f[2], dot(f, eye) + far],
  ];
}

/**
 * Classifies the box [minX..maxX] x ... against the planes: OUTSIDE (0),
 * INTERSECTING (1) or INSIDE (2). `plane` of the result object is the first
 * plane the box is outside of (-1 otherwise). No allocation: `out` is reused.
 */
export function classifyBox(
  planes: ArrayLike<number>, planeCount: number,
  minX: number, minY: number, minZ: number, maxX: number, maxY: number, maxZ: number,
  out: { plane: number },
): number {
  let result = INSIDE;
  for (let i = 0, o = 0; i < planeCount; i++, o += 4) {
    const a = planes[o], b = planes[o + 1], c = planes[o + 2], d = planes[o + 3];
    // p-vertex: the corner farthest along the normal. If even it is behind the plane, the box is out.
    const px = a >= 0 ? maxX : minX, py = b >= 0 ? maxY : minY, pz = c >= 0 ? maxZ : minZ;
    if (a * px + b * py + c * pz + d < 0) { out.plane = i; return OUTSIDE; }
    // n-vertex: the nearest corner. Behind the plane: the box straddles it.
    const nx = a >= 0 ? minX : maxX, ny = b >= 0 ? minY : maxY, nz = c >= 0 ? minZ : maxZ;
    if (a * nx + b * ny + c * nz + d < 0) result = INTERSECTING;
  }
  out.plane = -1;
  return result;
}

/** Checks planes and packs them into one Float64Array (4 numbers a plane). */
export function packPlanes(planes: Plane[]): Float64Array {
  if (!Array.isArray(planes) || planes.length === 0) throw new TypeError('planes must be a non-empty array of [a, b, c, d] (6 for a frustum)');
  const packed = new Float64Array(4 * planes.length);
  planes.forEach((p, i) => {
    if (!Array.isArray(p) || p.length !== 4) throw new TypeError(`planes[${i}] must be [a, b, c, d]`);
    for (let k = 0; k < 4; k++) {
      if (typeof p[k] !== 'number' || !Number.isFinite(p[k])) throw new RangeError(`planes[${i}][${k}] must be a finite number, got ${describe(p[k])}`);
      packed[4 * i + k] = p[k];
    }
    if (p[0] === 0 && p[1] === 0 && p[2] === 0) throw new RangeError(`planes[${i}] has a zero normal`);
  });
  return packed;
}

/** The triangles of `bvh` whose boxes meet the frustum, by a walk with an explicit stack. */
export function cullFrustum(bvh: BvhMeshData, planes: Plane[], trace?: Tracer<FrustumEvent>): FrustumResult {
  const packed = packPlanes(planes), planeCount = planes.length;
  const { nodes, positions: p, leafIndices, stack } = bvh;
  const { bounds: b, floatStride, nodeCount, triangles } = nodes;
  const accepted = new Uint32Array(triangles.length);
  const where = { plane: -1 };
  let count = 0, nodesTested = 0, nodesCulled = 0, nodesAccepted = 0, trianglesTested = 0;
  let sp = 0;
  if (nodeCount > 0) stack[sp++] = 0;
  while (sp > 0) {
    const node = stack[--sp];
    const f = node * floatStride;
    nodesTested++;
    const side = classifyBox(packed, planeCount, b[f], b[f + 1], b[f + 2], b[f + 3], b[f + 4], b[f + 5], where);
    if (side === OUTSIDE) {
      nodesCulled++;
      trace?.({ step: 'outside', node, plane: where.plane, stack: Array.from(stack.subarray(0, sp)) }); // @step outside
      continue;
    }
    if (side === INSIDE) {
      // The subtree's triangles are consecutive: from its leftmost leaf to the next subtree's.
      nodesAccepted++;
      const first = firstTriangle(nodes, node);
      const next = skipLinkOf(nodes, node);
      const end = next === nodeCount ? triangles.length : firstTriangle(nodes, next);
      for (let i = first; i < end; i++) accepted[count++] = triangles[i];
      trace?.({ step: 'inside', node, first, count: end - first, stack: Array.from(stack.subarray(0, sp)) }); // @step inside
      continue;
    }
    const leaf = isLeaf(nodes, node);
    if (!leaf) {
      stack[sp++] = rightChild(nodes, node);
      stack[sp++] = node + 1;
    }
    trace?.({ step: 'intersecting', node, leaf, stack: Array.from(stack.subarray(0, sp)) }); // @step intersecting
    if (!leaf) continue;
    // A straddling leaf: the same test on each triangle's own box (as brute force would).
    const first = leafFirst(nodes, node), end = first + leafCount(nodes, node);
    for (let i = first; i < end; i++) {
      const a = 3 * leafIndices[3 * i], c = 3 * leafIndices[3 * i + 1], d = 3 * leafIndices[3 * i + 2];
      trianglesTested++;
      const ok = classifyBox(packed, planeCount,
        Math.min(p[a], p[c], p[d]), Math.min(p[a + 1], p[c + 1], p[d + 1]), Math.min(p[a + 2], p[c + 2], p[d + 2]),
        Math.max(p[a], p[c], p[d]), Math.max(p[a + 1], p[c + 1], p[d + 1]), Math.max(p[a + 2], p[c + 2], p[d + 2]), where) !== OUTSIDE;
      if (ok) accepted[count++] = triangles[i];
      trace?.({ step: 'leaf-test', node, triangle: triangles[i], accepted: ok }); // @step leaf-test
    }
  }
  trace?.({ step: 'done', accepted: count, nodesTested, nodesCulled }); // @step done
  return { triangles: accepted.slice(0, count).sort(), nodesTested, nodesCulled, nodesAccepted, trianglesTested };
}

/** Index into `triangles` of the first triangle under `node`: follow left children down to a leaf. */
function firstTriangle(nodes: BvhNodes, node: number): number {
  while (!isLeaf(nodes, node)) node++;
  return leafFirst(nodes, node);
}

function vec3(name: string, v: unknown): Vec3 {
  if (!Array.isArray(v) || v.length !== 3) throw new TypeError(`${name} must be an array [x, y, z]`);
  for (let i = 0; i < 3; i++) {
    if (typeof v[i] !== 'number' || !Number.isFinite(v[i])) throw new RangeError(`${name}[${i}] must be a finite number, got ${describe(v[i])}`);
  }
  return v as Vec3;
}
function sub(a: Vec3, b: Vec3): Vec3 { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function add(a: Vec3, b: Vec3): Vec3 { return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]; }
function scale(a: Vec3, s: number): Vec3 { return [a[0] * s, a[1] * s, a[2] * s]; }
function dot(a: Vec3, b: Vec3): number { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a: Vec3, b: Vec3): Vec3 { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function normalize(a: Vec3, what: string): Vec3 {
  const l = Math.hypot(a[0], a[1], a[2]);
  if (!(l > 0) || !Number.isFinite(l)) throw new RangeError(`${what} has zero length`);
  return [a[0] / l, a[1] / l, a[2] / l];
}
