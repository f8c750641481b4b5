/**
 * What the traversal widget shows of one recorded BVH walk at a position of
 * the timeline: the event there, the nodes entered and the boxes tested so
 * far, the stack, the closest hit, and the work counted from the events (box
 * tests, triangle tests). A read of the core's events only: every number here
 * is counted from what the traversal recorded, nothing is re-computed.
 */
import type { BvhSkipEvent, BvhStackEvent } from '../../core/bvh';
import { t } from '../base/i18n';

export type TrackKind = 'stack' | 'skip';
export type TraversalEvent = BvhStackEvent | BvhSkipEvent;

export interface TrackState {
  /** Events applied (0..length): the position min(step, length) of a lockstep timeline. */
  index: number;
  length: number;
  /** The event at this position, null before the first one. */
  event: TraversalEvent | null;
  /** The node the event is about, -1 for none. */
  current: number;
  /** Nodes gone into: inner nodes whose children were handled, leaves whose triangles were tested. */
  entered: Set<number>;
  /** Every box tested so far: node → did the ray meet it. */
  tested: Map<number, boolean>;
  /** Stack only: popped nodes dropped untested because they start beyond the closest hit. */
  culled: Set<number>;
  /** Stack only: the stack after this event (bottom first) and each entry's entry t. */
  stack: number[];
  stackT: Map<number, number>;
  /** Stack only: the node this event popped. */
  popped: number | null;
  boxTests: number;
  triangleTests: number;
  trianglesTested: Set<number>;
  best: { t: number; triangle: number } | null;
  done: boolean;
  /** Skip only: the node whose skip link this event follows. */
  followed: number | null;
}

export function trackState(events: TraversalEvent[], step: number): TrackState {
  const index = Math.max(0, Math.min(step, events.length));
  const s: TrackState = {
    index, length: events.length, event: index > 0 ? events[index - 1] : null, current: -1,
    entered: new Set(), tested: new Map(), culled: new Set(), stack: [], stackT: new Map(), popped: null,
    boxTests: 0, triangleTests: 0, trianglesTested: new Set(), best: null, done: false, followed: null,
  };
  for (let k = 0; k < index; k++) {
    const e = events[k];
    switch (e.step) {
      case 'root': s.boxTests++; s.tested.set(e.node, e.hit); break;
      case 'visit':
        s.boxTests += 2;
        s.entered.add(e.node);
        s.tested.set(e.left, Number.isFinite(e.tLeft));
        s.tested.set(e.right, Number.isFinite(e.tRight));
        break;
      case 'push': s.stackT.set(e.far, e.tEntry); break;
      case 'pop': if (e.culled) s.culled.add(e.node); break;
      case 'leaf-test': s.triangleTests++; s.entered.add(e.node); s.trianglesTested.add(e.triangle); break;
      case 'hit': s.best = { t: e.t, triangle: e.triangle }; break;
      case 'box-hit': s.boxTests++; s.entered.add(e.node); s.tested.set(e.node, true); break;
      case 'box-miss': s.boxTests++; s.tested.set(e.node, false); break;
      case 'done': s.done = true; break;
    }
    if ('stack' in e) s.stack = e.stack;
  }
  const e = s.event;
  s.current = e && 'node' in e ? e.node : -1;
  s.popped = e?.step === 'pop' ? e.node : null;
  s.followed = e && (e.step === 'box-miss' || (e.step === 'box-hit' && e.leaf)) ? e.node : null;
  return s;
}

export function fmt(x: number): string {
  return Number.isFinite(x) ? x.toFixed(3) : t('∞ (miss)', '∞ (мимо)');
}

/** The primitive a triangle index names: a wall in 2D (two triangles each), a triangle in 3D. */
export function primitiveName(triangle: number, is3d: boolean): string {
  return is3d ? t(`triangle ${triangle}`, `треугольник ${triangle}`) : t(`wall ${triangle >> 1}`, `стена ${triangle >> 1}`);
}

/** The sentence that says what event `e` does (nodeCount: the skip link's "end"). */
export function eventCaption(e: TraversalEvent | null, nodeCount: number, is3d: boolean): string {
  if (!e) return t('Press → to test the root box.', 'Нажмите →, чтобы проверить бокс корня.');
  const wall = (tri: number) => primitiveName(tri, is3d);
  const endEn = (n: number) => (n === nodeCount ? 'the end' : String(n));
  const endRu = (n: number) => (n === nodeCount ? 'конец' : String(n));
  switch (e.step) {
    case 'root': return e.hit ? t(`The ray meets the root box at t = ${fmt(e.tEntry)}.`, `Луч входит в бокс корня при t = ${fmt(e.tEntry)}.`) : t('The ray misses the root box: nothing to do.', 'Луч не задевает бокс корня: делать нечего.');
    case 'visit': return t(`Node ${e.node}: test both children's boxes: left ${e.left} at t = ${fmt(e.tLeft)}, right ${e.right} at t = ${fmt(e.tRight)}.`, `Узел ${e.node}: проверяем боксы обоих потомков: левый ${e.left} при t = ${fmt(e.tLeft)}, правый ${e.right} при t = ${fmt(e.tRight)}.`);
    case 'push': return t(`Both are hit: go on to the nearer ${e.near}, push the farther ${e.far} with its entry t = ${fmt(e.tEntry)}.`, `Задеты оба: идём в ближний ${e.near}, дальний ${e.far} кладём в стек с t входа = ${fmt(e.tEntry)}.`);
    case 'pop': return e.culled ? t(`Pop ${e.node}: its box starts beyond the closest hit, so drop it untested.`, `Снимаем ${e.node}: его бокс начинается дальше ближайшего попадания, отбрасываем без проверки.`) : t(`Pop ${e.node} and go on there.`, `Снимаем ${e.node} и продолжаем с него.`);
    case 'leaf-test': return e.hit ? t(`Test ${wall(e.triangle)}: hit at t = ${fmt(e.t)}.`, `Проверяем ${wall(e.triangle)}: попадание при t = ${fmt(e.t)}.`) : t(`Test ${wall(e.triangle)}: missed.`, `Проверяем ${wall(e.triangle)}: мимо.`);
    case 'hit': return t(`New closest hit: ${wall(e.triangle)} at t = ${fmt(e.t)}.`, `Новое ближайшее попадание: ${wall(e.triangle)} при t = ${fmt(e.t)}.`);
    case 'box-hit': return e.leaf
      ? t(`Leaf ${e.node}'s box is hit: test its primitives, then follow its skip link to ${endEn(e.next)}.`, `Бокс листа ${e.node} задет: проверяем его примитивы, затем по skip-ссылке в ${endRu(e.next)}.`)
      : t(`Node ${e.node}'s box is hit: go on to the next node in the array, ${e.next} (its left child).`, `Бокс узла ${e.node} задет: идём в следующий узел массива, ${e.next} (левый потомок).`);
    case 'box-miss': return t(`Node ${e.node}'s box is missed: skip its whole subtree by its skip link to ${endEn(e.next)}.`, `Бокс узла ${e.node} не задет: пропускаем всё поддерево по skip-ссылке в ${endRu(e.next)}.`);
    case 'done': return e.triangle >= 0 ? t(`Done: the closest hit is ${wall(e.triangle)} at t = ${fmt(e.t)}.`, `Готово: ближайшее попадание — ${wall(e.triangle)} при t = ${fmt(e.t)}.`) : t('Done: the ray hits nothing.', 'Готово: луч ни во что не попал.');
  }
}

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

/** "9 nodes visited, 17 box tests, 4 triangle tests" of one walk, counted from its events. */
export function workLine(s: TrackState): string {
  return t(
    `${plural(s.entered.size, 'node')} visited, ${plural(s.boxTests, 'box test')}, ${plural(s.triangleTests, 'triangle test')}`,
    `посещено узлов ${s.entered.size}, проверено боксов ${s.boxTests}, треугольников ${s.triangleTests}`,
  );
}

/** The one line under the lockstep stepper: the work so far, and at the end the comparison and the hits. */
export function comparisonLine(skip: TrackState, stack: TrackState, is3d: boolean): string {
  const work = `${t('Skip links', 'skip-ссылки')}: ${workLine(skip)}; ${t('stack', 'стек')}: ${workLine(stack)}`;
  if (skip.index === 0 && stack.index === 0) return t('Press → to step both walks together: each step is the next event of each.', 'Нажмите →, чтобы шагать обоими обходами вместе: каждый шаг — следующее событие каждого.');
  if (!skip.done || !stack.done) {
    const note = skip.done ? t(' (skip links done)', ' (skip-ссылки закончили)') : stack.done ? t(' (stack done)', ' (стек закончил)') : '';
    return `${t('So far', 'Пока')} — ${work}${note}.`;
  }
  const a = skip.best, b = stack.best;
  const same = (a === null && b === null) || (a !== null && b !== null && a.triangle === b.triangle && a.t === b.t);
  const hit = a ? t(`${primitiveName(a.triangle, is3d)} at t = ${fmt(a.t)}`, `${primitiveName(a.triangle, is3d)} при t = ${fmt(a.t)}`) : t('nothing', 'ничего');
  const verdict = same
    ? (a ? t(`Both done, the same hit: ${hit}.`, `Оба закончили, попадание одно: ${hit}.`) : t('Both done: neither walk hits anything.', 'Оба закончили: луч ни во что не попал.'))
    : t(`Both done, but the hits differ: skip links ${hit}, stack ${b ? primitiveName(b.triangle, is3d) : 'nothing'}.`, `Оба закончили, но попадания разные: skip-ссылки — ${hit}, стек — ${b ? primitiveName(b.triangle, is3d) : 'ничего'}.`);
  return `${verdict} ${work}.`;
}
