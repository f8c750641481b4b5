import { describe, expect, it } from 'vitest';
import { buildGrid, cellOf, chooseResolution, gridBytes } from '../../../src/core/grid/build';
import { UniformGrid } from '../../../src/core/grid/grid';
import { randomSoup } from '../../../src/core/scenes/soup';
import { triangleBounds } from '../../../src/core/geometry/mesh';
import type { TriangleMesh } from '../../../src/core/types';

/** Two triangles spanning a 4 x 2 x 1 box, so the extent is known. */
function slab(): TriangleMesh {
  return {
    positions: new Float32Array([0, 0, 0, 4, 0, 0, 4, 2, 1, 0, 2, 1, 4, 2, 1, 0, 0, 0]),
    indices: new Uint32Array([0, 1, 2, 3, 4, 5]),
  };
}

describe('grid build', () => {
  it('chooses about lambda * N cells, per axis proportional to the extent', () => {
    const bounds = { min: [0, 0, 0] as [number, number, number], max: [4, 2, 1] as [number, number, number] };
    const res = chooseResolution(bounds, 1000, 4);
    const cells = res[0] * res[1] * res[2];
    expect(cells).toBeGreaterThan(4000 * 0.7);
    expect(cells).toBeLessThan(4000 * 1.4);
    // Cells close to cubes: n_x : n_y : n_z close to 4 : 2 : 1.
    expect(res[0] / res[2]).toBeCloseTo(4, 0);
    expect(res[1] / res[2]).toBeCloseTo(2, 0);
    // A flat scene gets one cell on its flat axis, and lambda * N over the rest.
    const flat = chooseResolution({ min: [0, 0, 0], max: [10, 10, 0] }, 100, 4);
    expect(flat[2]).toBe(1);
    expect(flat[0] * flat[1]).toBe(400);
  });

  it('stores each triangle in every cell its bounding box touches (cell offsets + one reference list)', () => {
    const mesh = randomSoup(300, 3, 0.3);
    const grid = buildGrid(mesh, { lambda: 2 });
    const [nx, ny, nz] = grid.resolution;
    expect(grid.cellStart.length).toBe(nx * ny * nz + 1);
    expect(grid.cellStart[nx * ny * nz]).toBe(grid.refs.length);
    expect(gridBytes(grid)).toBe(4 * (nx * ny * nz + 1) + 4 * grid.refs.length);
    const boxes = triangleBounds(mesh);
    for (let tri = 0; tri < 300; tri++) {
      const lo = cellOf(grid, [boxes[6 * tri], boxes[6 * tri + 1], boxes[6 * tri + 2]]);
      const hi = cellOf(grid, [boxes[6 * tri + 3], boxes[6 * tri + 4], boxes[6 * tri + 5]]);
      for (let k = lo[2]; k <= hi[2]; k++) for (let j = lo[1]; j <= hi[1]; j++) for (let i = lo[0]; i <= hi[0]; i++) {
        const c = i + nx * (j + ny * k);
        expect(Array.from(grid.refs.subarray(grid.cellStart[c], grid.cellStart[c + 1]))).toContain(tri);
      }
    }
    // And nowhere far away: at most one cell of slack (the few-ulp growth) on each side.
    let refs = 0;
    for (let tri = 0; tri < 300; tri++) {
      const lo = cellOf(grid, [boxes[6 * tri], boxes[6 * tri + 1], boxes[6 * tri + 2]]);
      const hi = cellOf(grid, [boxes[6 * tri + 3], boxes[6 * tri + 4], boxes[6 * tri + 5]]);
      refs += (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
    }
    expect(grid.refs.length).toBeGreaterThanOrEqual(refs);
    expect(grid.refs.length).toBeLessThan(refs * 1.05);
  });

  it('point lookup is the lecture\'s i = kx * (p.x - min.x), floored and clamped', () => {
    const grid = buildGrid(slab(), { nx: 4, ny: 2, nz: 1 });
    const { min } = grid.bounds;
    expect(grid.k[0]).toBeCloseTo(4 / (grid.bounds.max[0] - min[0]), 12);
    expect(cellOf(grid, [0.5, 0.5, 0.5])).toEqual([0, 0, 0]);
    expect(cellOf(grid, [3.9, 1.9, 0.9])).toEqual([3, 1, 0]);
    expect(cellOf(grid, [-10, 50, 0.5])).toEqual([0, 1, 0]);
    expect(cellOf(grid, [4, 2, 1])).toEqual([3, 1, 0]);
  });

  it('stats count cells, empty cells and references', () => {
    const g = new UniformGrid(randomSoup(200, 2), { lambda: 8 });
    const s = g.stats();
    expect(s.nodes).toBe(s.nx * s.ny * s.nz);
    expect(s.references).toBe(g.data.refs.length);
    expect(s.bytes).toBe(g.data.cellStart.byteLength + g.data.refs.byteLength);
    let empty = 0;
    for (let c = 0; c < s.nodes; c++) if (g.data.cellStart[c + 1] === g.data.cellStart[c]) empty++;
    expect(s.emptyCells).toBe(empty);
    expect(s.emptyCells).toBeGreaterThan(0);
  });

  it('builds degenerate scenes: empty, one point, identical triangles, a flat scene', () => {
    expect(buildGrid({ positions: new Float32Array(0), indices: new Uint32Array(0) }).refs.length).toBe(0);
    const point = { positions: new Float32Array([1, 1, 1, 1, 1, 1, 1, 1, 1]), indices: new Uint32Array([0, 1, 2]) };
    expect(buildGrid(point).refs.length).toBeGreaterThan(0);
    const same = (n: number) => ({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), indices: new Uint32Array(3 * n).map((_, i) => i % 3) });
    const g = buildGrid(same(300));
    expect(g.triangleCount).toBe(300);
    expect(g.resolution[2]).toBe(1);
    expect(g.resolution).toEqual([35, 35, 1]); // sqrt(4 * 300) = 34.6 cells an axis, rounded
    // A million identical triangles over the whole grid would need lambda * N^2 references: a quick RangeError.
    expect(() => buildGrid(same(1_000_000))).toThrow(/maxBytes/);
  });

  it('rejects bad options with a clear RangeError, and a grid over the memory budget before allocating it', () => {
    const mesh = randomSoup(100, 1);
    expect(() => buildGrid(mesh, { nx: 0, ny: 4, nz: 4 })).toThrow(RangeError);
    expect(() => buildGrid(mesh, { nx: 4, ny: 4.5, nz: 4 })).toThrow(/options\.ny/);
    expect(() => buildGrid(mesh, { nx: 4, ny: 4, nz: NaN })).toThrow(RangeError);
    expect(() => buildGrid(mesh, { lambda: 0 })).toThrow(/lambda/);
    expect(() => buildGrid(mesh, { lambda: NaN })).toThrow(/lambda/);
    expect(() => buildGrid(mesh, { nx: 4096, ny: 4096, nz: 4096 })).toThrow(/maxBytes/);
    // The references alone over the budget: huge triangles in a fine grid.
    const big = randomSoup(50, 1, 3);
    expect(() => buildGrid(big, { nx: 100, ny: 100, nz: 100, maxBytes: 8 * 1024 * 1024 })).toThrow(/references/);
    expect(() => buildGrid(mesh, { lambda: 1e6 })).toThrow(/maxBytes/);
  });
});
