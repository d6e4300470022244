/**
 * The page's side of the Basis Worker (basis-worker.ts): one encode at a time, its stages as
 * they come, the file at the end. basis_universal blocks its Worker for the whole encode, so
 * cancel terminates the Worker (the pending encode rejects with EncodeCancelled) and the next
 * encode starts a fresh one, which loads the encoder again (from the browser's cache). A Worker
 * that cannot load the encoder, or dies, rejects with a PhrasedError the page says in its own
 * language.
 */
import { PhrasedError } from '../i18n/phrase';
import { EncodeCancelled } from '../texture/encode-cancelled';
import type { BasisCodec } from './basis-encode';
import type { BasisReply, BasisRequest } from './protocol';

export type BasisStage = Extract<BasisReply, { type: 'basis-stage' }>['stage'];

export interface BasisEncoded {
  file: Uint8Array;
  /** The encode alone, every level, in the Worker (the load not counted). */
  encodeMs: number;
}

export class BasisClient {
  private worker: Worker | null = null;
  private pending: { reject: (error: Error) => void } | null = null;

  constructor(private readonly createWorker: () => Worker) {}

  /** Whether an encode is running. */
  get busy(): boolean {
    return this.pending !== null;
  }

  /** `rgba`'s KTX2 in `codec` (a copy of its bytes goes to the Worker); `onStage` as it passes each. */
  encode(rgba: Uint8Array, width: number, height: number, codec: BasisCodec, onStage: (stage: BasisStage) => void): Promise<BasisEncoded> {
    this.cancel();
    const worker = (this.worker = this.createWorker());
    return new Promise<BasisEncoded>((resolve, reject) => {
      const pending = { reject };
      this.pending = pending;
      const settle = () => {
        if (this.pending === pending) this.pending = null;
      };
      worker.onmessage = (event: MessageEvent<BasisReply>) => {
        const reply = event.data;
        if (this.pending !== pending) return;
        if (reply.type === 'basis-stage') return onStage(reply.stage);
        settle();
        if (reply.type === 'basis-done') resolve({ file: new Uint8Array(reply.file), encodeMs: reply.encodeMs });
        else
          reject(
            new PhrasedError({
              key: reply.loading ? 'workbench.basis.loadFailed' : 'workbench.basis.failed',
              vars: { codec: codec.toUpperCase(), reason: reply.message },
            }),
          );
      };
      worker.onerror = (event: ErrorEvent) => {
        event.preventDefault();
        if (this.pending !== pending) return;
        settle();
        this.stopWorker();
        reject(new PhrasedError({ key: 'workbench.basis.loadFailed', vars: { codec: codec.toUpperCase(), reason: event.message || '—' } }));
      };
      const bytes = rgba.slice().buffer;
      worker.postMessage({ type: 'basis-encode', rgba: bytes, width, height, codec } satisfies BasisRequest, [bytes]);
    });
  }

  /** Stops the encode running, if any: its Worker is terminated; the next encode starts another. */
  cancel(): void {
    const pending = this.pending;
    this.pending = null;
    this.stopWorker();
    pending?.reject(new EncodeCancelled('Cancelled.'));
  }

  private stopWorker(): void {
    this.worker?.terminate();
    this.worker = null;
  }
}
