/**
 * Closed meshes and the rays that must hit them.
 *
 * A mesh is closed when, with vertices at the same position taken as one,
 * every edge belongs to exactly two triangles: it bounds a solid, and a ray
 * from outside that reaches the surface cannot get in without hitting it.
 * The lab aims rays from outside at the mesh's shared edges and vertices,
 * where a test that is not watertight can let a ray slip between two
 * triangles: such a ray, seen by the exact reference to hit the surface and
 * by a configuration to pass through it, is a hole.
 */
import type { AABB, TriangleMesh } from '../types';
import { mulberry32 } from '../random';
import { meshBounds } from '../geometry/mesh';
import type { RayBatch } from './rays';
import { boxExtent, randomDirection } from './rays';

/** Each vertex's representative: the first vertex at the same position (exact equality of x, y, z). */
export function weldByPosition(positions: ArrayLike<number>): Uint32Array {
  const n = positions.length / 3;
  const ids = new Uint32Array(n);
  const seen = new Map<string, number>();
  for (let v = 0; v < n; v++) {
    // -0 and 0 are the same point: adding 0 turns -0 into 0.
    const key = `${positions[3 * v] + 0},${positions[3 * v + 1] + 0},${positions[3 * v + 2] + 0}`;
    const first = seen.get(key);
    if (first === undefined) { seen.set(key, v); ids[v] = v; } else ids[v] = first;
  }
  return ids;
}

export interface EdgeInfo {
  /** Every edge of a non-degenerate triangle is shared by exactly two triangles. */
  closed: boolean;
  /** Undirected edges (welded vertex pairs), two numbers each, and how many triangles use each. */
  edges: Uint32Array;
  uses: Uint32Array;
  /** The first two triangles of each edge (-1: none). */
  faces: Int32Array;
  /** Edges used by one triangle (border) and by more than two (non-manifold). */
  border: number;
  nonManifold: number;
}

export function edgeInfo(mesh: TriangleMesh): EdgeInfo {
  const ids = weldByPosition(mesh.positions);
  const ix = mesh.indices;
  const count = new Map<number, number>();
  const firstFaces = new Map<number, [number, number]>();
  const n = ix.length / 3;
  const vertices = mesh.positions.length / 3;
  for (let t = 0; t < n; t++) {
    const a = ids[ix[3 * t]], b = ids[ix[3 * t + 1]], c = ids[ix[3 * t + 2]];
    if (a === b || b === c || a === c) continue; // a degenerate triangle bounds nothing
    for (const [p, q] of [[a, b], [b, c], [c, a]]) {
      const key = Math.min(p, q) * vertices + Math.max(p, q);
      count.set(key, (count.get(key) ?? 0) + 1);
      const f = firstFaces.get(key);
      if (f === undefined) firstFaces.set(key, [t, -1]);
      else if (f[1] < 0) f[1] = t;
    }
  }
  const edges = new Uint32Array(2 * count.size), uses = new Uint32Array(count.size), faces = new Int32Array(2 * count.size);
  let i = 0, border = 0, nonManifold = 0;
  for (const [key, k] of count) {
    edges[2 * i] = Math.floor(key / vertices);
    edges[2 * i + 1] = key % vertices;
    const f = firstFaces.get(key)!;
    faces[2 * i] = f[0]; faces[2 * i + 1] = f[1];
    uses[i++] = k;
    if (k === 1) border++;
    else if (k > 2) nonManifold++;
  }
  return { closed: count.size > 0 && border === 0 && nonManifold === 0, edges, uses, faces, border, nonManifold };
}

function faceNormal(mesh: TriangleMesh, tri: number): [number, number, number] {
  const p = mesh.positions, ix = mesh.indices;
  const a = 3 * ix[3 * tri], b = 3 * ix[3 * tri + 1], c = 3 * ix[3 * tri + 2];
  const e1 = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]], e2 = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
  const n: [number, number, number] = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
  const l = Math.hypot(n[0], n[1], n[2]);
  return l > 0 && Number.isFinite(l) ? [n[0] / l, n[1] / l, n[2] / l] : [0, 0, 0];
}

/** The largest angle between an edge ray and the mean normal of the edge's two faces: the ray crosses both faces, never grazes. */
export const EDGE_RAY_CONE_DEGREES = 30;

/**
 * `count` rays aimed at points of shared edges (every fourth exactly at a
 * vertex of the edge), each arriving within EDGE_RAY_CONE_DEGREES of the mean
 * normal of the edge's two faces (from either side), so that it crosses the
 * surface there instead of grazing it. Each starts outside the mesh's box,
 * with the aimed point at t = 1. Seeded.
 */
export function edgeRays(mesh: TriangleMesh, info: EdgeInfo, count: number, seed = 5, bounds: AABB = meshBounds(mesh)): RayBatch {
  const random = mulberry32(seed);
  const p = mesh.positions;
  const edgesCount = info.edges.length / 2;
  const reach = 2 * boxExtent(bounds) * Math.sqrt(3);
  const cosCone = Math.cos((EDGE_RAY_CONE_DEGREES * Math.PI) / 180);
  const data = new Float64Array(6 * (edgesCount > 0 ? count : 0));
  let n = 0;
  for (let attempt = 0; n < count && edgesCount > 0 && attempt < 4 * count; attempt++) {
    const e = Math.floor(random() * edgesCount);
    const f0 = info.faces[2 * e], f1 = info.faces[2 * e + 1];
    if (f0 < 0 || f1 < 0) continue;
    const n0 = faceNormal(mesh, f0), n1 = faceNormal(mesh, f1);
    // The two faces may be wound either way: turn the second to agree with the first.
    const agree = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] >= 0 ? 1 : -1;
    const axis = [n0[0] + agree * n1[0], n0[1] + agree * n1[1], n0[2] + agree * n1[2]];
    const al = Math.hypot(axis[0], axis[1], axis[2]);
    if (!(al > 1e-6)) continue; // a fold: the faces are back to back
    // A direction in the cone around the axis (rejection), from a random side.
    let away = randomDirection(random);
    let cos = (away[0] * axis[0] + away[1] * axis[1] + away[2] * axis[2]) / al;
    for (let tries = 0; Math.abs(cos) < cosCone && tries < 64; tries++) {
      away = randomDirection(random);
      cos = (away[0] * axis[0] + away[1] * axis[1] + away[2] * axis[2]) / al;
    }
    if (Math.abs(cos) < cosCone) continue;
    const a = 3 * info.edges[2 * e], b = 3 * info.edges[2 * e + 1];
    const s = n % 4 === 3 ? 0 : random();
    const k = 6 * n++;
    for (let ax = 0; ax < 3; ax++) {
      const target = s === 0 ? p[a + ax] : p[a + ax] + s * (p[b + ax] - p[a + ax]);
      const offset = away[ax] * reach;
      // Farther from the point than the box's diagonal: the origin is outside the box, so outside the solid.
      data[k + ax] = target + offset;
      data[k + 3 + ax] = -offset;
    }
  }
  return { count: n, data: data.subarray(0, 6 * n), tMin: 0, tMax: Infinity };
}
