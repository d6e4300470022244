/** One thread of scripts/lib/encode-pool.ts: encodes the bands it is sent, one at a time. */
import { parentPort } from 'node:worker_threads';
import { encodeBand, planBands } from '../../src/texture/encode-rows';
import type { BandTask } from './encode-pool';

if (!parentPort) throw new Error('encode-pool-worker runs as a worker thread.');
const port = parentPort;
port.on('message', (task: BandTask) => {
  const plan = planBands(task.width, task.height, { mips: task.mips, bandRows: task.bandRows });
  const [y0, y1] = plan.bands[task.band];
  let last = 0;
  const result = encodeBand(plan, task.band, task.normals.subarray(3 * task.width * y0, 3 * task.width * y1), {
    format: task.format,
    quality: task.quality,
    objective: task.objective,
    onProgress: (fraction) => {
      if (fraction - last >= 0.25) {
        last = fraction;
        port.postMessage({ type: 'progress', band: task.band, fraction });
      }
    },
  });
  port.postMessage({ type: 'done', result }, [...result.levels.map((l) => l.buffer as ArrayBuffer), result.next.buffer as ArrayBuffer]);
});
