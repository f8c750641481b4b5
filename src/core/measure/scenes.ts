/**
 * The lab's procedural scenes that need no geometry library: a closed sphere
 * (every edge shared by two triangles, so holes can be counted), and the hard
 * cases of tests/extremes (slivers through one point, many identical
 * triangles, a scene scaled to 1e±150, a mesh far from the origin). Seeded.
 */
import type { TriangleMesh } from '../types';
import { mulberry32 } from '../random';
import { requireFinite, requireInteger } from '../errors';

/**
 * An icosphere: the icosahedron with each triangle cut into four `level`
 * times, vertices pushed onto the unit sphere and SHARED between triangles
 * (20 * 4^level triangles), so the mesh is closed.
 */
export function closedSphere(level = 4, radius = 1): TriangleMesh {
  requireInteger('level', level, 0, 8);
  requireFinite('radius', radius);
  const g = (1 + Math.sqrt(5)) / 2;
  const vertices: number[][] = [
    [-1, g, 0], [1, g, 0], [-1, -g, 0], [1, -g, 0], [0, -1, g], [0, 1, g],
    [0, -1, -g], [0, 1, -g], [g, 0, -1], [g, 0, 1], [-g, 0, -1], [-g, 0, 1],
  ].map(unit);
  let faces = [
    [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
    [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
  ];
  for (let l = 0; l < level; l++) {
    // One midpoint an edge, shared by the two faces of the edge.
    const midpoints = new Map<string, number>();
    const mid = (a: number, b: number): number => {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      let m = midpoints.get(key);
      if (m === undefined) {
        m = vertices.length;
        vertices.push(unit([0, 1, 2].map((k) => (vertices[a][k] + vertices[b][k]) / 2)));
        midpoints.set(key, m);
      }
      return m;
    };
    faces = faces.flatMap(([a, b, c]) => {
      const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      return [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]];
    });
  }
  const positions = new Float64Array(vertices.length * 3);
  vertices.forEach((v, i) => { positions[3 * i] = v[0] * radius; positions[3 * i + 1] = v[1] * radius; positions[3 * i + 2] = v[2] * radius; });
  return { positions, indices: Uint32Array.from(faces.flat()) };
}

function unit(v: number[]): number[] {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
}

/**
 * `count` long thin triangles that all pass through the origin, in random
 * directions (2 long, 0.004 wide): every node of a spatial split that holds
 * the origin holds them all (the kd-tree's worst case in tests/extremes).
 */
export function sliversThroughPoint(count = 500, seed = 3): TriangleMesh {
  requireInteger('count', count, 1, 1 << 20);
  const random = mulberry32(seed);
  const positions = new Float64Array(9 * count);
  for (let i = 0; i < count; i++) {
    const a = unit([random() * 2 - 1, random() * 2 - 1, random() * 2 - 1 + 1e-9]);
    // A direction across the sliver: any vector not parallel to a, made perpendicular.
    const helper = Math.abs(a[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    const dot = helper[0] * a[0] + helper[1] * a[1] + helper[2] * a[2];
    const b = unit([helper[0] - dot * a[0], helper[1] - dot * a[1], helper[2] - dot * a[2]]);
    const f = 9 * i;
    for (let k = 0; k < 3; k++) {
      positions[f + k] = -a[k];
      positions[f + 3 + k] = a[k];
      positions[f + 6 + k] = a[k] + 0.004 * b[k];
    }
  }
  return { positions, indices: Uint32Array.from({ length: 3 * count }, (_, i) => i) };
}

/** `count` copies of one triangle (shared vertices): no plane separates them, every build must stop anyway. */
export function identicalTriangles(count = 2000): TriangleMesh {
  requireInteger('count', count, 1, 1 << 22);
  const positions = new Float64Array([-0.5, -0.3, 0, 0.6, -0.2, 0.1, 0, 0.7, -0.1]);
  const indices = new Uint32Array(3 * count);
  for (let i = 0; i < count; i++) { indices[3 * i] = 0; indices[3 * i + 1] = 1; indices[3 * i + 2] = 2; }
  return { positions, indices };
}

/** The mesh scaled by `factor` (float64 positions, so 1e150 and 1e-150 are kept). */
export function scaledMesh(mesh: TriangleMesh, factor: number): TriangleMesh {
  requireFinite('factor', factor);
  const positions = new Float64Array(mesh.positions.length);
  for (let i = 0; i < positions.length; i++) positions[i] = mesh.positions[i] * factor;
  return { positions, indices: mesh.indices.slice() };
}

/** The mesh moved by `offset` on every axis (float64 positions: at 1e7 float32 would keep only whole units). */
export function offsetMesh(mesh: TriangleMesh, offset: number): TriangleMesh {
  requireFinite('offset', offset);
  const positions = new Float64Array(mesh.positions.length);
  for (let i = 0; i < positions.length; i++) positions[i] = mesh.positions[i] + offset;
  return { positions, indices: mesh.indices.slice() };
}
