/**
 * A Worker stand-in driven by the test: it records what the page posts and lets the test answer,
 * send progress, or make the Worker die, one step at a time.
 *
 * Messages go through structuredClone with the transfer list, as postMessage does in a browser
 * (HTML §9.4.3, StructuredSerializeWithTransfer): a transferred ArrayBuffer is detached on the
 * sender's side (byteLength 0), so code that reuses a buffer it gave away fails here as it would
 * in the page. A terminated Worker delivers nothing more, as in a browser.
 */

/** What a page sees of an error event: enough for `worker.onerror` handlers. */
export interface FakeErrorEvent {
  readonly type: 'error';
  readonly message: string;
  defaultPrevented: boolean;
  preventDefault(): void;
}

export class FakeWorker {
  /** Every message posted to the Worker, as the Worker received it (a structured clone). */
  readonly received: unknown[] = [];
  terminated = false;
  /** Error events dispatched, to check that the page called preventDefault. */
  readonly errorEvents: FakeErrorEvent[] = [];
  onmessage: ((event: { data: unknown }) => void) | null = null;
  onerror: ((event: FakeErrorEvent) => void) | null = null;

  constructor(readonly index: number) {}

  postMessage(message: unknown, transfer: Transferable[] = []): void {
    // Transfer even to a terminated Worker: the browser detaches the buffers all the same.
    const clone = structuredClone(message, { transfer });
    if (!this.terminated) this.received.push(clone);
  }

  terminate(): void {
    this.terminated = true;
  }

  /** The last message posted, typed by the test's protocol. */
  last<T>(): T {
    const message = this.received[this.received.length - 1];
    if (message === undefined) throw new Error(`Worker ${this.index} has received nothing.`);
    return message as T;
  }

  /** Sends `data` to the page as the Worker would (cloned; buffers in `transfer` move). */
  reply(data: unknown, transfer: Transferable[] = []): void {
    if (this.terminated) return;
    this.onmessage?.({ data: structuredClone(data, { transfer }) });
  }

  /** The Worker dies: an uncaught error in its script, as the page's error event reports it. */
  crash(message = 'Uncaught RangeError: Array buffer allocation failed'): FakeErrorEvent {
    const event: FakeErrorEvent = {
      type: 'error',
      message,
      defaultPrevented: false,
      preventDefault() {
        this.defaultPrevented = true;
      },
    };
    this.errorEvents.push(event);
    if (!this.terminated) this.onerror?.(event);
    return event;
  }
}

/** Makes FakeWorkers for the code under test and keeps every one it made, in order. */
export class FakeWorkerFactory {
  readonly workers: FakeWorker[] = [];

  /**
   * For `new EncoderClient(factory.create)`. The one cast of this module: the client uses only
   * postMessage, terminate, onmessage and onerror, which FakeWorker has with the same shapes;
   * the rest of the Worker interface (addEventListener, …) is not needed here.
   */
  readonly create = (): Worker => {
    const worker = new FakeWorker(this.workers.length);
    this.workers.push(worker);
    return worker as unknown as Worker;
  };

  /** The Worker made most recently. */
  get current(): FakeWorker {
    const worker = this.workers[this.workers.length - 1];
    if (!worker) throw new Error('No Worker was created.');
    return worker;
  }
}
