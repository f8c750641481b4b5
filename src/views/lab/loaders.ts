/**
 * The user's own mesh: OBJ, STL and PLY parsed with three.js's own loaders
 * (three/examples/jsm/loaders), turned into a TriangleMesh (vertices at the
 * same position welded into one, so a closed mesh is seen to be closed), and
 * checked. Whatever is wrong comes back as a MeshLoadError that names the
 * file and, where it can be known, the line or the element: an empty file, a
 * file with no triangles, a coordinate that is not a number, a face that
 * points past the vertices, a binary file cut short, a mesh over the budget.
 *
 * No DOM: it runs in the loading worker (src/views/lab/worker.ts) and in Node
 * (tests/core/lab). The loaders' own warnings (three's OBJLoader says
 * "Unexpected line") are kept as notes.
 */
import type { BufferGeometry, Group, Mesh } from 'three';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import type { TriangleMesh } from '../../core/types';

export type MeshFormat = 'obj' | 'stl' | 'ply';

export interface LoadLimits {
  /** The most triangles the lab takes (default 2,000,000: a 1M-triangle file loads). */
  maxTriangles: number;
  /** The largest file, in bytes (default 512 MiB). */
  maxFileBytes: number;
}

export const DEFAULT_LOAD_LIMITS: LoadLimits = { maxTriangles: 2_000_000, maxFileBytes: 512 * 1024 * 1024 };

export interface LoadedMesh {
  name: string;
  format: MeshFormat;
  mesh: TriangleMesh;
  triangles: number;
  /** Vertices before welding, and after. */
  verticesRead: number;
  vertices: number;
  /** What the loader warned about, and what the lab did (e.g. skipped lines). */
  notes: Words[];
}

/** What is wrong, in both of the interface's languages (the loader runs in a worker, which does not know the page's). */
export interface Words { en: string; ru: string }

/**
 * A file the lab cannot use; `message` names the file and says what is wrong,
 * for a student to read, and `ru` says the same in Russian.
 */
export class MeshLoadError extends Error {
  readonly ru: string;
  constructor(readonly file: string, detail: Words) {
    super(`${file}: ${detail.en}`);
    this.name = 'MeshLoadError';
    this.ru = `${file}: ${detail.ru}`;
  }
}

const count = (n: number) => n.toLocaleString('en-US');
const countRu = (n: number) => n.toLocaleString('ru-RU');

export type LoadProgress = (fraction: number, phase: 'parse' | 'weld' | 'check') => void;

/** The format from the file name's extension, or an error that lists the ones the lab reads. */
export function formatOf(name: string): MeshFormat {
  const ext = /\.([^.]+)$/.exec(name)?.[1]?.toLowerCase();
  if (ext === 'obj' || ext === 'stl' || ext === 'ply') return ext;
  throw new MeshLoadError(name, {
    en: `the lab reads .obj, .stl and .ply files; this one ends in ${ext ? `.${ext}` : 'no extension'}`,
    ru: `лаборатория читает файлы .obj, .stl и .ply; у этого ${ext ? `расширение .${ext}` : 'нет расширения'}`,
  });
}

export function loadMesh(name: string, data: ArrayBuffer, limits: LoadLimits = DEFAULT_LOAD_LIMITS, onProgress?: LoadProgress): LoadedMesh {
  const format = formatOf(name);
  if (data.byteLength === 0) throw new MeshLoadError(name, { en: 'the file is empty (0 bytes)', ru: 'файл пуст (0 байт)' });
  if (data.byteLength > limits.maxFileBytes) {
    throw new MeshLoadError(name, {
      en: `the file has ${count(data.byteLength)} bytes, over the lab's budget of ${count(limits.maxFileBytes)} bytes`,
      ru: `в файле ${countRu(data.byteLength)} байт, больше бюджета лаборатории (${countRu(limits.maxFileBytes)} байт)`,
    });
  }
  const notes: Words[] = [];
  onProgress?.(0, 'parse');
  const geometries = parse(name, format, data, notes);
  onProgress?.(0.6, 'weld');
  const soup = collect(geometries);
  const triangles = soup.triangles;
  if (triangles === 0) {
    throw new MeshLoadError(name, format === 'obj' ? noObjFaces(soup.vertices)
      : format === 'ply' ? noPlyFaces(soup.vertices)
        : { en: 'no facets: the file holds no triangles', ru: 'нет граней (facet): в файле нет треугольников' });
  }
  if (triangles > limits.maxTriangles) {
    throw new MeshLoadError(name, {
      en: `${count(triangles)} triangles, over the lab's budget of ${count(limits.maxTriangles)} triangles: simplify the mesh (e.g. decimate it) first`,
      ru: `треугольников ${countRu(triangles)}, больше бюджета лаборатории (${countRu(limits.maxTriangles)}): сначала упростите модель (например, прореживанием)`,
    });
  }
  // A coordinate that is not a finite number: find where it came from before welding hides it.
  const bad = firstNonFinite(soup.positions, soup.indices);
  if (bad >= 0) throw new MeshLoadError(name, locateNonFinite(format, data, soup, bad));
  const mesh = weld(soup.positions, soup.indices);
  onProgress?.(0.9, 'check');
  onProgress?.(1, 'check');
  return { name, format, mesh, triangles, verticesRead: soup.vertices, vertices: mesh.positions.length / 3, notes };
}

function text(data: ArrayBuffer): string {
  return new TextDecoder().decode(data);
}

function parse(name: string, format: MeshFormat, data: ArrayBuffer, notes: Words[]): BufferGeometry[] {
  switch (format) {
    case 'obj': {
      const source = text(data);
      const unexpected: string[] = [];
      // OBJLoader reports a line it cannot read with console.warn and goes on: keep its words as a note.
      const warn = console.warn;
      console.warn = (...args: unknown[]) => { unexpected.push(args.map(String).join(' ')); };
      let group: Group;
      try {
        group = new OBJLoader().parse(source);
      } catch (error) {
        throw new MeshLoadError(name, { en: `three's OBJLoader could not read it (${(error as Error).message})`, ru: `OBJLoader из three.js не смог его прочесть (${(error as Error).message})` });
      } finally {
        console.warn = warn;
      }
      const scan = scanObj(source);
      if (scan.faults.length > 0) throw new MeshLoadError(name, scan.faults[0]);
      if (scan.faces === 0) throw new MeshLoadError(name, noObjFaces(scan.vertices));
      if (unexpected.length > 0) {
        const first = unexpected[0].replace(/^THREE\.OBJLoader: /, '');
        notes.push({ en: `${unexpected.length} line(s) skipped by three's OBJLoader, the first: ${first}`, ru: `OBJLoader из three.js пропустил строк: ${unexpected.length}, первая: ${first}` });
      }
      const out: BufferGeometry[] = [];
      group.traverse((o) => { if ((o as Mesh).isMesh) out.push((o as Mesh).geometry); });
      return out;
    }
    case 'stl': {
      checkStl(name, data);
      if (!isBinaryStl(data)) {
        const faults = scanStlAscii(text(data));
        if (faults.length > 0) throw new MeshLoadError(name, faults[0]);
      }
      try {
        return [new STLLoader().parse(data)];
      } catch (error) {
        throw new MeshLoadError(name, { en: `three's STLLoader could not read it (${(error as Error).message})`, ru: `STLLoader из three.js не смог его прочесть (${(error as Error).message})` });
      }
    }
    case 'ply': {
      const header = plyHeader(name, data);
      let geometry: BufferGeometry;
      try {
        geometry = new PLYLoader().parse(data);
      } catch (error) {
        // A binary body shorter than the header says: the DataView read past the end.
        const short = plyShortfall(header, data);
        throw new MeshLoadError(name, { en: `${short.en} (three's PLYLoader: ${(error as Error).message})`, ru: `${short.ru} (PLYLoader из three.js: ${(error as Error).message})` });
      }
      const read = geometry.getAttribute('position')?.count ?? 0;
      if (read < header.vertices) {
        throw new MeshLoadError(name, {
          en: `the header announces element vertex ${count(header.vertices)}, but the file holds only ${count(read)} vertices: it is cut short`,
          ru: `заголовок объявляет element vertex ${countRu(header.vertices)}, а в файле только ${countRu(read)} вершин: он обрезан`,
        });
      }
      if (header.faces === 0 || !geometry.getIndex()) {
        throw new MeshLoadError(name, noPlyFaces(read));
      }
      return [geometry];
    }
  }
}

/** Every mesh's triangles in one soup: positions (float32, as the loaders give them) and indices. */
function collect(geometries: BufferGeometry[]): { positions: Float32Array; indices: Uint32Array; triangles: number; vertices: number; sources: { first: number; geometry: BufferGeometry }[] } {
  let vertices = 0, indexCount = 0;
  for (const g of geometries) {
    const position = g.getAttribute('position');
    if (!position) continue;
    vertices += position.count;
    indexCount += g.getIndex()?.count ?? position.count - (position.count % 3);
  }
  const positions = new Float32Array(3 * vertices), indices = new Uint32Array(indexCount - (indexCount % 3));
  let v = 0, i = 0;
  const sources: { first: number; geometry: BufferGeometry }[] = [];
  for (const g of geometries) {
    const position = g.getAttribute('position');
    if (!position) continue;
    sources.push({ first: v, geometry: g });
    for (let k = 0; k < position.count; k++) {
      positions[3 * (v + k)] = position.getX(k); positions[3 * (v + k) + 1] = position.getY(k); positions[3 * (v + k) + 2] = position.getZ(k);
    }
    const index = g.getIndex();
    const n = index ? index.count : position.count - (position.count % 3);
    for (let k = 0; k < n && i < indices.length; k++) indices[i++] = v + (index ? index.getX(k) : k);
    v += position.count;
  }
  return { positions, indices, triangles: indices.length / 3, vertices, sources };
}

/** The first corner (index into `indices`) whose vertex has a non-finite coordinate or does not exist, or -1. */
function firstNonFinite(positions: Float32Array, indices: Uint32Array): number {
  const n = positions.length / 3;
  for (let i = 0; i < indices.length; i++) {
    const v = indices[i];
    if (v >= n || !Number.isFinite(positions[3 * v]) || !Number.isFinite(positions[3 * v + 1]) || !Number.isFinite(positions[3 * v + 2])) return i;
  }
  return -1;
}

/** Says where the non-finite coordinate of corner `corner` comes from: a line of an ASCII file, or an element. */
function locateNonFinite(format: MeshFormat, data: ArrayBuffer, soup: { indices: Uint32Array }, corner: number): Words {
  const triangle = Math.floor(corner / 3);
  if (format === 'stl') {
    const ascii = !isBinaryStl(data);
    if (ascii) {
      // The k-th "vertex" line of the file is corner k.
      const lines = text(data).split(/\r\n|\r|\n/);
      let seen = -1;
      for (let l = 0; l < lines.length; l++) {
        if (/^\s*vertex\b/i.test(lines[l]) && ++seen === corner) {
          return stlNotANumber(l, triangle, lines[l]);
        }
      }
    }
    return { en: `facet ${count(triangle + 1)} has a vertex whose coordinate is not a number (NaN or infinite)`, ru: `у грани (facet) ${countRu(triangle + 1)} координата вершины — не число (NaN или бесконечность)` };
  }
  if (format === 'ply') {
    const vertex = soup.indices[corner];
    const header = plyHeader('', data);
    const line = header.format === 'ascii' ? header.lines + 1 + vertex : 0;
    return {
      en: `${line ? `line ${line}: ` : ''}element vertex ${count(vertex)} (counting from 0) has a coordinate that is not a number (NaN or infinite), used by face triangle ${count(triangle)}`,
      ru: `${line ? `строка ${line}: ` : ''}у вершины element vertex ${countRu(vertex)} (счёт с 0) координата — не число (NaN или бесконечность); её использует треугольник ${countRu(triangle)}`,
    };
  }
  return { en: `triangle ${count(triangle + 1)} has a vertex whose coordinate is not a number (NaN or infinite)`, ru: `у треугольника ${countRu(triangle + 1)} координата вершины — не число (NaN или бесконечность)` };
}

/**
 * OBJ faults three's OBJLoader passes over silently: a v line whose
 * coordinates are not numbers, a face with fewer than three vertices, a face
 * index that points past the vertices defined so far (or is 0). Each with its line.
 */
export function scanObj(source: string): { faults: Words[]; vertices: number; faces: number } {
  const faults: Words[] = [];
  let faces = 0;
  const lines = source.split(/\r\n|\r|\n/);
  let vertices = 0;
  for (let l = 0; l < lines.length && faults.length < 5; l++) {
    const line = lines[l].trim();
    if (line.startsWith('v ') || line.startsWith('v\t')) {
      const parts = line.split(/\s+/);
      const xyz = parts.slice(1, 4).map(Number);
      if (parts.length < 4 || xyz.some((x) => !Number.isFinite(x))) {
        faults.push({ en: `line ${l + 1}: vertex ${count(vertices + 1)} "${line.slice(0, 60)}" needs three finite numbers x y z`, ru: `строка ${l + 1}: вершине ${countRu(vertices + 1)} "${line.slice(0, 60)}" нужны три конечных числа x y z` });
      }
      vertices++;
    } else if (line.startsWith('f ') || line.startsWith('f\t')) {
      const corners = line.split(/\s+/).slice(1).filter((c) => c.length > 0);
      if (corners.length < 3) { faults.push({ en: `line ${l + 1}: the face "${line.slice(0, 60)}" has ${corners.length} vertices; a face needs at least three`, ru: `строка ${l + 1}: у грани "${line.slice(0, 60)}" вершин ${corners.length}; грани нужно не меньше трёх` }); continue; }
      faces++;
      for (const c of corners) {
        const raw = Number(c.split('/')[0]);
        const resolved = raw < 0 ? vertices + raw + 1 : raw;
        if (!Number.isInteger(raw) || raw === 0 || resolved < 1 || resolved > vertices) {
          faults.push({ en: `line ${l + 1}: the face "${line.slice(0, 60)}" refers to vertex ${c.split('/')[0]}, but ${count(vertices)} vertices are defined before it (OBJ counts from 1)`, ru: `строка ${l + 1}: грань "${line.slice(0, 60)}" ссылается на вершину ${c.split('/')[0]}, а до неё определено вершин: ${countRu(vertices)} (OBJ считает с 1)` });
          break;
        }
      }
    }
  }
  return { faults, vertices, faces };
}

/** ASCII STL faults: a "vertex" line without three finite numbers (three's STLLoader skips it with a console message). */
export function scanStlAscii(source: string): Words[] {
  const faults: Words[] = [];
  const lines = source.split(/\r\n|\r|\n/);
  let corner = 0;
  for (let l = 0; l < lines.length && faults.length < 5; l++) {
    const line = lines[l].trim();
    if (!/^vertex\b/i.test(line)) continue;
    const xyz = line.split(/\s+/).slice(1);
    if (xyz.length !== 3 || xyz.some((x) => !Number.isFinite(Number(x)))) {
      faults.push(stlNotANumber(l, Math.floor(corner / 3), line));
    }
    corner++;
  }
  return faults;
}

function startsWithSolid(data: ArrayBuffer): boolean {
  const head = new TextDecoder().decode(new Uint8Array(data, 0, Math.min(data.byteLength, 80)));
  return /^\s*solid/i.test(head.replace(/^\uFEFF/, ''));
}

/** As three's STLLoader decides: a size that matches the header's count is binary; else text starting with "solid". */
function isBinaryStl(data: ArrayBuffer): boolean {
  if (data.byteLength >= 84) {
    const n = new DataView(data).getUint32(80, true);
    if (84 + 50 * n === data.byteLength) return true;
  }
  return !startsWithSolid(data);
}

/** A binary STL's size must match the count in its header: say how short it is. */
function checkStl(name: string, data: ArrayBuffer): void {
  if (!isBinaryStl(data)) return;
  if (data.byteLength < 84) {
    throw new MeshLoadError(name, {
      en: `a binary STL starts with an 84-byte header (80 bytes of text and the triangle count), but the file has only ${count(data.byteLength)} bytes`,
      ru: `двоичный STL начинается с заголовка в 84 байта (80 байт текста и число треугольников), а в файле всего ${countRu(data.byteLength)} байт`,
    });
  }
  const n = new DataView(data).getUint32(80, true);
  const expected = 84 + 50 * n;
  if (data.byteLength < expected) {
    const whole = Math.floor((data.byteLength - 84) / 50);
    throw new MeshLoadError(name, {
      en: `the binary STL header announces ${count(n)} triangles (${count(expected)} bytes), but the file has ${count(data.byteLength)} bytes: it is cut short after triangle ${count(whole)}`,
      ru: `заголовок двоичного STL объявляет треугольников: ${countRu(n)} (${countRu(expected)} байт), а в файле ${countRu(data.byteLength)} байт: он обрезан после треугольника ${countRu(whole)}`,
    });
  }
}

interface PlyHeader {
  format: string;
  vertices: number;
  faces: number;
  /** Bytes a vertex record in a binary file (-1: not fixed), the header's length in bytes and lines. */
  vertexBytes: number;
  headerBytes: number;
  lines: number;
}

const PLY_SIZES: Record<string, number> = {
  char: 1, uchar: 1, int8: 1, uint8: 1, short: 2, ushort: 2, int16: 2, uint16: 2,
  int: 4, uint: 4, int32: 4, uint32: 4, float: 4, float32: 4, double: 8, float64: 8,
};

/** The lab's own reading of a PLY header: enough to say what is wrong before and after three's loader. */
function plyHeader(name: string, data: ArrayBuffer): PlyHeader {
  const bytes = new Uint8Array(data, 0, Math.min(data.byteLength, 1 << 16));
  const head = new TextDecoder('latin1').decode(bytes);
  if (!/^ply\r?\n/.test(head)) throw new MeshLoadError(name, { en: 'not a PLY file: its first line must be "ply"', ru: 'это не файл PLY: его первая строка должна быть "ply"' });
  const end = /end_header\r?\n/.exec(head);
  if (!end) throw new MeshLoadError(name, { en: 'the PLY header never ends: no "end_header" line in the first 64 KiB', ru: 'заголовок PLY не кончается: в первых 64 КиБ нет строки "end_header"' });
  const headerText = head.slice(0, end.index + end[0].length);
  const lines = headerText.split(/\r?\n/).filter((l) => l.length > 0);
  let format = '', vertices = 0, faces = 0, vertexBytes = 0, element = '';
  for (const [i, line] of lines.entries()) {
    const parts = line.trim().split(/\s+/);
    if (parts[0] === 'format') {
      format = parts[1];
      if (!['ascii', 'binary_little_endian', 'binary_big_endian'].includes(format)) {
        throw new MeshLoadError(name, { en: `line ${i + 1}: unknown PLY format "${format}" (ascii, binary_little_endian or binary_big_endian)`, ru: `строка ${i + 1}: неизвестный формат PLY "${format}" (ascii, binary_little_endian или binary_big_endian)` });
      }
    } else if (parts[0] === 'element') {
      element = parts[1];
      const n = Number(parts[2]);
      if (!Number.isInteger(n) || n < 0) throw new MeshLoadError(name, { en: `line ${i + 1}: "element ${parts[1]} ${parts[2]}" needs a whole number of elements`, ru: `строка ${i + 1}: в "element ${parts[1]} ${parts[2]}" число элементов должно быть целым` });
      if (element === 'vertex') vertices = n;
      if (element === 'face') faces = n;
    } else if (parts[0] === 'property' && element === 'vertex') {
      vertexBytes = parts[1] === 'list' || !(parts[1] in PLY_SIZES) || vertexBytes < 0 ? -1 : vertexBytes + PLY_SIZES[parts[1]];
    }
  }
  if (!format) throw new MeshLoadError(name, { en: 'the PLY header has no "format" line', ru: 'в заголовке PLY нет строки "format"' });
  return { format, vertices, faces, vertexBytes, headerBytes: new TextEncoder().encode(headerText).length, lines: lines.length };
}

function plyShortfall(h: PlyHeader, data: ArrayBuffer): Words {
  if (h.format !== 'ascii' && h.vertexBytes > 0) {
    const body = data.byteLength - h.headerBytes;
    const whole = Math.floor(body / h.vertexBytes);
    if (whole < h.vertices) {
      return { en: `the file ends inside element vertex: the header announces ${count(h.vertices)} vertices, the file holds ${count(whole)}`, ru: `файл обрывается внутри element vertex: заголовок объявляет вершин ${countRu(h.vertices)}, в файле ${countRu(whole)}` };
    }
  }
  return { en: `the file ends inside element face: the header announces ${count(h.faces)} faces after ${count(h.vertices)} vertices`, ru: `файл обрывается внутри element face: заголовок объявляет граней ${countRu(h.faces)} после вершин: ${countRu(h.vertices)}` };
}

/** The messages said in more than one place. */
function noObjFaces(vertices: number): Words {
  return {
    en: `no faces: the file has ${count(vertices)} vertices (v lines) but no faces (f lines with three or more vertices)`,
    ru: `нет граней: в файле вершин ${countRu(vertices)} (строки v), но нет граней (строк f с тремя и более вершинами)`,
  };
}

function noPlyFaces(vertices: number): Words {
  return {
    en: `no faces: the file has ${count(vertices)} vertices but no element face, so there are no triangles to trace`,
    ru: `нет граней: в файле вершин ${countRu(vertices)}, но нет element face, так что трассировать нечего`,
  };
}

function stlNotANumber(line: number, triangle: number, text: string): Words {
  return {
    en: `line ${line + 1}: facet ${count(triangle + 1)} has a vertex whose coordinate is not a number ("${text.trim().slice(0, 60)}")`,
    ru: `строка ${line + 1}: у грани (facet) ${countRu(triangle + 1)} координата вершины — не число ("${text.trim().slice(0, 60)}")`,
  };
}

/**
 * Welds vertices at exactly the same position into one (float32 bit
 * patterns, -0 taken as 0), by open addressing on a typed hash table: a
 * million triangles in well under a second.
 */
export function weld(positions: Float32Array, indices: Uint32Array): TriangleMesh {
  const n = positions.length / 3;
  const bits = new Uint32Array(positions.buffer, positions.byteOffset, positions.length);
  let size = 1;
  while (size < 2 * n) size <<= 1;
  const table = new Int32Array(size).fill(-1);
  const remap = new Uint32Array(n);
  const kept = new Float32Array(positions.length);
  const keptBits = new Uint32Array(kept.buffer);
  let next = 0;
  const zero = (b: number) => (b === 0x80000000 ? 0 : b);
  for (let v = 0; v < n; v++) {
    const x = zero(bits[3 * v]), y = zero(bits[3 * v + 1]), z = zero(bits[3 * v + 2]);
    let h = (Math.imul(x, 0x9e3779b1) ^ Math.imul(y, 0x85ebca77) ^ Math.imul(z, 0xc2b2ae3d)) >>> 0;
    h = (h ^ (h >>> 15)) & (size - 1);
    for (;;) {
      const slot = table[h];
      if (slot < 0) {
        table[h] = next;
        kept[3 * next] = positions[3 * v] + 0; kept[3 * next + 1] = positions[3 * v + 1] + 0; kept[3 * next + 2] = positions[3 * v + 2] + 0;
        remap[v] = next++;
        break;
      }
      if (keptBits[3 * slot] === x && keptBits[3 * slot + 1] === y && keptBits[3 * slot + 2] === z) { remap[v] = slot; break; }
      h = (h + 1) & (size - 1);
    }
  }
  const out = new Uint32Array(indices.length);
  for (let i = 0; i < indices.length; i++) out[i] = remap[indices[i]];
  return { positions: kept.slice(0, 3 * next), indices: out };
}
