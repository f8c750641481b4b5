/**
 * The registry's guard of the float64 range (see geometry/range.ts): a
 * structure built on a copy of the scene scaled by 2^s, so that its largest
 * coordinate lies in [1, 2), and rays scaled alike at query time. Scaling by a
 * power of two is exact, so the answers are those of the scene at a
 * comfortable scale, bit for bit, with t scaled back.
 *
 * A scene already within 2^±32 is used as it is (s = 0), and so is a ray
 * whose origin and direction are in range: then a query is one extra call
 * and a few comparisons.
 */
import type { Hit, QueryCounters, Ray, RayAccelerator, StructureStats, TriangleMesh } from './types';
import { validateMesh } from './geometry/validate';
import { RAW_EXPONENT_LIMIT, RESCALE_EXPONENT_LIMIT, describeMagnitude, exponentOf, largestMagnitude, powerOfTwo } from './geometry/range';

const RESCALE_HIGH = 2 ** RESCALE_EXPONENT_LIMIT;
const RESCALE_LOW = 2 ** -RESCALE_EXPONENT_LIMIT;
const ORIGIN_LIMIT = 2 ** (RAW_EXPONENT_LIMIT - 8);

/** The exponent s that brings m into [1, 2), or 0 when m is within 2^±RESCALE_EXPONENT_LIMIT already. */
function scaleFor(m: number): number {
  if (m === 0 || (m < RESCALE_HIGH && m >= RESCALE_LOW)) return 0;
  return -exponentOf(m);
}

/** x * 2^s, exact for any s as long as the result is a normal number (two steps when 2^s alone would overflow). */
function scaleBy(x: number, s: number): number {
  if (s > 1000) return x * 2 ** 1000 * powerOfTwo(s - 1000);
  if (s < -1000) return x * 2 ** -1000 * powerOfTwo(s + 1000);
  return x * powerOfTwo(s);
}

export class RangeSafeAccelerator implements RayAccelerator {
  /** The structure built on the scaled scene (the scene itself when scale is 0). */
  readonly inner: RayAccelerator;
  /** The scene was scaled by 2^scale. */
  readonly scale: number;
  private readonly largest: number;
  private readonly scratch: Ray = { origin: [0, 0, 0], direction: [0, 0, 1], tMin: 0, tMax: Infinity };

  constructor(mesh: TriangleMesh, build: (mesh: TriangleMesh) => RayAccelerator) {
    validateMesh(mesh, 'mesh', false);
    this.largest = largestMagnitude(mesh.positions);
    this.scale = scaleFor(this.largest);
    if (this.scale === 0) {
      this.inner = build(mesh);
      return;
    }
    const scaled = new Float64Array(mesh.positions.length);
    for (let i = 0; i < scaled.length; i++) scaled[i] = scaleBy(mesh.positions[i], this.scale);
    this.inner = build({ positions: scaled, indices: mesh.indices });
  }

  /**
   * The ray in the structure's frame, or the ray itself when nothing needs scaling:
   * origin * 2^scale, and the direction by 2^(scale + j), so that its largest component
   * lies in [1, 2); t in that frame is t * 2^-j, so a hit's t is scaled back by 2^j.
   */
  private j = 0;
  private frame(ray: Ray): Ray {
    const o = ray?.origin, d = ray?.direction;
    if (!Array.isArray(o) || !Array.isArray(d) || o.length !== 3 || d.length !== 3) return ray; // the structure's validation says why
    const dm = Math.max(Math.abs(d[0]), Math.abs(d[1]), Math.abs(d[2]));
    const om = Math.max(Math.abs(o[0]), Math.abs(o[1]), Math.abs(o[2]));
    if (this.scale === 0 && dm < RESCALE_HIGH && dm >= RESCALE_LOW && om < ORIGIN_LIMIT) return ray;
    // Zero, NaN or non-numbers: refused by the structure with its own message.
    if (!(dm > 0) || !Number.isFinite(dm) || !Number.isFinite(om)) return ray;
    const s = this.scale;
    const j = -exponentOf(dm) - s;
    const r = this.scratch;
    for (let k = 0; k < 3; k++) {
      r.origin[k] = scaleBy(o[k], s);
      r.direction[k] = scaleBy(d[k], s + j);
    }
    const scaledOrigin = Math.max(Math.abs(r.origin[0]), Math.abs(r.origin[1]), Math.abs(r.origin[2]));
    if (scaledOrigin >= ORIGIN_LIMIT) {
      throw new RangeError(
        `ray.origin reaches ${describeMagnitude(om)}, about 2^${this.largest > 0 ? exponentOf(om) - exponentOf(this.largest) : exponentOf(om)} times the scene's largest coordinate ` +
        `(${describeMagnitude(this.largest)}); a ray must start within 2^${RAW_EXPONENT_LIMIT - 8} times that: move the origin closer along the ray`,
      );
    }
    this.j = j;
    const tMin = ray.tMin ?? 0, tMax = ray.tMax ?? Infinity;
    r.tMin = typeof tMin === 'number' ? scaleBy(tMin, -j) : tMin;
    r.tMax = typeof tMax === 'number' ? scaleBy(tMax, -j) : tMax;
    return r;
  }

  intersect(ray: Ray, out?: Hit): Hit | null {
    const r = this.frame(ray);
    if (r === ray) return this.inner.intersect(ray, out);
    const hit = this.inner.intersect(r, out);
    if (hit !== null) {
      // Back to the caller's t: exact unless it leaves the range, and a hit beyond the largest float is no hit.
      hit.t = scaleBy(hit.t, this.j);
      if (!Number.isFinite(hit.t)) return null;
    }
    return hit;
  }

  occluded(ray: Ray): boolean {
    return this.inner.occluded(this.frame(ray));
  }

  stats(): StructureStats {
    return { ...this.inner.stats(), scaleExponent: this.scale };
  }

  counters(): QueryCounters {
    return this.inner.counters();
  }

  resetCounters(): void {
    this.inner.resetCounters();
  }
}
