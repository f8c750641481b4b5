/**
 * `npm test`: every check in one command — the type check, the linter, and
 * Vitest (unit, property, extreme and e2e tests). It prints a last line
 * "N passed, M failed" summed over all of them and exits non-zero on any failure.
 * The two type checks (the whole project, and src/core alone without the DOM)
 * and the linter count as one check each.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';

interface Result { name: string; passed: number; failed: number; skipped: number }
const results: Result[] = [];
const extra = process.argv.slice(2);

function run(name: string, command: string, args: string[]): number {
  console.log(`\n=== ${name}: ${command} ${args.join(' ')}`);
  const started = Date.now();
  const child = spawnSync(command, args, { stdio: 'inherit', shell: false });
  console.log(`=== ${name} ${child.status === 0 ? 'passed' : 'FAILED'} in ${((Date.now() - started) / 1000).toFixed(1)} s`);
  return child.status ?? 1;
}

const bin = (tool: string) => `node_modules/.bin/${tool}`;

const tsc = run('typecheck', bin('tsc'), ['--noEmit', '-p', '.']);
results.push({ name: 'typecheck', passed: tsc === 0 ? 1 : 0, failed: tsc === 0 ? 0 : 1, skipped: 0 });

// The core alone, without the DOM library: a DOM global in src/core fails here.
const tscCore = run('typecheck core', bin('tsc'), ['--noEmit', '-p', 'src/core']);
results.push({ name: 'typecheck core', passed: tscCore === 0 ? 1 : 0, failed: tscCore === 0 ? 0 : 1, skipped: 0 });

const lint = run('lint', bin('eslint'), ['.']);
results.push({ name: 'lint', passed: lint === 0 ? 1 : 0, failed: lint === 0 ? 0 : 1, skipped: 0 });

mkdirSync('test-results', { recursive: true });
const report = 'test-results/vitest.json';
const vitest = run('vitest', bin('vitest'), ['run', '--reporter=default', '--reporter=json', `--outputFile.json=${report}`, ...extra]);
if (existsSync(report)) {
  const json = JSON.parse(readFileSync(report, 'utf8')) as {
    numPassedTests: number; numFailedTests: number; numPendingTests: number; numTodoTests: number;
    testResults: { status: string; assertionResults: { status: string }[] }[];
  };
  // A test file that fails to load has no failed test in it but a failed status: count it as one failure.
  const brokenFiles = json.testResults.filter((f) => f.status === 'failed' && !f.assertionResults.some((a) => a.status === 'failed')).length;
  let failed = json.numFailedTests + brokenFiles;
  if (vitest !== 0 && failed === 0) failed = 1;
  results.push({ name: 'vitest', passed: json.numPassedTests, failed, skipped: json.numPendingTests + json.numTodoTests });
} else {
  results.push({ name: 'vitest', passed: 0, failed: 1, skipped: 0 });
}

console.log('\nSummary:');
for (const r of results) console.log(`  ${r.name}: ${r.passed} passed, ${r.failed} failed${r.skipped ? `, ${r.skipped} skipped` : ''}`);
const passed = results.reduce((s, r) => s + r.passed, 0);
const failed = results.reduce((s, r) => s + r.failed, 0);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed > 0 ? 1 : 0);
