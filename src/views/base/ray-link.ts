/**
 * A ray in a link and a default ray, shared by every traversal widget: the six
 * link parameters ox oy oz dx dy dz (NaN = not given), the ray they describe,
 * and a ray that crosses a scene's box from above, left and in front.
 */
import type { AABB, Ray, Vec3 } from '../../core/types';

/** A coordinate of the link's ray; a bad one falls back to the widget's default ray, and its note says so. */
const coordinate = <N extends string>(name: N) => ({
  kind: 'number', default: NaN, min: -1000, max: 1000,
  unset: { en: `the default ray's ${name}`, ru: `${name} луча по умолчанию` },
}) as const;

/** Spread into a widget's schema: `schema: { ...RAY_LINK_PARAMS, step: … }`. */
export const RAY_LINK_PARAMS = {
  ox: coordinate('ox'), oy: coordinate('oy'), oz: coordinate('oz'), dx: coordinate('dx'), dy: coordinate('dy'), dz: coordinate('dz'),
};

export interface RayLinkValues { ox: number; oy: number; oz: number; dx: number; dy: number; dz: number }

/** The link's ray when all of it is given, finite and with a non-zero direction; otherwise `fallback`. In 2D z is 0. */
export function rayFromLink(v: RayLinkValues, is3d: boolean, fallback: Ray): Ray {
  const o: Vec3 = [v.ox, v.oy, is3d ? v.oz : 0];
  const d: Vec3 = [v.dx, v.dy, is3d ? v.dz : 0];
  return o.every(Number.isFinite) && d.every(Number.isFinite) && d.some((x) => x !== 0) ? { origin: o, direction: d } : fallback;
}

/**
 * A ray from centre + size * `from` towards centre + size * `towards`, where size is the box's largest
 * extent: each widget picks offsets that make its default ray show the interesting cases.
 */
export function rayAcross(box: AABB, from: Vec3, towards: Vec3 = [0, 0, 0]): Ray {
  const c = [0, 1, 2].map((k) => (box.min[k] + box.max[k]) / 2);
  const size = Math.max(...[0, 1, 2].map((k) => box.max[k] - box.min[k]));
  const origin: Vec3 = [c[0] + size * from[0], c[1] + size * from[1], c[2] + size * from[2]];
  return { origin, direction: [0, 1, 2].map((k) => c[k] + size * towards[k] - origin[k]) as Vec3 };
}
