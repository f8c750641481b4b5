/**
 * The trade-offs lab in Node: the page's default presets on the lab's
 * scenes, measured by the same code (src/core/measure) and printed as the
 * same two tables as #/lab (cells formatted by core/measure/table.ts), with
 * the page's recommendation under them. Then the frame test: one picture
 * traced in tiles by 1 worker thread and by one a core, as the page's pool
 * does in Web Workers.
 */
import os from 'node:os';
import { Worker } from 'node:worker_threads';
import type { BenchSuite, BenchTable } from '../harness';
import { prepareScene, measureConfig, type LabRow } from '../../../src/core/measure/measure';
import { configKey, configLabel, labBuild, labPresets, type LabConfig } from '../../../src/core/measure/configs';
import { LAB_TABLES, labCells, labHeader } from '../../../src/core/measure/table';
import { frameShape, recommend } from '../../../src/core/measure/recommend';
import { cameraRays } from '../../../src/core/measure/rays';
import { labScene } from '../../../src/views/lab/scenes';

const PRESETS = ['all', 'triangle-test', 'on-demand'];

/** A worker thread that runs the TypeScript tile worker through tsx (a thread does not inherit the parent's loader). */
const TILE_WORKER = `import('tsx/esm/api').then(({ register }) => { register(); return import(${JSON.stringify(new URL('../lab-tile-worker.ts', import.meta.url).href)}); })`;

function configsOf(ids: string[]): LabConfig[] {
  const out: LabConfig[] = [];
  for (const preset of labPresets().filter((p) => ids.includes(p.id))) {
    for (const c of preset.configs) if (!out.some((d) => configKey(d) === configKey(c))) out.push(c);
  }
  return out;
}

/** Times one frame traced in 8-row tiles by `count` worker threads (structures built before the clock starts). */
async function frameMs(scene: string, config: LabConfig, count: number, camera: Parameters<typeof cameraRays>[0], width: number, height: number, light: [number, number, number]): Promise<number> {
  const workers = Array.from({ length: count }, () => new Worker(TILE_WORKER, { eval: true, workerData: { scene, config } }));
  await Promise.all(workers.map((w) => new Promise<void>((resolve, reject) => { w.once('message', () => resolve()); w.once('error', reject); })));
  const bands: [number, number][] = [];
  for (let y = 0; y < height; y += 8) bands.push([y, Math.min(height, y + 8)]);
  const trace = async () => {
    let next = 0;
    await Promise.all(workers.map(async (w) => {
      while (next < bands.length) {
        const [y0, y1] = bands[next++];
        await new Promise<void>((resolve) => { w.once('message', () => resolve()); w.postMessage({ camera, width, height, y0, y1, light }); });
      }
    }));
  };
  await trace(); // warm-up: the JIT compiles the traversal in each thread
  const t0 = performance.now();
  await trace();
  const ms = performance.now() - t0;
  await Promise.all(workers.map((w) => w.terminate()));
  return ms;
}

export const labSuite: BenchSuite = {
  name: 'lab',
  description: 'The trade-offs lab\'s default presets in Node: the same tables as #/lab (cost, accuracy against the exact reference), the recommendation, and frame tracing with 1 and all worker threads',
  async run(ctx) {
    const tables: BenchTable[] = [];
    const sceneIds = ctx.quick ? ['torus-1k', 'sphere'] : ['torus-10k', 'bunny', 'sphere', 'stadium'];
    const width = ctx.quick ? 64 : 128, height = (width * 3) / 4;
    const configs = configsOf(PRESETS);
    let framed: { scene: string; camera: Parameters<typeof cameraRays>[0]; light: [number, number, number] } | null = null;
    for (const id of sceneIds) {
      const entry = labScene(id)!;
      ctx.log(`${id}: preparing (camera, rays, exact reference)`);
      const scene = prepareScene(id, entry.make(), { width, height, view: entry.view?.() });
      framed ??= { scene: id, camera: scene.camera, light: scene.light };
      const rows: LabRow[] = [];
      for (const c of configs) {
        ctx.log(`${id}: ${configLabel(c)}`);
        rows.push(measureConfig(scene, { id: configKey(c), label: configLabel(c), structure: c.structure, options: c.options }, labBuild(c.structure), { minMs: ctx.quick ? 20 : 100 }));
      }
      const notes = [
        `${entry.title.en}: ${scene.triangles.toLocaleString('en-US')} triangles, ${scene.closed ? 'closed' : 'not closed'}; ${width}x${height} primary rays from the fitted camera (${(100 * scene.hitFraction).toFixed(0)}% hit), ${scene.shadow.count} shadow rays, ${scene.random.count} random rays${scene.edge ? `, ${scene.edge.count} edge rays` : ''}. Presets: ${PRESETS.join(', ')}.`,
        ...recommend(rows, frameShape(scene)).map((r) => `${r.title.en}: ${r.text.en}`),
      ];
      for (const spec of LAB_TABLES) {
        tables.push({
          title: `${entry.title.en}: ${spec.title.en}`,
          columns: labHeader('en', spec.columns),
          rows: rows.map((r) => labCells(r, 'en', spec.columns)),
          notes: spec.id === 'accuracy' ? notes : undefined,
        });
      }
    }
    // Frame tracing across cores, as the page's pool does it.
    if (framed) {
      const cores = os.cpus().length;
      const config: LabConfig = { structure: 'bvh', options: {} };
      const fw = ctx.quick ? 96 : 256, fh = (fw * 3) / 4;
      ctx.log(`frame ${fw}x${fh}: 1 worker`);
      const one = await frameMs(framed.scene, config, 1, framed.camera, fw, fh, framed.light);
      ctx.log(`frame ${fw}x${fh}: ${cores} workers`);
      const all = await frameMs(framed.scene, config, cores, framed.camera, fw, fh, framed.light);
      tables.push({
        title: `Frame tracing in tiles (${framed.scene}, bvh, ${fw}x${fh}: shaded + cost + error map, as the page)`,
        columns: ['worker threads', 'frame ms', 'speed-up'],
        rows: [['1', one, 1], [String(cores), all, one / all]],
        notes: [`${cores} cores on this machine (os.cpus()). Each tile: a primary ray, a shadow ray and the exact reference per pixel. The speed-up is bounded by the cores the machine gives this process.`],
      });
    }
    return tables;
  },
};
