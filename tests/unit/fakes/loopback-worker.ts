/**
 * A Worker stand-in that runs the real encoder Worker logic (src/workbench/worker-core.ts) in
 * this thread: what the page posts reaches the logic, and what the logic posts reaches the
 * page, each as a structured clone with its transfer list and in a later task, as between a
 * page and a Worker. Ports the Worker was given (a helper's, or the map Worker's ports to its
 * helpers) are real MessagePorts; terminating closes them, so a terminated Worker neither hears
 * nor answers, as in a browser. Work already running (one band, synchronously) runs to its end,
 * which a browser would cut short; what it sends then is lost all the same.
 */
import { PNG } from 'pngjs';
import { createEncoderWorker } from '../../../src/workbench/worker-core';
import type { WorkerReply, WorkerRequest, WorkerSetup } from '../../../src/workbench/protocol';

/** Decodes PNG files as the browser's createImageBitmap would (the Worker's own decoder needs a canvas). */
async function decodePNG(bytes: ArrayBuffer): Promise<{ width: number; height: number; rgba: Uint8Array }> {
  await Promise.resolve();
  const png = PNG.sync.read(Buffer.from(bytes));
  return { width: png.width, height: png.height, rgba: new Uint8Array(png.data) };
}

export class LoopbackWorker {
  terminated = false;
  onmessage: ((event: { data: WorkerReply }) => void) | null = null;
  onerror: ((event: ErrorEvent) => void) | null = null;
  /** Every message the page posted to this Worker, in order (their types). */
  readonly received: string[] = [];
  private readonly ports: MessagePort[] = [];
  private readonly handle = createEncoderWorker({
    post: (message, transfer = []) => {
      if (this.terminated) return;
      const clone = structuredClone(message, { transfer });
      setTimeout(() => {
        if (!this.terminated) this.onmessage?.({ data: clone });
      }, 0);
    },
    decodeImage: decodePNG,
  });

  constructor(readonly index: number) {}

  postMessage(message: WorkerRequest | WorkerSetup, transfer: Transferable[] = []): void {
    const clone = structuredClone(message, { transfer });
    if (this.terminated) return;
    this.received.push(clone.type);
    if (clone.type === 'helpers') this.ports.push(...clone.ports);
    if (clone.type === 'serve') this.ports.push(clone.port);
    setTimeout(() => {
      if (!this.terminated) this.handle(clone);
    }, 0);
  }

  terminate(): void {
    this.terminated = true;
    for (const port of this.ports) port.close();
  }
}

/** Makes LoopbackWorkers, keeping every one it made, in order (the first is the map's Worker). */
export class LoopbackWorkerFactory {
  readonly workers: LoopbackWorker[] = [];

  /** For `new EncoderClient(factory.create, …)`: the client uses postMessage, terminate, onmessage and onerror alone. */
  readonly create = (): Worker => {
    const worker = new LoopbackWorker(this.workers.length);
    this.workers.push(worker);
    return worker as unknown as Worker;
  };

  /** The Workers not terminated. */
  get live(): LoopbackWorker[] {
    return this.workers.filter((w) => !w.terminated);
  }
}
