/**
 * Runs a piece of TypeScript in a child Node process with a small heap and a
 * time limit, so a test can try a scene that once aborted Node or ran for
 * minutes, and still report a failure instead of taking the test runner down.
 *
 * The script is written to a temporary file inside the repository (so its
 * relative imports of `src/` resolve) and run with tsx. It should print one
 * JSON line with `report(value)`; the helper returns that value, or says how
 * the process died (exit code, signal, time-out, out of memory).
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';

export interface IsolatedResult<T> {
  /** What the script passed to report(), or undefined if it never did. */
  value: T | undefined;
  /** 'ok' when the script exited 0 after reporting. */
  outcome: 'ok' | 'exit' | 'timeout' | 'oom' | 'signal';
  status: number | null;
  stderr: string;
  ms: number;
}

const ROOT = resolve(import.meta.dirname, '../..');

/**
 * `body` is the script's text. It may `import` from '../../src/...'-style
 * paths relative to `tests/helpers/` written as `@src/...` (replaced by an
 * absolute path), and calls `report(value)` once.
 */
export function runIsolated<T>(body: string, { heapMb = 256, timeoutMs = 60_000 } = {}): IsolatedResult<T> {
  const dir = mkdtempSync(join(ROOT, 'tests', 'helpers', '.isolated-'));
  const file = join(dir, 'script.ts');
  const src = body.replaceAll('@src/', `${join(ROOT, 'src')}/`);
  writeFileSync(file, `const report = (v: unknown) => { console.log('@@REPORT ' + JSON.stringify(v)); };\n${src}\n`);
  const started = Date.now();
  try {
    const child = spawnSync(process.execPath, [`--max-old-space-size=${heapMb}`, '--import', 'tsx', file], {
      cwd: ROOT, encoding: 'utf8', timeout: timeoutMs, killSignal: 'SIGKILL', maxBuffer: 16 << 20,
    });
    const ms = Date.now() - started;
    const line = (child.stdout ?? '').split('\n').find((l) => l.startsWith('@@REPORT '));
    const value = line === undefined ? undefined : JSON.parse(line.slice('@@REPORT '.length)) as T;
    const stderr = child.stderr ?? '';
    let outcome: IsolatedResult<T>['outcome'] = 'ok';
    if (child.error && (child.error as NodeJS.ErrnoException).code === 'ETIMEDOUT') outcome = 'timeout';
    else if (/heap out of memory|Allocation failed|invalid (table|array) size|Invalid typed array length/i.test(stderr)) outcome = 'oom';
    else if (child.signal) outcome = 'signal';
    else if (child.status !== 0 || value === undefined) outcome = 'exit';
    return { value, outcome, status: child.status, stderr, ms };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/**
 * The usual shape of such a script: build and query inside try/catch and report
 * either the answer or the error's name and message.
 */
export const catchToReport = `
function attempt(f: () => unknown) {
  try { report({ ok: true, value: f() }); }
  catch (e) { const err = e as Error; report({ ok: false, name: err.name, message: err.message }); }
}
`;
