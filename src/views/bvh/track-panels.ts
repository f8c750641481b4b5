/**
 * The panels of one BVH walk on screen (a Track): its code, its state, the
 * stack under the stack walk, its 2D picture and, side by side, its caption and
 * status; how one walk or two side by side are laid out; and what a track's
 * panels say at a position of the lockstep timeline.
 */
import bvhStackText from '../../core/bvh/traverseStack.ts?raw';
import bvhSkipText from '../../core/bvh/traverseSkip.ts?raw';
import { bvhSkipSource, bvhStackSource } from '../../core/bvh';
import type { Canvas2D } from '../base/canvas2d';
import { el } from '../base/dom';
import { CodePanel } from '../panels/code-panel';
import { StackPanel } from '../panels/stack-panel';
import { StatePanel } from '../panels/state-panel';
import { S } from './strings';
import { eventCaption, fmt, type TrackKind, type TrackState } from './tracks';

export interface Track {
  kind: TrackKind;
  code: CodePanel;
  state: StatePanel;
  stack: StackPanel | null;
  view: Canvas2D | null;
  caption: HTMLElement | null;
  status: HTMLElement | null;
}

/** A walk's panels; `dual`: side by side, with a caption and a status of its own. */
export function makeTrack(kind: TrackKind, dual: boolean, view: Canvas2D | null): Track {
  return {
    kind, view,
    code: kind === 'stack' ? new CodePanel(bvhStackText, bvhStackSource) : new CodePanel(bvhSkipText, bvhSkipSource),
    state: new StatePanel(S.state(dual ? kind : null)),
    stack: kind === 'stack' ? new StackPanel(S.stack(), S.empty()) : null,
    caption: dual ? el('p', { class: 'bvh-caption', 'data-testid': `bvh-caption-${kind}` }) : null,
    status: dual ? el('span', { class: 'bvh-status' }) : null,
  };
}

/** The parts both layouts place: the picture (the 3D view, or null in 2D), the tree, the strip, the stepper. */
export interface SharedParts { view3d: HTMLElement | null; diagram: HTMLElement; strip: HTMLElement; stepper: HTMLElement }

export function singleLayout(track: Track, p: SharedParts): HTMLElement[] {
  return [
    el('div', { class: 'split-view' }, p.view3d ?? track.view!.element,
      el('div', { class: 'side' }, track.stack?.element ?? null, p.diagram)),
    p.strip,
    p.stepper,
    el('div', { class: 'panels' }, track.code.element, track.state.element),
  ];
}

export function dualLayout(tracks: Track[], p: SharedParts): HTMLElement[] {
  const column = (track: Track) => el('div', { class: `bvh-col bvh-col-${track.kind}`, 'data-testid': `bvh-col-${track.kind}` },
    el('h3', { class: 'bvh-col-title' }, el('span', {}, S.column(track.kind)), track.status),
    el('div', { class: p.view3d ? 'bvh-col-body code-only' : 'bvh-col-body' }, track.view?.element ?? null, track.code.element),
    track.caption);
  const bottom = (track: Track) => el('div', { class: `bvh-col-bottom bvh-col-${track.kind}`, 'data-testid': `bvh-state-${track.kind}` },
    track.state.element, track.stack?.element ?? null);
  return [
    ...(p.view3d ? [p.view3d] : []),
    el('div', { class: 'bvh-duo' }, ...tracks.map(column)),
    p.stepper,
    el('div', { class: 'bvh-duo-mid' }, p.strip, p.diagram),
    el('div', { class: 'bvh-duo' }, ...tracks.map(bottom)),
  ];
}

/** A track's panels at lockstep position `index` (nodeCount: the skip links' "end"). */
export function showTrack(track: Track, s: TrackState, index: number, nodeCount: number, is3d: boolean): void {
  const e = s.event;
  track.code.show(e?.step ?? null);
  const popped = s.popped === null ? null : String(s.popped);
  const entryT = (n: number) => (s.stackT.has(n) ? `t = ${fmt(s.stackT.get(n)!)}` : undefined);
  track.stack?.show(s.stack.map((n) => ({ label: String(n), detail: entryT(n) })), popped);
  const next = e?.step === 'box-hit' || e?.step === 'box-miss' ? e.next : null;
  track.state.show([
    [S.row.step(), e?.step ?? S.row.start()],
    [S.row.node(), s.current >= 0 ? s.current : '—'],
    ...(next !== null ? [[S.row.next(), next === nodeCount ? S.row.end() : next] as [string, string | number]] : []),
    ...(e?.step === 'visit' ? [[S.row.entry(), `${fmt(e.tLeft)} / ${fmt(e.tRight)}`] as [string, string]] : []),
    [S.row.visited(), s.entered.size],
    [S.row.boxes(), s.boxTests],
    [S.row.triangles(), s.triangleTests],
    [S.row.closest(), s.best ? `t = ${s.best.t.toFixed(3)} (#${s.best.triangle})` : '—'],
  ]);
  if (track.caption) track.caption.textContent = eventCaption(e, nodeCount, is3d);
  if (track.status) {
    track.status.textContent = s.done && s.index < index ? S.doneAt(s.length) : S.eventOf(s.index, s.length);
    track.status.classList.toggle('done', s.done);
  }
}
