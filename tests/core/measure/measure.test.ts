/**
 * A lab row end to end on a small scene, the recommendation's rules checked
 * against the rows they were computed from, and the shared table.
 */
import { describe, expect, it } from 'vitest';
import { prepareScene, measureConfig, wrongAnswers, checkedRays, type LabRow } from '../../../src/core/measure/measure';
import { closedSphere } from '../../../src/core/measure/scenes';
import { buildConfig, configKey, configLabel, labBuild, type LabConfig } from '../../../src/core/measure/configs';
import { frameMs, frameShape, rebuildMs, recommend } from '../../../src/core/measure/recommend';
import { LAB_COLUMNS, labCells, labCsv, labHeader } from '../../../src/core/measure/table';

const scene = prepareScene('sphere', closedSphere(3), { width: 32, height: 24, randomCount: 400, edgeCount: 600 });
// maxPassMs: Infinity, so no pass is thinned to a time budget: the counts below are the whole sets', whatever the machine's speed.
const settings = { minMs: 0, buildRuns: 3, maxPassMs: Infinity };
function row(config: LabConfig): LabRow {
  return measureConfig(scene, { id: configKey(config), label: configLabel(config), structure: config.structure, options: config.options }, labBuild(config.structure), settings);
}

describe('measureConfig', () => {
  const configs: LabConfig[] = [
    { structure: 'bvh', options: {} }, { structure: 'grid', options: {} }, { structure: 'bvh-lazy', options: {} },
    { structure: 'bvh-lazy', options: { triangleTest: 'fast' } }, { structure: 'bvh-lazy', options: { eager: true } },
  ];
  const rows = configs.map(row);

  it('reports build median of at least 3 runs, memory against the scene, and three ray sets measured separately', () => {
    for (const r of rows) {
      expect(r.error).toBeNull();
      expect(r.build!.runs).toBeGreaterThanOrEqual(3);
      expect(r.build!.min).toBeLessThanOrEqual(r.build!.median);
      expect(r.build!.median).toBeLessThanOrEqual(r.build!.max);
      // A tree built on demand grows with the rays; the others are what a fresh build reports.
      if (!r.lazy) expect(r.bytes).toBe(buildConfig(scene.mesh, { structure: r.structure, options: r.options as never }).stats().bytes);
      expect(r.memoryRatio).toBeCloseTo(r.bytes / scene.sceneBytes, 12);
      expect(r.bytesPerTriangle).toBeCloseTo(r.bytes / scene.triangles, 12);
      for (const set of ['primary', 'shadow', 'random'] as const) {
        expect(r[set]!.rays).toBe(scene[set].count);
        expect(r[set]!.mrays.runs).toBeGreaterThanOrEqual(3);
        expect(r[set]!.trianglesPerRay).toBeGreaterThan(0);
      }
      expect(r.accuracy!.primary.rays).toBe(scene.primary.count);
      expect(r.accuracy!.holeRays).toBeGreaterThan(0);
    }
  });

  it('watertight structures answer exactly on this scene; the fast test leaks through edges', () => {
    const [bvh, grid, lazy, fast] = rows;
    for (const r of [bvh, grid, lazy]) expect(wrongAnswers(r), r.label).toBe(0);
    expect(fast.accuracy!.holes).toBeGreaterThan(0);
  });

  it('the on-demand row says what the view built against the full tree', () => {
    const lazy = rows[2], eager = rows[4];
    expect(lazy.lazy).not.toBeNull();
    expect(lazy.lazy!.viewNodes).toBeLessThanOrEqual(lazy.lazy!.fullNodes);
    // The full tree has the eager configuration's nodes.
    expect(lazy.lazy!.fullNodes).toBe(eager.nodes);
    expect(eager.lazy).toBeNull();
  });

  it('a build over its budget becomes a row with the reason, not a crash', () => {
    const refused = row({ structure: 'bvh-lazy', options: { maxBytes: 100 } });
    expect(refused.error).toMatch(/maxBytes/);
    expect(refused.primary).toBeNull();
    expect(labCells(refused, 'en')[1]).toMatch(/^not measured: .*maxBytes/);
  });

  it('the recommendation follows its rules on the measured rows', () => {
    const answers = new Map(recommend(rows, frameShape(scene)).map((r) => [r.question, r]));
    const frame = (r: LabRow) => frameMs(r, frameShape(scene));
    const byId = new Map(rows.map((r) => [r.id, r]));
    const min = (f: (r: LabRow) => number) => Math.min(...rows.map(f));
    expect(frame(byId.get(answers.get('static')!.pick!)!)).toBe(min(frame));
    expect(rebuildMs(byId.get(answers.get('rebuild')!.pick!)!) + frame(byId.get(answers.get('rebuild')!.pick!)!)).toBe(min((r) => rebuildMs(r) + frame(r)));
    expect(byId.get(answers.get('shadow')!.pick!)!.shadow!.mrays.median).toBe(Math.max(...rows.map((r) => r.shadow!.mrays.median)));
    const small = byId.get(answers.get('memory')!.pick!)!;
    expect(frame(small)).toBeLessThanOrEqual(2 * min(frame));
    for (const r of rows) if (frame(r) <= 2 * min(frame)) expect(small.bytes).toBeLessThanOrEqual(r.bytes);
    const exact = byId.get(answers.get('exact')!.pick!)!;
    expect(wrongAnswers(exact)).toBe(0);
    for (const r of rows) if (wrongAnswers(r) === 0) expect(frame(exact)).toBeLessThanOrEqual(frame(r));
    // Each answer states its numbers.
    expect(answers.get('exact')!.text.en).toContain(String(checkedRays(exact).toLocaleString('en-US')));
    for (const r of answers.values()) expect(r.text.ru.length).toBeGreaterThan(20);
  });

  it('the table has one cell a column in both languages, and the CSV one line a row', () => {
    expect(labHeader('en')).toHaveLength(LAB_COLUMNS.length);
    expect(labHeader('ru')).toHaveLength(LAB_COLUMNS.length);
    for (const r of rows) expect(labCells(r, 'ru')).toHaveLength(LAB_COLUMNS.length);
    const csv = labCsv(rows).trim().split('\n');
    expect(csv).toHaveLength(rows.length + 1);
    expect(csv[0].split(',')).toEqual([...LAB_COLUMNS.map((c) => c.key), 'error']);
  });
});
