/**
 * The lab's three ray sets, each reported on its own (a structure can shine
 * on one and not on another, so no single favourable set is quoted):
 * - primary rays: one a pixel from the current camera (a pinhole);
 * - shadow rays: from each primary hit point towards a light, any hit ends them;
 * - random rays: starting at random points inside the scene's box, in random
 *   directions (the incoherent rays of path tracing and ambient occlusion).
 * Sets are flat (six numbers a ray) with one [tMin, tMax] for the whole set.
 */
import type { AABB, Ray, Vec3 } from '../types';
import { mulberry32 } from '../random';
import { requireFinite, requireInteger } from '../errors';

export interface RayBatch {
  count: number;
  /** ox, oy, oz, dx, dy, dz for each ray. */
  data: Float64Array;
  tMin: number;
  tMax: number;
}

/** A pinhole camera: where it is, what it looks at, which way is up, the vertical field of view in degrees. */
export interface Camera {
  eye: Vec3;
  target: Vec3;
  up: Vec3;
  fov: number;
}

/** Reads ray `i` of a batch into `out` (reused: no allocation a ray). */
export function batchRay(batch: RayBatch, i: number, out: Ray): Ray {
  const d = batch.data, k = 6 * i;
  out.origin[0] = d[k]; out.origin[1] = d[k + 1]; out.origin[2] = d[k + 2];
  out.direction[0] = d[k + 3]; out.direction[1] = d[k + 4]; out.direction[2] = d[k + 5];
  out.tMin = batch.tMin;
  out.tMax = batch.tMax;
  return out;
}

export function emptyRay(): Ray {
  return { origin: [0, 0, 0], direction: [0, 0, 1], tMin: 0, tMax: Infinity };
}

function sub(a: readonly number[], b: readonly number[]): Vec3 { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function cross(a: readonly number[], b: readonly number[]): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
function normalize(a: readonly number[]): Vec3 {
  const l = Math.hypot(a[0], a[1], a[2]);
  return l > 0 && Number.isFinite(l) ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 1];
}

export function boxCentre(b: AABB): Vec3 {
  return [b.min[0] / 2 + b.max[0] / 2, b.min[1] / 2 + b.max[1] / 2, b.min[2] / 2 + b.max[2] / 2];
}

/** The box's largest side (halves first, so a box of ±1e308 does not overflow). */
export function boxExtent(b: AABB): number {
  const e = Math.max(b.max[0] / 2 - b.min[0] / 2, b.max[1] / 2 - b.min[1] / 2, b.max[2] / 2 - b.min[2] / 2) * 2;
  return e > 0 && Number.isFinite(e) ? e : Math.max(Math.abs(b.max[0]), Math.abs(b.max[1]), Math.abs(b.max[2]), 1e-300);
}

/** The camera of the bench's primaryRays: on the box's diagonal, looking at its centre, 60 degrees. */
export function defaultCamera(bounds: AABB): Camera {
  const c = boxCentre(bounds), e = boxExtent(bounds);
  return { eye: [c[0] + e * 0.9, c[1] + e * 0.6, c[2] + e * 1.3], target: c, up: [0, 1, 0], fov: 60 };
}

/** The camera's frame: forward, right and up unit vectors, and the half-height of the image plane at distance 1. */
function frame(camera: Camera): { forward: Vec3; right: Vec3; up: Vec3; scale: number } {
  const forward = normalize(sub(camera.target, camera.eye));
  let right = cross(forward, camera.up);
  if (Math.hypot(...right) < 1e-12) right = cross(forward, Math.abs(forward[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0]);
  right = normalize(right);
  const up = cross(right, forward);
  return { forward, right, up, scale: Math.tan((camera.fov * Math.PI) / 360) };
}

export function checkCamera(camera: Camera, name = 'camera'): void {
  for (const key of ['eye', 'target', 'up'] as const) {
    const v = camera?.[key];
    if (!Array.isArray(v) || v.length !== 3) throw new TypeError(`${name}.${key} must be an array [x, y, z]`);
    v.forEach((x, i) => requireFinite(`${name}.${key}[${i}]`, x));
  }
  requireFinite(`${name}.fov`, camera.fov);
  if (!(camera.fov > 0 && camera.fov < 180)) throw new RangeError(`${name}.fov must be between 0 and 180 degrees, got ${camera.fov}`);
  const d = sub(camera.target, camera.eye);
  if (d[0] === 0 && d[1] === 0 && d[2] === 0) throw new RangeError(`${name}.eye and ${name}.target are the same point: the camera looks nowhere`);
}

/**
 * Rays of pixel rows y0 .. y1 - 1 of a width x height image (row 0 at the top),
 * through the pixel centres, in row order. Directions are not normalised: t
 * is measured in units of the distance to the image plane.
 */
export function cameraRays(camera: Camera, width: number, height: number, y0 = 0, y1 = height): RayBatch {
  requireInteger('width', width, 1, 1 << 14);
  requireInteger('height', height, 1, 1 << 14);
  checkCamera(camera);
  const { forward, right, up, scale } = frame(camera);
  const aspect = width / height;
  const count = width * (y1 - y0);
  const data = new Float64Array(6 * count);
  for (let y = y0; y < y1; y++) {
    const sy = (1 - ((y + 0.5) / height) * 2) * scale;
    for (let x = 0; x < width; x++) {
      const sx = (((x + 0.5) / width) * 2 - 1) * scale * aspect;
      const k = 6 * ((y - y0) * width + x);
      data[k] = camera.eye[0]; data[k + 1] = camera.eye[1]; data[k + 2] = camera.eye[2];
      for (let a = 0; a < 3; a++) data[k + 3 + a] = forward[a] + sx * right[a] + sy * up[a];
    }
  }
  return { count, data, tMin: 0, tMax: Infinity };
}

/** Turns the camera about its target: azimuth about the up axis, elevation towards it (degrees). */
export function orbitCamera(camera: Camera, azimuth: number, elevation: number): Camera {
  const { right } = frame(camera);
  const offset = sub(camera.eye, camera.target);
  const dist = Math.hypot(...offset);
  const rotate = (v: Vec3, axis: Vec3, deg: number): Vec3 => {
    // Rodrigues' rotation formula.
    const a = (deg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
    const k = normalize(axis), kv = cross(k, v), kd = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
    return [0, 1, 2].map((i) => v[i] * c + kv[i] * s + k[i] * kd * (1 - c)) as Vec3;
  };
  let o = rotate(offset, camera.up, -azimuth);
  // Elevation about the camera's right axis, stopping short of the poles.
  const next = rotate(o, right, elevation);
  const cosUp = (next[0] * camera.up[0] + next[1] * camera.up[1] + next[2] * camera.up[2]) / (dist * Math.hypot(...camera.up));
  if (Math.abs(cosUp) < 0.985) o = next;
  return { ...camera, eye: [camera.target[0] + o[0], camera.target[1] + o[1], camera.target[2] + o[2]] };
}

/** Moves the eye towards the target (factor < 1) or away from it (factor > 1). */
export function zoomCamera(camera: Camera, factor: number): Camera {
  const o = sub(camera.eye, camera.target);
  return { ...camera, eye: [camera.target[0] + o[0] * factor, camera.target[1] + o[1] * factor, camera.target[2] + o[2] * factor] };
}

/**
 * A camera from which at least `fraction` of the primary rays hit: the
 * default camera, moved closer to the target step by step while fewer hit
 * (`hitFraction` counts them on a small image). Returns the camera and the
 * fraction it reached (a scene of a few slivers may never reach a third).
 */
export function fitCamera(bounds: AABB, hitFraction: (camera: Camera) => number, fraction = 1 / 3): { camera: Camera; hits: number } {
  let camera = defaultCamera(bounds);
  let best = { camera, hits: hitFraction(camera) };
  for (let step = 0; step < 10 && best.hits < fraction; step++) {
    camera = zoomCamera(camera, 0.7);
    const hits = hitFraction(camera);
    if (hits > best.hits) best = { camera, hits };
  }
  return best;
}

/** Where the lab's light is: above the box, to the side of the default camera, outside the box. */
export function defaultLight(bounds: AABB): Vec3 {
  const c = boxCentre(bounds), e = boxExtent(bounds);
  return [c[0] - e * 0.8, c[1] + e * 1.6, c[2] + e * 0.7];
}

/** A shadow ray starts this far along (in units of the distance to the light): off the surface it starts on. */
export const SHADOW_T_MIN = 1e-6;

/**
 * From each hit point (x, y, z triples) towards the light: direction = light -
 * point, so the light is at t = 1 and the set's interval is [SHADOW_T_MIN, 1).
 */
export function shadowRays(points: Float64Array, light: Vec3): RayBatch {
  const count = points.length / 3;
  const data = new Float64Array(6 * count);
  for (let i = 0; i < count; i++) {
    const k = 6 * i;
    for (let a = 0; a < 3; a++) {
      data[k + a] = points[3 * i + a];
      data[k + 3 + a] = light[a] - points[3 * i + a];
    }
  }
  return { count, data, tMin: SHADOW_T_MIN, tMax: 1 - SHADOW_T_MIN };
}

/** A uniformly random unit vector: a point of the unit ball (by rejection), pushed out to the sphere. */
export function randomDirection(random: () => number): Vec3 {
  for (;;) {
    const x = random() * 2 - 1, y = random() * 2 - 1, z = random() * 2 - 1;
    const l = x * x + y * y + z * z;
    if (l <= 1 && l >= 1e-6) { const r = Math.sqrt(l); return [x / r, y / r, z / r]; }
  }
}

/** `count` rays from uniform random points inside `bounds`, in uniformly random directions (seeded). */
export function randomInsideRays(bounds: AABB, count: number, seed = 11): RayBatch {
  requireInteger('count', count, 0, 1 << 24);
  const random = mulberry32(seed);
  const data = new Float64Array(6 * count);
  for (let i = 0; i < count; i++) {
    const k = 6 * i;
    for (let a = 0; a < 3; a++) {
      const r = random();
      // min + r * (max - min), written so that it stays inside the box at 1e±300 too.
      data[k + a] = bounds.min[a] * (1 - r) + bounds.max[a] * r;
    }
    const [x, y, z] = randomDirection(random);
    data[k + 3] = x; data[k + 4] = y; data[k + 5] = z;
  }
  return { count, data, tMin: 0, tMax: Infinity };
}

/** Every k-th ray of a batch (k odd, so the sample does not fall into one column of an image). */
export function everyKth(batch: RayBatch, k: number): RayBatch {
  if (k <= 1) return batch;
  const count = Math.ceil(batch.count / k);
  const data = new Float64Array(6 * count);
  for (let i = 0; i < count; i++) data.set(batch.data.subarray(6 * i * k, 6 * i * k + 6), 6 * i);
  return { count, data, tMin: batch.tMin, tMax: batch.tMax };
}
