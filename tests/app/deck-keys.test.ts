import { describe, expect, it } from 'vitest';
import { EVENT_KINDS, enterDeck, keyOf, type EventKind } from '../../src/views/kit/events';

/** The deck's own letters: S the presenter window, N the notes, C class mode (src/app/lessons/deck.ts). */
const DECK_LETTERS = ['s', 'n', 'c'];

describe('jump keys inside the deck', () => {
  const kinds = Object.keys(EVENT_KINDS) as EventKind[];

  it('outside a deck every kind jumps with its own letter', () => {
    expect(kinds.map(keyOf)).toEqual(kinds.map((k) => EVENT_KINDS[k].key));
  });

  it('inside a deck no jump takes S, N or C, the letters stay one a kind, and leaving restores them', () => {
    const leave = enterDeck();
    const inDeck = kinds.map(keyOf);
    expect(inDeck.filter((k) => DECK_LETTERS.includes(k))).toEqual([]);
    expect(new Set(inDeck).size).toBe(kinds.length);
    expect([keyOf('node'), keyOf('split'), keyOf('cell')]).toEqual(['e', 't', 'g']);
    // Two deck pages alive at once (the next made before the last is gone): still the deck's letters.
    const next = enterDeck();
    leave();
    leave();
    expect(keyOf('split')).toBe('t');
    next();
    expect(kinds.map(keyOf)).toEqual(kinds.map((k) => EVENT_KINDS[k].key));
  });
});
