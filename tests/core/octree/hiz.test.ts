import { describe, expect, it } from 'vitest';
import { Matrix4, PerspectiveCamera } from 'three';
import { eyePosition, hierarchicalZ, HIZ_STEPS, hizSource, type HiZEvent } from '../../../src/core/octree/hiz';
import { buildOctree } from '../../../src/core/octree/build';
import { mergeMeshes, randomSoup, transformMesh } from '../../../src/core/scenes/soup';
import { record } from '../../../src/core/trace';
import type { TriangleMesh, Vec3 } from '../../../src/core/types';
import { fileStepMarkerCounts as stepMarkerCounts } from '../../helpers/steps';

function viewProjection(eye: Vec3, target: Vec3): number[] {
  const camera = new PerspectiveCamera(50, 1, 0.1, 50);
  camera.position.set(...eye);
  camera.lookAt(...target);
  camera.updateMatrixWorld();
  return new Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).elements.slice();
}

/** Ground truth, independent of the octree: a plain z-buffer of every triangle; the triangles owning a pixel are visible. */
function visibleTriangles(mesh: TriangleMesh, m: number[], w: number, h: number): Set<number> {
  const depth = new Float64Array(w * h).fill(Infinity), owner = new Int32Array(w * h).fill(-1);
  const n = mesh.indices.length / 3;
  for (let tri = 0; tri < n; tri++) {
    const s: number[] = [];
    let behind = false;
    for (let v = 0; v < 3; v++) {
      const i = mesh.indices[3 * tri + v] * 3, [x, y, z] = [mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]];
      const cw = m[3] * x + m[7] * y + m[11] * z + m[15];
      if (cw <= 0) behind = true;
      s.push(((m[0] * x + m[4] * y + m[8] * z + m[12]) / cw + 1) / 2 * w, ((m[1] * x + m[5] * y + m[9] * z + m[13]) / cw + 1) / 2 * h, (m[2] * x + m[6] * y + m[10] * z + m[14]) / cw);
    }
    if (behind) continue;
    const area = (s[3] - s[0]) * (s[7] - s[1]) - (s[4] - s[1]) * (s[6] - s[0]);
    if (area === 0) continue;
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
      const px = x + 0.5, py = y + 0.5;
      const w0 = ((s[3] - px) * (s[7] - py) - (s[4] - py) * (s[6] - px)) / area;
      const w1 = ((s[6] - px) * (s[1] - py) - (s[7] - py) * (s[0] - px)) / area;
      const w2 = 1 - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const z = w0 * s[2] + w1 * s[5] + w2 * s[8];
      if (z >= -1 && z <= 1 && z < depth[x + w * y]) { depth[x + w * y] = z; owner[x + w * y] = tri; }
    }
  }
  return new Set(Array.from(owner).filter((t) => t >= 0));
}

/** Triangles that are never drawn: held only by culled leaves. */
function culledTriangles(mesh: TriangleMesh, events: HiZEvent[]): Set<number> {
  const drawn = new Set(events.filter((e) => e.step === 'draw-triangle').map((e) => (e as { triangle: number }).triangle));
  const all = new Set<number>();
  for (let t = 0; t < mesh.indices.length / 3; t++) if (!drawn.has(t)) all.add(t);
  return all;
}

/** A wall in front of a cloud of small triangles: the case the hierarchical Z-buffer is for. */
function wallScene(): TriangleMesh {
  const wall: TriangleMesh = { positions: new Float32Array([-3, -3, 1.5, 3, -3, 1.5, 3, 3, 1.5, -3, 3, 1.5]), indices: new Uint32Array([0, 1, 2, 0, 2, 3]) };
  return mergeMeshes([randomSoup(600, 5, 0.1), wall, transformMesh(randomSoup(200, 6, 0.2), 0.5, [2.2, 0, 2])]);
}

describe('hierarchical Z-buffer', () => {
  it('recovers the eye from a perspective view-projection matrix', () => {
    const eye = eyePosition(viewProjection([1, 2, 7], [0, 0, 0]))!;
    expect(eye[0]).toBeCloseTo(1, 6);
    expect(eye[1]).toBeCloseTo(2, 6);
    expect(eye[2]).toBeCloseTo(7, 6);
  });

  it('culls the octree behind a wall, and with farthest z never a visible triangle', () => {
    const mesh = wallScene();
    const tree = buildOctree(mesh, { leafSize: 4 });
    const m = viewProjection([0, 0, 6], [0, 0, 0]);
    const { result, events } = record<HiZEvent, ReturnType<typeof hierarchicalZ>>((trace) => hierarchicalZ(tree, mesh, m, { width: 128, height: 128, tileSize: 16 }, trace));
    expect(result.hizCulledSubtrees).toBeGreaterThan(0);
    expect(result.culledPrimitives).toBeGreaterThan(100);
    const visible = visibleTriangles(mesh, m, 128, 128);
    for (const t of culledTriangles(mesh, events)) expect(visible.has(t), `triangle ${t}`).toBe(false);
    // Tiles are written with non-increasing z, and culled nodes lie behind the tiles.
    for (const e of events) {
      if (e.step === 'tile-write') expect(e.z).toBeLessThanOrEqual(e.previous);
      if (e.step === 'node-culled' && e.reason === 'hiz') expect(e.nearZ).toBeGreaterThan(e.tileZ);
    }
  });

  it('the slide\'s average z culls visible geometry that the farthest z keeps', () => {
    // A floor seen at a grazing angle: its depth varies strongly across each tile; small triangles stand just above it.
    // (All of it in front of the eye: a triangle reaching behind the eye is not drawn into the tiles.)
    const floor: TriangleMesh = { positions: new Float32Array([-20, 0, -40, 20, 0, -40, 20, 0, 4, -20, 0, 4]), indices: new Uint32Array([0, 1, 2, 0, 2, 3]) };
    const bumps = transformMesh(randomSoup(3000, 8, 0.04), 1, [0, 0, 0]);
    for (let i = 1; i < bumps.positions.length; i += 3) bumps.positions[i] = Math.abs(bumps.positions[i]) * 0.04;
    const scaled = transformMesh(bumps, 6, [0, 0, -4]);
    const mesh = mergeMeshes([floor, scaled]);
    const tree = buildOctree(mesh, { leafSize: 4 });
    const m = viewProjection([0, 1.2, 6], [0, 0, -2]);
    const visible = visibleTriangles(mesh, m, 128, 128);
    const wrong = (mode: 'farthest' | 'average') => {
      const { events } = record<HiZEvent, unknown>((trace) => hierarchicalZ(tree, mesh, m, { width: 128, height: 128, mode }, trace));
      return [...culledTriangles(mesh, events)].filter((t) => visible.has(t)).length;
    };
    expect(wrong('farthest')).toBe(0);
    expect(wrong('average')).toBeGreaterThan(0);
  });

  it('draws front to back: the root\'s first child drawn is the one on the eye\'s side', () => {
    const mesh = randomSoup(500, 2, 0.1);
    const tree = buildOctree(mesh, { leafSize: 4 });
    const { result } = record<HiZEvent, ReturnType<typeof hierarchicalZ>>((trace) => hierarchicalZ(tree, mesh, viewProjection([4, -5, 6], [0, 0, 0]), { width: 64, height: 64 }, trace));
    // Eye at x > 0, y < 0, z > 0 of the centre: child 4 + 0 + 1 = 5.
    expect(result.visibleOrder[1]).toBe(1 + 5);
  });

  it('every step name appears exactly once as a // @step marker', () => {
    const counts = stepMarkerCounts(hizSource);
    for (const name of HIZ_STEPS) expect(counts.get(name), name).toBe(1);
    expect([...counts.keys()].sort()).toEqual([...HIZ_STEPS].sort());
  });

  it('rejects a bad matrix or options', () => {
    const mesh = randomSoup(10);
    const tree = buildOctree(mesh);
    expect(() => hierarchicalZ(tree, mesh, [1, 2, 3], { width: 8, height: 8 })).toThrow(/viewProjection/);
    expect(() => hierarchicalZ(tree, mesh, new Array(16).fill(NaN), { width: 8, height: 8 })).toThrow(/viewProjection/);
    expect(() => hierarchicalZ(tree, mesh, viewProjection([0, 0, 5], [0, 0, 0]), { width: 0, height: 8 })).toThrow(/width/);
    expect(() => hierarchicalZ(tree, mesh, viewProjection([0, 0, 5], [0, 0, 0]), { width: 8, height: 8, mode: 'median' as 'average' })).toThrow(/mode/);
  });
});
