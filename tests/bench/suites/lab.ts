/**
 * The trade-offs lab in Node: the page's default presets on the lab's
 * scenes, measured by the same code (src/core/measure) and printed as the
 * same two tables as #/lab (cells formatted by core/measure/table.ts), with
 * the page's recommendation under them. Then the frame test: one picture
 * traced in tiles by 1 worker thread and by one a core, with the page's own
 * tile pool (src/views/kit/tile-pool.ts) on Node threads.
 */
import os from 'node:os';
import { formatNumber, type BenchContext, type BenchSuite, type BenchTable } from '../harness';
import { TilePool } from '../../../src/views/kit/tile-pool';
import { nodeTilePort } from '../tile-threads';
import { median, mraysOf, timingOf, type Timing } from '../../../src/core/measure/stats';
import type { Vec3 } from '../../../src/core/types';
import { prepareScene, measureConfig, type LabRow } from '../../../src/core/measure/measure';
import { configKey, configLabel, labBuild, labPresets, type LabConfig } from '../../../src/core/measure/configs';
import { LAB_TABLES, labCells, labHeader } from '../../../src/core/measure/table';
import { frameShape, recommend } from '../../../src/core/measure/recommend';
import { defaultLight, fitCamera, type Camera } from '../../../src/core/measure/rays';
import { traceHits } from '../../../src/core/measure/frame';
import { meshBounds } from '../../../src/core/geometry/mesh';
import { BVH } from '../../../src/core/bvh';
import { labScene } from '../../../src/views/lab/scenes';
import { coreCheck } from '../core-check';

const PRESETS = ['all', 'triangle-test', 'on-demand'];

function configsOf(ids: string[]): LabConfig[] {
  const out: LabConfig[] = [];
  for (const preset of labPresets().filter((p) => ids.includes(p.id))) {
    for (const c of preset.configs) if (!out.some((d) => configKey(d) === configKey(c))) out.push(c);
  }
  return out;
}

/**
 * Frames traced by the page's tile pool on 1 worker thread and on `all`, the first hits
 * alone (the "20 fps" widget's work) and the lab's three pictures. The two alternate frame
 * by frame after a warm-up frame each: this machine's cores change speed over seconds (a
 * cloud VM's vCPUs share their host with other work), so one after the other would measure
 * the host's mood; alternated, a pair of frames a moment apart meets the same. The speed-up
 * is the median of the pairs' ratios.
 */
async function frameTimes(pool: TilePool, all: number, config: LabConfig, camera: Camera, width: number, height: number, light: Vec3, runs: number) {
  // The lone worker is each of the pool's in turn: the threads may sit on cores of different speed.
  let lone = 0;
  const firstOf = (count: number) => (count === 1 ? lone++ % all : 0);
  const hitsFrame = async (count: number) => (await pool.traceHits(config, camera, width, height, { workers: count, firstWorker: firstOf(count) }))!.wallMs;
  const labFrame = async (count: number) => {
    const first = firstOf(count), t0 = performance.now();
    await pool.traceLab(config, camera, width, height, light, () => undefined, 8, count, first);
    return performance.now() - t0;
  };
  const measure = async (frame: (count: number) => Promise<number>) => {
    await frame(1); await frame(all);
    const one: number[] = [], many: number[] = [], ratios: number[] = [];
    for (let run = 0; run < runs; run++) {
      // Which goes first alternates too, so neither always follows the other.
      let oneMs: number, manyMs: number;
      if (run % 2 === 0) { oneMs = await frame(1); manyMs = await frame(all); } else { manyMs = await frame(all); oneMs = await frame(1); }
      one.push(oneMs); many.push(manyMs); ratios.push(oneMs / manyMs);
    }
    return { one: timingOf(one), many: timingOf(many), speedUp: median(ratios) };
  };
  return { hits: await measure(hitsFrame), lab: await measure(labFrame) };
}

/** The frame test: 1 worker thread against one a core, first hits and lab pictures, on one lab scene. */
async function frameTable(ctx: BenchContext, scene: string, camera: Camera, light: Vec3): Promise<BenchTable> {
  const cores = os.cpus().length;
  const config: LabConfig = { structure: 'bvh', options: {} };
  const fw = ctx.quick ? 96 : 256, fh = (fw * 3) / 4;
  const runs = ctx.quick ? 2 : 9;
  const pool = new TilePool({ size: cores, shared: true, spawn: nodeTilePort });
  try {
    pool.useScene(scene, labScene(scene)!.make());
    const { buildMs, sharedTree } = await pool.prepare(config);
    ctx.log(`frame ${fw}x${fh}: 1 worker and ${cores}, alternating`);
    const { hits, lab } = await frameTimes(pool, cores, config, camera, fw, fh, light, runs);
    const rays = fw * fh;
    const cell = (x: Timing) => `${formatNumber(x.median)} (${formatNumber(x.min)}-${formatNumber(x.max)})`;
    return {
      title: `Frame tracing in tiles (${scene}, bvh, ${fw}x${fh}), the page's tile pool on worker threads`,
      columns: ['worker threads', 'first hits: frame ms', 'Mrays/s', 'speed-up', 'lab pictures: frame ms', 'speed-up'],
      rows: [
        ['1', cell(hits.one), mraysOf(rays, hits.one).median, 1, cell(lab.one), 1],
        [String(cores), cell(hits.many), mraysOf(rays, hits.many).median, hits.speedUp, cell(lab.many), lab.speedUp],
      ],
      notes: [
        `${cores} cores on this machine (os.cpus()). Median of ${runs} frames after a warm-up frame (fastest-slowest in brackets), by the page's clock: from the first band sent to the last one back. The 1-worker and the ${cores}-worker frames alternate, the lone worker each of the ${cores} in turn; speed-up: the median of the ratios of the ${runs} pairs.`,
        `The mesh and the BVH in shared memory: built once in ${formatNumber(buildMs)} ms in one thread${sharedTree ? ', the others read the same bytes' : ''}. First hits: one primary ray a pixel, nothing else, in bands of 8 rows that the workers claim from a shared Atomics counter; lab pictures: a primary ray, a shadow ray and the exact reference a pixel, in bands of 8 rows handed out by the page.`,
        'The speed-up is bounded by the cores the machine gives this process: other work on the machine shows here.',
      ],
    };
  } finally {
    pool.dispose();
  }
}

/**
 * `npm run bench -- frames`: the frame test alone (the lab suite ends with it), on the 10k
 * torus knot (1k with --quick) from the lab's fitted camera (a third of the rays hit).
 */
export const framesSuite: BenchSuite = {
  name: 'frames',
  description: 'Frame tracing in tiles across worker threads (the page\'s tile pool): 1 worker against one a core, the speed-up',
  async run(ctx) {
    const scene = ctx.quick ? 'torus-1k' : 'torus-10k';
    const mesh = labScene(scene)!.make();
    const bounds = meshBounds(mesh);
    const probe = new BVH(mesh);
    const triangle = new Int32Array(48 * 36), t = new Float64Array(48 * 36);
    const { camera } = fitCamera(bounds, (c) => traceHits(probe, c, 48, 36, 0, 36, triangle, t) / (48 * 36));
    const frames = await frameTable(ctx, scene, camera, defaultLight(bounds));
    ctx.log('core check: three loops, one thread alone and two at once');
    const check = await coreCheck(ctx.quick ? 1 : 3);
    const cores: BenchTable = {
      title: 'Do two threads get two cores? Three loops without tracing, one worker thread alone and two at once (each its own clock)',
      columns: ['loop', 'one thread ms', 'two at once: slower thread ms', 'two threads / one (1 = two cores\' worth)'],
      rows: check.map((c) => [c.loop, c.aloneMs, c.togetherMs, c.togetherMs / c.aloneMs]),
      notes: [
        'chain: one dependent multiply-add (latency-bound); independent: eight independent integer chains (throughput-bound); branchy: unpredictable branches over a table, as a traversal has. Best of the runs.',
        'A ratio near 1 for chain but near 2 for the other two means the two "cores" share one core\'s execution units (hyperthreads), which no tracer can get past; near 2 for all three means other work on the machine.',
      ],
    };
    return [frames, cores];
  },
};

export const labSuite: BenchSuite = {
  name: 'lab',
  description: 'The trade-offs lab\'s default presets in Node: the same tables as #/lab (cost, accuracy against the exact reference), the recommendation, and frame tracing with 1 and all worker threads',
  async run(ctx) {
    const tables: BenchTable[] = [];
    const sceneIds = ctx.quick ? ['torus-1k', 'sphere'] : ['torus-10k', 'bunny', 'sphere', 'stadium'];
    const width = ctx.quick ? 64 : 128, height = (width * 3) / 4;
    const configs = configsOf(PRESETS);
    let framed: { scene: string; camera: Camera; light: [number, number, number] } | null = null;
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
    // Frame tracing across cores, with the page's own pool (Node threads in place of Web Workers).
    if (framed) tables.push(await frameTable(ctx, framed.scene, framed.camera, framed.light));
    return tables;
  },
};

/**
 * `npm run bench -- lab-all`: how long the lab's "all structures" preset takes,
 * scene by scene, as a teacher waits for it: preparing the scene (camera, ray
 * sets, the exact reference) and then measuring every structure at its
 * defaults, one after another as the lab's worker does, at the lab's default
 * 128x96 picture. The issue's target: the table within a minute.
 */
export const labAllSuite: BenchSuite = {
  name: 'lab-all',
  description: 'the lab\'s "all structures" preset, timed as a teacher waits for it: scene preparation and every structure measured',
  run(ctx) {
    const all = labPresets()[0];
    const sceneIds = ctx.quick ? ['bunny'] : ['bunny', 'teapot', 'torus-10k', 'torus-100k'];
    const rows: (string | number)[][] = [];
    for (const id of sceneIds) {
      const entry = labScene(id)!;
      ctx.log(`${id}: all structures`);
      const t0 = performance.now();
      const scene = prepareScene(id, entry.make(), { width: 128, height: 96, view: entry.view?.() });
      const t1 = performance.now();
      for (const c of all.configs) {
        measureConfig(scene, { id: configKey(c), label: configLabel(c), structure: c.structure, options: c.options }, labBuild(c.structure));
      }
      const t2 = performance.now();
      rows.push([entry.title.en, scene.triangles, (t1 - t0) / 1000, (t2 - t1) / 1000, (t2 - t0) / 1000, t2 - t0 <= 60_000 ? 'yes' : 'no']);
    }
    return [{
      title: `The "${all.title.en}" preset (${all.configs.length} configurations), 128x96, one thread`,
      columns: ['scene', 'triangles', 'prepare s', 'measure s', 'total s', 'within a minute'],
      rows,
      notes: ['The same functions the lab\'s worker runs (prepareScene, measureConfig), in one thread as the worker measures; the pictures come after the table.'],
    }];
  },
};
