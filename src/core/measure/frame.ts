/**
 * The lab's pictures, traced a tile (a band of rows) at a time so that frames
 * spread over workers: for each pixel of the tile, the configuration's first
 * hit, shaded; the work its ray cost (nodes visited, triangles tested, from
 * the counters: the heatmaps); and how its answer differs from the exact
 * reference (the error map). Plain typed arrays out, to post to the page.
 */
import type { Hit, RayAccelerator, TriangleMesh, Vec3 } from '../types';
import { batchRay, cameraRays, emptyRay, SHADOW_T_MIN, type Camera } from './rays';
import type { ExactReference } from './reference';

/** Error map classes, one a pixel. */
export const PIXEL_SAME = 0, PIXEL_MISSED = 1, PIXEL_EXTRA = 2, PIXEL_WRONG = 3, PIXEL_T = 4, PIXEL_SHADOW = 5;
/** A first hit whose t is off the exact one by more than this (relative) is marked PIXEL_T. */
export const PIXEL_T_TOLERANCE = 1e-9;

export interface TileRequest {
  camera: Camera;
  width: number;
  height: number;
  y0: number;
  y1: number;
  light: Vec3;
}

export interface Tile {
  y0: number;
  y1: number;
  width: number;
  /** RGBA, 4 bytes a pixel. */
  shade: Uint8ClampedArray;
  nodes: Uint32Array;
  triangles: Uint32Array;
  errors: Uint8Array;
}

const BACKGROUND = [28, 32, 40];

/** Traces rows y0 .. y1 - 1 with `acc`, compared pixel by pixel with `reference`. */
export function traceTile(acc: RayAccelerator, reference: ExactReference, mesh: TriangleMesh, req: TileRequest): Tile {
  const batch = cameraRays(req.camera, req.width, req.height, req.y0, req.y1);
  const n = batch.count;
  const shade = new Uint8ClampedArray(4 * n), nodes = new Uint32Array(n), triangles = new Uint32Array(n), errors = new Uint8Array(n);
  const ray = emptyRay(), shadowRay = emptyRay();
  const hit: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
  const p = mesh.positions, ix = mesh.indices;
  for (let i = 0; i < n; i++) {
    batchRay(batch, i, ray);
    const before = acc.counters();
    const found = acc.intersect(ray, hit) !== null;
    const after = acc.counters();
    nodes[i] = after.nodesVisited - before.nodesVisited;
    triangles[i] = after.trianglesTested - before.trianglesTested;
    const exact = reference.nearest(ray);
    let error = PIXEL_SAME;
    if (exact && !found) error = PIXEL_MISSED;
    else if (!exact && found) error = PIXEL_EXTRA;
    else if (exact && found) {
      if (hit.triangle !== exact.triangle && !(exact.ties?.includes(hit.triangle) ?? false)) error = PIXEL_WRONG;
      else if (Math.abs(hit.t - exact.t) > Math.abs(exact.t) * PIXEL_T_TOLERANCE) error = PIXEL_T;
    }
    let r = BACKGROUND[0], g = BACKGROUND[1], b = BACKGROUND[2];
    if (found) {
      // Lambert with the face normal (two-sided), a shadow ray to the light, and a little ambient.
      const a = 3 * ix[3 * hit.triangle], bb = 3 * ix[3 * hit.triangle + 1], c = 3 * ix[3 * hit.triangle + 2];
      const e1x = p[bb] - p[a], e1y = p[bb + 1] - p[a + 1], e1z = p[bb + 2] - p[a + 2];
      const e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
      const nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
      // Scalars, not four small arrays a pixel: garbage wakes V8's collector threads, which take a core from the other workers.
      const px = ray.origin[0] + hit.t * ray.direction[0], py = ray.origin[1] + hit.t * ray.direction[1], pz = ray.origin[2] + hit.t * ray.direction[2];
      const lx = req.light[0] - px, ly = req.light[1] - py, lz = req.light[2] - pz;
      const nl = Math.hypot(nx, ny, nz) * Math.hypot(lx, ly, lz);
      const lambert = nl > 0 ? Math.abs(nx * lx + ny * ly + nz * lz) / nl : 0;
      shadowRay.origin[0] = px; shadowRay.origin[1] = py; shadowRay.origin[2] = pz;
      shadowRay.direction[0] = lx; shadowRay.direction[1] = ly; shadowRay.direction[2] = lz;
      shadowRay.tMin = SHADOW_T_MIN; shadowRay.tMax = 1 - SHADOW_T_MIN;
      let lit = lambert;
      if (lit > 0 && Number.isFinite(lx + ly + lz) && (lx !== 0 || ly !== 0 || lz !== 0)) {
        const blocked = acc.occluded(shadowRay);
        if (blocked) lit = 0;
        if (error === PIXEL_SAME && exact && blocked !== reference.occluded(shadowRay)) error = PIXEL_SHADOW;
      }
      // The view direction's cosine keeps unlit faces readable.
      const dl = Math.hypot(ray.direction[0], ray.direction[1], ray.direction[2]) * Math.hypot(nx, ny, nz);
      const facing = dl > 0 ? Math.abs(nx * ray.direction[0] + ny * ray.direction[1] + nz * ray.direction[2]) / dl : 0;
      const k = 0.18 + 0.22 * facing + 0.6 * lit;
      r = 210 * k; g = 200 * k; b = 185 * k;
    }
    shade[4 * i] = r; shade[4 * i + 1] = g; shade[4 * i + 2] = b; shade[4 * i + 3] = 255;
    errors[i] = error;
  }
  return { y0: req.y0, y1: req.y1, width: req.width, shade, nodes, triangles, errors };
}

/**
 * The first hits of a band of rows, nothing else: the triangle a pixel sees
 * (-1 where its ray misses) and the t of the hit (Infinity on a miss), written
 * into `triangle` and `t` from index `offset` on. This is the work the
 * "20 fps" widget times: tracing only, shading is timed apart (shadeHits).
 * The rays are the camera's (cameraRays), made row by row, so a pixel's ray
 * does not depend on how the image is cut into tiles. Returns the hits.
 */
export function traceHits(acc: Pick<RayAccelerator, 'intersect'>, camera: Camera, width: number, height: number, y0: number, y1: number,
  triangle: Int32Array, t: Float64Array, offset = 0): number {
  const batch = cameraRays(camera, width, height, y0, y1);
  const ray = emptyRay();
  const hit: Hit = { t: 0, triangle: 0, u: 0, v: 0 };
  let hits = 0;
  for (let i = 0; i < batch.count; i++) {
    batchRay(batch, i, ray);
    if (acc.intersect(ray, hit)) {
      triangle[offset + i] = hit.triangle; t[offset + i] = hit.t;
      hits++;
    } else {
      triangle[offset + i] = -1; t[offset + i] = Infinity;
    }
  }
  return hits;
}

/**
 * Grey by the face normal of the triangle each pixel sees, against a fixed
 * light direction (two-sided), into RGBA; the background where it sees none.
 */
export function shadeHits(mesh: TriangleMesh, triangle: Int32Array, rgba: Uint8ClampedArray): void {
  const p = mesh.positions, ix = mesh.indices;
  for (let i = 0; i < triangle.length; i++) {
    const k = 4 * i, tri = triangle[i];
    if (tri < 0) { rgba[k] = 16; rgba[k + 1] = 20; rgba[k + 2] = 29; rgba[k + 3] = 255; continue; }
    const a = 3 * ix[3 * tri], b = 3 * ix[3 * tri + 1], c = 3 * ix[3 * tri + 2];
    const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
    const vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const light = Math.abs((nx * 0.4 + ny * 0.8 + nz * 0.45) / (Math.hypot(nx, ny, nz) || 1));
    const v = 40 + 200 * light;
    rgba[k] = v * 0.75; rgba[k + 1] = v * 0.85; rgba[k + 2] = v; rgba[k + 3] = 255;
  }
}
