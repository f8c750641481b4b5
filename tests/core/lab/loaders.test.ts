/**
 * The lab's mesh loading (three.js's OBJ, STL and PLY loaders, then the lab's
 * checks) on the committed fixtures: good files give the solid they hold,
 * broken ones a MeshLoadError naming the file and the line or element.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { loadMesh, weld, MeshLoadError } from '../../../src/views/lab/loaders';
import { edgeInfo } from '../../../src/core/measure/closed';
import { meshBounds } from '../../../src/core/geometry/mesh';

const fixture = (name: string): ArrayBuffer => {
  const b = readFileSync(`tests/fixtures/meshes/${name}`);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
};
const load = (name: string, limits?: Parameters<typeof loadMesh>[2]) => loadMesh(name, fixture(name), limits);

describe('loading good files', () => {
  for (const [file, triangles, vertices] of [
    ['cube.obj', 12, 8], ['cube-ascii.ply', 12, 8], ['cube-binary.ply', 12, 8], ['tetra-ascii.stl', 4, 4], ['tetra-binary.stl', 4, 4],
  ] as const) {
    it(`${file}: ${triangles} triangles on ${vertices} welded vertices, a closed solid in its box`, () => {
      const loaded = load(file);
      expect(loaded.triangles).toBe(triangles);
      expect(loaded.vertices).toBe(vertices);
      expect(loaded.mesh.indices.length).toBe(3 * triangles);
      expect(edgeInfo(loaded.mesh).closed).toBe(true);
      expect(meshBounds(loaded.mesh)).toEqual({ min: [0, 0, 0], max: [1, 1, 1] });
      expect(loaded.notes).toEqual([]);
    });
  }

  it('a line three\'s OBJLoader does not know is skipped with a note, in its words', () => {
    const source = readFileSync('tests/fixtures/meshes/cube.obj', 'utf8').replace('o cube', 'o cube\nbevel off');
    const loaded = loadMesh('odd.obj', new TextEncoder().encode(source).buffer as ArrayBuffer);
    expect(loaded.triangles).toBe(12);
    expect(loaded.notes[0].en).toMatch(/1 line\(s\) skipped by three's OBJLoader, the first: Unexpected line: "bevel off"/);
  });

  it('a binary STL of a million triangles loads (and welds its corners)', () => {
    // A grid of 500 x 1000 squares, two triangles each, written as a binary STL in memory.
    const nx = 500, ny = 1000, n = 2 * nx * ny;
    const buf = new ArrayBuffer(84 + 50 * n);
    const view = new DataView(buf);
    view.setUint32(80, n, true);
    let o = 84;
    const put = (x: number, y: number) => { view.setFloat32(o, x, true); view.setFloat32(o + 4, y, true); view.setFloat32(o + 8, 0, true); o += 12; };
    for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) {
      for (const tri of [[[i, j], [i + 1, j], [i + 1, j + 1]], [[i, j], [i + 1, j + 1], [i, j + 1]]]) {
        o += 12; // the normal
        for (const [x, y] of tri) put(x, y);
        o += 2;
      }
    }
    const loaded = loadMesh('grid.stl', buf);
    expect(loaded.triangles).toBe(1_000_000);
    expect(loaded.vertices).toBe((nx + 1) * (ny + 1));
  }, 60_000);
});

describe('loading broken files: the message names the file and what is wrong', () => {
  const cases: [string, RegExp][] = [
    ['empty.obj', /^empty\.obj: the file is empty \(0 bytes\)$/],
    ['nan.obj', /^nan\.obj: line 8: vertex 6 "v 1 nan 1" needs three finite numbers x y z$/],
    ['bad-index.obj', /^bad-index\.obj: line 16: the face "f 4 1 5 12" refers to vertex 12, but 8 vertices are defined before it/],
    ['no-faces.obj', /^no-faces\.obj: no faces: the file has 8 vertices \(v lines\) but no faces/],
    ['nan-ascii.stl', /^nan-ascii\.stl: line 19: facet 3 has a vertex whose coordinate is not a number \("vertex 0 NaN 0"\)$/],
    ['truncated.stl', /^truncated\.stl: the binary STL header announces 4 triangles \(284 bytes\), but the file has 184 bytes: it is cut short after triangle 2$/],
    ['short.stl', /^short\.stl: a binary STL starts with an 84-byte header .* only 50 bytes$/],
    ['nan-ascii.ply', /^nan-ascii\.ply: line 17: element vertex 6 \(counting from 0\) has a coordinate that is not a number/],
    ['no-faces.ply', /^no-faces\.ply: no faces: the file has 8 vertices but no element face/],
    ['bad-header.ply', /^bad-header\.ply: the PLY header never ends: no "end_header" line/],
    ['truncated-binary.ply', /^truncated-binary\.ply: the file ends inside element vertex: the header announces 8 vertices, the file holds 5/],
  ];
  for (const [file, message] of cases) {
    it(file, () => {
      let error: unknown;
      try { load(file); } catch (e) { error = e; }
      expect(error).toBeInstanceOf(MeshLoadError);
      expect((error as MeshLoadError).file).toBe(file);
      expect((error as Error).message).toMatch(message);
      // The Russian page says the same: the file's name, Russian words, the same numbers in the same order.
      const ru = (error as MeshLoadError).ru;
      expect(ru.startsWith(`${file}: `)).toBe(true);
      expect(ru).toMatch(/[а-яё]{3}/);
      expect(ru.match(/\d+/g)).toEqual((error as Error).message.match(/\d+/g));
    });
  }

  it('over the budget: the count and the budget are said', () => {
    expect(() => load('cube.obj', { maxTriangles: 10, maxFileBytes: 1 << 20 })).toThrow(/^cube\.obj: 12 triangles, over the lab's budget of 10 triangles/);
    expect(() => load('cube.obj', { maxTriangles: 10, maxFileBytes: 100 })).toThrow(/^cube\.obj: the file has 145 bytes, over the lab's budget of 100 bytes/);
  });

  it('a format the lab does not read is named', () => {
    expect(() => loadMesh('scene.fbx', new ArrayBuffer(8))).toThrow(/^scene\.fbx: the lab reads \.obj, \.stl and \.ply files; this one ends in \.fbx$/);
  });
});

describe('weld', () => {
  it('merges exactly equal positions (and -0 with 0), keeps distinct ones', () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, -0, 0, 0, 1, 0, 0, 1, 1e-7, 0]);
    const mesh = weld(positions, new Uint32Array([0, 1, 4, 2, 3, 4]));
    expect(mesh.positions.length / 3).toBe(3);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 1, 2]);
  });
});
