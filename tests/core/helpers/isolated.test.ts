import { describe, expect, it } from 'vitest';
import { catchToReport, runIsolated } from '../../helpers/isolated';

describe('runIsolated (the child-process harness of the extreme tests)', () => {
  it('returns what the script reports, with imports from src', () => {
    const r = runIsolated<{ ok: boolean; value: number }>(`
      import { mortonEncode2 } from '@src/core/zorder/morton';
      ${catchToReport}
      attempt(() => mortonEncode2(2, 3));
    `);
    expect(r.outcome).toBe('ok');
    expect(r.value).toEqual({ ok: true, value: 14 });
  });

  it('tells a heap overflow from a normal exit', () => {
    const r = runIsolated(`const keep: number[][] = []; for (;;) keep.push(new Array(1e6).fill(1));`, { heapMb: 64, timeoutMs: 30_000 });
    expect(r.outcome).toBe('oom');
  });

  it('stops a script that runs past its time limit', () => {
    const r = runIsolated(`for (;;) {}`, { timeoutMs: 3000 });
    expect(r.outcome).toBe('timeout');
  });
});
