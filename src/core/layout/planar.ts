/**
 * Where element (x, y) of a 2D array lives: row by row, in Z-order, or in
 * Z-ordered tiles (the lecture's "time to work": class Image, class Matrix).
 * Every one of them is a sum of a part that depends only on the row and a
 * part that depends only on the column:
 *
 *   index(x, y) = rowPart[y] + colPart[x]
 *
 *   row-major  rowPart[y] = y * width          colPart[x] = x
 *   z-order    rowPart[y] = z(0, y)            colPart[x] = z(x, 0)
 *              (Morton: y on the odd bits, x on the even ones; the grid is
 *               padded to a power-of-two square, so the bits never mix)
 *   tiled      2^t x 2^t tiles stored row by row, Z-order inside a tile:
 *              rowPart[y] = (y >> t) * tilesX * T*T + z(0, y & (T-1))
 *              colPart[x] = (x >> t) * T*T + z(x & (T-1), 0)
 *              (padded only to whole tiles)
 *
 * So the Z-ordered index costs two table lookups and an addition, the same as
 * the row-major one done the same way: the layouts differ in where the
 * elements are, not in what finding one costs.
 */
import { mortonEncode2 } from '../zorder/morton';
import { describe, requireInteger } from '../errors';

export const PLANAR_LAYOUTS = ['row-major', 'z-order', 'tiled'] as const;
export type PlanarLayoutName = (typeof PLANAR_LAYOUTS)[number];

export interface PlanarLayout {
  name: PlanarLayoutName;
  width: number;
  height: number;
  /** Tiles are 2^tileLog2 on a side ('tiled' only). */
  tileLog2: number;
  rowPart: Uint32Array;
  colPart: Uint32Array;
  /** Elements the storage holds, the padding included. */
  cells: number;
}

export function requirePlanarLayout(name: unknown): PlanarLayoutName {
  if (typeof name !== 'string') throw new TypeError(`layout must be a name such as 'z-order', got ${describe(name)}`);
  if (!(PLANAR_LAYOUTS as readonly string[]).includes(name)) {
    throw new RangeError(`layout must be one of ${PLANAR_LAYOUTS.map((n) => `'${n}'`).join(', ')}, got ${describe(name)}`);
  }
  return name as PlanarLayoutName;
}

/** The index tables of a width x height array stored as `name`. */
export function planarLayout(name: PlanarLayoutName, width: number, height: number, tileLog2 = 2): PlanarLayout {
  const layout = requirePlanarLayout(name);
  requireInteger('width', width, 1, 1 << 16);
  requireInteger('height', height, 1, 1 << 16);
  requireInteger('tileLog2', tileLog2, 0, 8);
  const rowPart = new Uint32Array(height), colPart = new Uint32Array(width);
  let cells: number;
  if (layout === 'row-major') {
    for (let y = 0; y < height; y++) rowPart[y] = y * width;
    for (let x = 0; x < width; x++) colPart[x] = x;
    cells = width * height;
  } else if (layout === 'z-order') {
    const side = 2 ** Math.ceil(Math.log2(Math.max(width, height)));
    if (side > 1 << 15) throw new RangeError(`a Z-ordered array pads to a ${side} x ${side} square, whose codes do not fit 32 bits: use 'tiled'`);
    for (let y = 0; y < height; y++) rowPart[y] = mortonEncode2(0, y);
    for (let x = 0; x < width; x++) colPart[x] = mortonEncode2(x, 0);
    cells = side * side;
  } else {
    const T = 1 << tileLog2, mask = T - 1;
    const tilesX = Math.ceil(width / T), tilesY = Math.ceil(height / T);
    if (tilesX * tilesY * T * T > 2 ** 32) throw new RangeError(`${width} x ${height} in tiles of ${T} needs more cells than 32-bit indices reach`);
    for (let y = 0; y < height; y++) rowPart[y] = (y >> tileLog2) * tilesX * T * T + mortonEncode2(0, y & mask);
    for (let x = 0; x < width; x++) colPart[x] = (x >> tileLog2) * T * T + mortonEncode2(x & mask, 0);
    cells = tilesX * tilesY * T * T;
  }
  return { name: layout, width, height, tileLog2, rowPart, colPart, cells };
}

/** The storage index of (x, y). */
export function planarIndex(layout: PlanarLayout, x: number, y: number): number {
  return layout.rowPart[y] + layout.colPart[x];
}
