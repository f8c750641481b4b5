/**
 * The stack walk of traverseStack.ts written for speed: the same walk, the
 * same order, the same answers bit for bit (hit, t, u, v and the counters;
 * tests/core/bvh/traverse-fast.test.ts holds the two equal), with no tracer
 * and no call inside the loop. It is what `BVH.intersect` and `occluded` run
 * for the binary tree's stack walk (width 2) with the default watertight
 * test or with precomputed triangles (options.triangles); read
 * traverseStack.ts to learn the walk, this file to see what the hot loop of
 * a real tracer looks like.
 *
 * What it does differently, and why (each measured in one process against
 * three-mesh-bvh on the bench's ray sets, docs/bvh.md):
 * - the watertight triangle test (Woop, Benthin, Wald 2013) is written out in
 *   the loop. In traverseStack it is a call V8 does not inline (its bytecode
 *   is over the inlining budget): eight arguments a triangle, the doubles
 *   among them boxed on the heap (about 48 bytes of garbage a ray, which
 *   wakes the garbage collector's threads), and the ray's shear constants
 *   read from the prepared ray each time; here they are locals;
 * - a box's entry t is Math.max of its entry planes (Williams et al. 2005: the
 *   plane the ray meets first is chosen by the sign of 1/d), and the box is
 *   hit when that entry is at or before each of the three exit planes and
 *   tCull: four comparisons joined by `&`, which does not short-circuit, so
 *   a box costs one branch. V8 compiles Math.min and Math.max, and every `if`
 *   or `&&`, to branches that follow the data; a random ray's comparisons
 *   are coin flips no predictor guesses, so each costs a pipeline flush
 *   (docs/bvh.md measures the three forms). Math.max gives NaN where the `if`
 *   form skips it, and NaN comes only from 0 * Infinity: a zero direction
 *   component with the origin exactly on a box's plane. So a ray with a zero
 *   (or subnormal) direction component takes the teaching walk, as does a ray
 *   with tMin < 0 (whose far bound is widened the other way); for every other
 *   ray the two forms decide alike (a product with the positive SLAB_FAR_SCALE
 *   keeps the order of the exits, so comparing each exit is comparing their
 *   minimum);
 * - the flagAndData word is decoded in place with literal masks (the same
 *   arithmetic as layout.ts's helpers; tests/core/bvh/layout-words.test.ts
 *   reads it from this source and holds it to them), and every constant is
 *   a local, so the loop reads no module binding.
 */
import type { Hit, QueryCounters, Ray } from '../types';
import { prepareRay, emptyPreparedRay, SLAB_FAR_SCALE } from '../geometry/ray';
import { CULL_SCALE, CULL_SHRINK, traverseStack } from './traverseStack';
import type { BvhMeshData } from './bvh';

const scratchRay = emptyPreparedRay();
let stackT = new Float64Array(64);

/**
 * The nearest hit of `ray` in `bvh` (any hit with `anyHit`), as
 * traverseStack(bvh, ray, anyHit, undefined, counters, out) gives it.
 * With `bvh.triangleData` (precomputed.ts) each triangle takes the
 * precomputed test, else the watertight test on `bvh.positions`; a tree with
 * another `triangleTest` must take traverseStack (BVH.intersect does).
 */
export function traverseStackFast(bvh: BvhMeshData, ray: Ray, anyHit = false, counters?: QueryCounters, out?: Hit): Hit | null {
  const r = prepareRay(ray, scratchRay);
  // A ray with a zero (or subnormal) direction component, or starting behind its origin
  // (tMin < 0), takes the teaching walk: see the box test below for why.
  if (!(r.tMin >= 0 && Math.abs(r.invDx) < Infinity && Math.abs(r.invDy) < Infinity && Math.abs(r.invDz) < Infinity)) {
    return traverseStack(bvh, ray, anyHit, undefined, counters, out);
  }
  const { nodes, leafIndices, stack, positions: p, triangleData: pre } = bvh;
  const { bounds: b, words: w, nodeCount, floatStride, triangles } = nodes;
  const wordAt = nodes.wordOffset + 1, wordStride = nodes.wordStride;
  if (stackT.length < stack.length) stackT = new Float64Array(stack.length);
  const tStack = stackT;
  const farScale = SLAB_FAR_SCALE, cullScale = CULL_SCALE, cullShrink = CULL_SHRINK;
  // The box test's inputs: origin, 1/d, and the offsets of the near and far plane on each axis.
  const ox = r.ox, oy = r.oy, oz = r.oz, ix = r.invDx, iy = r.invDy, iz = r.invDz, dx = r.dx, dy = r.dy, dz = r.dz;
  const nx = r.nearX, ny = r.nearY, nz = r.nearZ, fx = 3 - nx, fy = 5 - ny, fz = 7 - nz;
  // The triangle test's: the axis order, the shear, the origin in that order.
  const kx = r.kx, ky = r.ky, kz = r.kz, sx = r.sx, sy = r.sy, sz = r.sz, oX = r.okx, oY = r.oky, oZ = r.okz;
  const tMin = r.tMin;
  let tClosest = r.tMax, bestTri = -1, bestU = 0, bestV = 0;
  let tCull = tClosest >= 0 ? tClosest * cullScale : tClosest * cullShrink;
  let boxes = 1, leaves = 0, tested = 0;
  let sp = 0, node = 0;

  // The root's box: entry = the latest entry plane (and tMin), exit = the earliest exit plane,
  // widened by its rounding slack (SLAB_FAR_SCALE, as boxEntry), and clipped to tCull.
  let tEntry = Infinity;
  if (nodeCount > 0) {
    const t0 = Math.max(tMin, (b[nx] - ox) * ix, (b[ny] - oy) * iy, (b[nz] - oz) * iz);
    const t1 = Math.min((b[fx] - ox) * ix, (b[fy] - oy) * iy, (b[fz] - oz) * iz) * farScale;
    if (t0 <= t1 && t0 <= tCull) tEntry = t0;
  }
  if (tEntry === Infinity) sp = -1;

  while (sp >= 0) {
    const word = w[node * wordStride + wordAt];
    if ((word & 0x80000000) === 0) {
      const left = node + 1, right = (word & 0x7fffffff) >>> 2;
      // Both children's boxes on [tMin, tCull]. The entry t is Math.max of the entry planes;
      // the box is hit when that entry is at or before every exit plane and tCull, the five
      // comparisons joined by `&` (no short circuit) into ONE branch a box.
      let f = left * floatStride;
      const tLeft = Math.max(tMin, (b[f + nx] - ox) * ix, (b[f + ny] - oy) * iy, (b[f + nz] - oz) * iz);
      const hitLeft = +(tLeft <= (b[f + fx] - ox) * ix * farScale) & +(tLeft <= (b[f + fy] - oy) * iy * farScale)
        & +(tLeft <= (b[f + fz] - oz) * iz * farScale) & +(tLeft <= tCull);
      f = right * floatStride;
      const tRight = Math.max(tMin, (b[f + nx] - ox) * ix, (b[f + ny] - oy) * iy, (b[f + nz] - oz) * iz);
      const hitRight = +(tRight <= (b[f + fx] - ox) * ix * farScale) & +(tRight <= (b[f + fy] - oy) * iy * farScale)
        & +(tRight <= (b[f + fz] - oz) * iz * farScale) & +(tRight <= tCull);
      boxes += 2;
      // The nearer child next (equal entries: left), the farther on the stack with its entry t.
      if (hitLeft & hitRight) {
        if (tLeft <= tRight) { node = left; stack[sp] = right; tStack[sp++] = tRight; }
        else { node = right; stack[sp] = left; tStack[sp++] = tLeft; }
        continue;
      }
      if (hitLeft) { node = left; continue; }
      if (hitRight) { node = right; continue; }
    } else {
      // Leaf: each triangle tested, the closest kept (ties to the lower index).
      const first = word & 0x7ffffff, end = first + ((word >>> 27) & 15) + 1;
      leaves++;
      if (pre !== undefined) {
        // Precomputed triangles (geometry/precomputed.ts, intersectPrecomputed): the ray mapped
        // by each triangle's 3x4 transform, read from one run of memory in leaf order.
        for (let i = first; i < end; i++) {
          tested++;
          const k = 12 * i;
          const qx = ox - pre[k + 9], qy = oy - pre[k + 10], qz = oz - pre[k + 11];
          const a6 = pre[k + 6], a7 = pre[k + 7], a8 = pre[k + 8];
          const t = -(a6 * qx + a7 * qy + a8 * qz) / (a6 * dx + a7 * dy + a8 * dz);
          if (!(+(t >= tMin) & +(t <= tClosest) & +(t < Infinity))) continue;
          const hx = qx + t * dx, hy = qy + t * dy, hz = qz + t * dz;
          const u = pre[k] * hx + pre[k + 1] * hy + pre[k + 2] * hz;
          const v = pre[k + 3] * hx + pre[k + 4] * hy + pre[k + 5] * hz;
          if (!(+(u >= 0) & +(u <= 1) & +(v >= 0) & +(u + v <= 1))) continue;
          const tri = triangles[i];
          if (bestTri < 0 || t < tClosest || tri < bestTri) {
            tClosest = t; bestTri = tri; bestU = u; bestV = v;
            tCull = t >= 0 ? t * cullScale : t * cullShrink;
            if (anyHit) break;
          }
        }
      } else {
        // The watertight test (geometry/triangle.ts, intersectTriangleAt) through the three vertex indices.
        for (let i = first; i < end; i++) {
          tested++;
          const i0 = leafIndices[3 * i] * 3, i1 = leafIndices[3 * i + 1] * 3, i2 = leafIndices[3 * i + 2] * 3;
          const aX = p[i0 + kx] - oX, aY = p[i0 + ky] - oY, aZ = p[i0 + kz] - oZ;
          const bX = p[i1 + kx] - oX, bY = p[i1 + ky] - oY, bZ = p[i1 + kz] - oZ;
          const cX = p[i2 + kx] - oX, cY = p[i2 + ky] - oY, cZ = p[i2 + kz] - oZ;
          const ax = aX - sx * aZ, ay = aY - sy * aZ;
          const bx = bX - sx * bZ, by = bY - sy * bZ;
          const cx = cX - sx * cZ, cy = cY - sy * cZ;
          const U = cx * by - cy * bx, V = ax * cy - ay * cx, W = bx * ay - by * ax;
          // Outside when the signs differ; the comparisons joined by | and & make one branch, as in the box test.
          if ((+(U < 0) | +(V < 0) | +(W < 0)) & (+(U > 0) | +(V > 0) | +(W > 0))) continue;
          const det = U + V + W;
          if (det === 0) continue;
          const bound = 4 * Number.EPSILON * (Math.abs(cx * by) + Math.abs(cy * bx) + Math.abs(ax * cy) + Math.abs(ay * cx) + Math.abs(bx * ay) + Math.abs(by * ax));
          if (Math.abs(det) <= bound) continue;
          const t = (U * (sz * aZ) + V * (sz * bZ) + W * (sz * cZ)) / det;
          if (!(+(t >= tMin) & +(t <= tClosest) & +(t < Infinity))) continue;
          // Ties at equal t go to the lower triangle, as in traverseStack.
          const tri = triangles[i];
          if (bestTri < 0 || t < tClosest || tri < bestTri) {
            tClosest = t; bestTri = tri; bestU = V / det; bestV = W / det;
            tCull = t >= 0 ? t * cullScale : t * cullShrink;
            if (anyHit) break;
          }
        }
      }
      if (anyHit && bestTri >= 0) break;
    }
    // The next node off the stack, dropping those that start beyond the closest hit.
    let next = -1;
    while (sp > 0) {
      sp--;
      if (!(tStack[sp] > tCull)) { next = stack[sp]; break; }
    }
    if (next < 0) break;
    node = next;
  }
  if (counters && nodeCount > 0) { counters.nodesVisited += (boxes - 1) / 2 + leaves; counters.boxesTested += boxes; counters.trianglesTested += tested; }
  if (bestTri < 0) return null;
  if (!out) return { t: tClosest, triangle: bestTri, u: bestU, v: bestV };
  out.t = tClosest; out.triangle = bestTri; out.u = bestU; out.v = bestV;
  return out;
}
