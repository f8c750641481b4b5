/**
 * The comparison off the main thread: a 2000-box scene takes seconds to build
 * by centre or median (hundreds of thousands of nodes) and 10^9 primitive tests
 * to check 100 000 rays by brute force; here the page stays alive, shows the
 * progress the worker posts, and Cancel simply ends the worker.
 */
import { KdScene2 } from '../../core/kdtree';
import { BUILD_OPTIONS, DRAWN_NODES, seededRays, traceOne, type CompareJob, type CompareMessage, type Counts } from './compare-work';
import { decodeKdTree } from './model';
import { scene2, type Scene2Name } from './scenes';

/** Rays between two counts messages: about a million primitive tests, a few a second. */
const SLICE_TESTS = 1_000_000;

const post = (message: CompareMessage) => postMessage(message);

onmessage = (event: MessageEvent<CompareJob>) => {
  try {
    run(event.data);
  } catch (error) {
    post({ type: 'error', message: (error as Error).message });
  }
};

function run(job: CompareJob): void {
  const scene = scene2(job.scene as Scene2Name, job.count, job.seed, 'sah');
  const input = scene.boxes ? { boxes: scene.boxes } : { segments: scene.segments! };
  const rays = seededRays(job.rays, job.seed);
  const slice = Math.max(1, Math.floor(SLICE_TESTS / (job.count + 32)));
  BUILD_OPTIONS.forEach((options, build) => {
    post({ type: 'building', build });
    const kd = new KdScene2(input, { ...options, dims: 2 as const });
    const stats = kd.stats();
    const tree = stats.nodes <= DRAWN_NODES ? decodeKdTree(kd.tree) : null;
    post({ type: 'built', build, sahCost: stats.sahCost, nodes: stats.nodes, leaves: stats.leaves, maxDepth: stats.maxDepth, tree });
    const counts: Counts = { rays: 0, visited: 0, tested: 0, wrong: 0 };
    for (const ray of rays) {
      traceOne(kd, ray, counts);
      if (counts.rays % slice === 0 || counts.rays === rays.length) post({ type: 'counts', build, counts });
    }
  });
  post({ type: 'done' });
}
