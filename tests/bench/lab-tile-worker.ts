/**
 * A worker thread of the lab suite's frame test: builds one configuration on
 * one lab scene, then traces the tiles it is sent (core/measure/frame.ts, the
 * page's own tile code) and answers each with its row range.
 */
import { parentPort, workerData } from 'node:worker_threads';
import { buildConfig, type LabConfig } from '../../src/core/measure/configs';
import { ExactReference } from '../../src/core/measure/reference';
import { traceTile, type TileRequest } from '../../src/core/measure/frame';
import { labScene } from '../../src/views/lab/scenes';

const { scene, config } = workerData as { scene: string; config: LabConfig };
const mesh = labScene(scene)!.make();
const acc = buildConfig(mesh, config);
const reference = new ExactReference(mesh);
parentPort!.on('message', (req: TileRequest) => {
  const tile = traceTile(acc, reference, mesh, req);
  parentPort!.postMessage({ y0: tile.y0, y1: tile.y1 });
});
parentPort!.postMessage('ready');
