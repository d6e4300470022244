/**
 * Toksvig's kept-length textures for the renderer (TextureSource.normalLength), made off the page's
 * thread by src/workbench/length-worker.ts, one per RGBA8 map, when a pass first reads one. Until
 * it comes, the frame waits (null), and its arrival asks for a frame. Where the Worker cannot be
 * started, fails, dies, cannot read the message or has not answered in a minute, the texture is
 * made here instead, on the page's thread, as before: slower for a big map, never missing.
 */
import type { DDSImage } from '../texture/containers/dds';
import { normalLengthMap, type LengthImage } from '../texture/normals/length-map';
import type { LengthReply, LengthRequest } from '../workbench/length-worker';

type Entry = { made: LengthImage } | { making: number } | { failed: true };

export class KeptLengths {
  private worker: Worker | null = null;
  private readonly entries = new WeakMap<DDSImage, Entry>();
  private readonly waiting = new Map<number, DDSImage>();
  private next = 0;
  /** How many were made in the Worker and on the page's thread (the tests read it). */
  readonly counts = { worker: 0, page: 0 };
  /** Who waits for the next texture to come (whenMade). */
  private listeners: Array<() => void> = [];

  constructor(
    /** A texture came: ask for a frame. */
    private readonly onMade: () => void,
    private readonly start: () => Worker = () =>
      new Worker(new URL('../workbench/length-worker.ts', import.meta.url), { type: 'module', name: 'kept-length' }),
    /** How long a texture may take in the Worker before the page gives up on it (a 4096² map: about 3 s here). */
    private readonly limitMs = 60_000,
  ) {}

  /** The kept-length texture of `map` (the RGBA8 map); null while the Worker makes it. */
  of(map: DDSImage): LengthImage | null {
    const entry = this.entries.get(map);
    if (entry && 'made' in entry) return entry.made;
    if (entry && 'making' in entry) return null;
    if (entry || !this.send(map)) return this.onPage(map);
    return null;
  }

  /** Settles once `map`'s texture is made, for a reading of the scene that draws it off screen (which does not wait). */
  async whenMade(map: DDSImage): Promise<void> {
    while (this.of(map) === null) await new Promise<void>((resolve) => this.listeners.push(resolve));
  }

  private came(): void {
    const listeners = this.listeners;
    this.listeners = [];
    for (const listener of listeners) listener();
    this.onMade();
  }

  private onPage(map: DDSImage): LengthImage {
    const made = normalLengthMap(map);
    this.counts.page++;
    this.entries.set(map, { made });
    return made;
  }

  /** Sends `map` to the Worker; false where there is none to send it to. */
  private send(map: DDSImage): boolean {
    try {
      this.worker ??= this.listen(this.start());
    } catch {
      return false;
    }
    const id = ++this.next;
    // Only level 0 is read: a copy of its texels moves (a level read from a file is a view of the
    // whole file, which a plain post would copy whole); the other levels go as their sizes.
    const top = map.levels[0].data.slice();
    const levels = map.levels.map((level, i) => ({ width: level.width, height: level.height, data: i === 0 ? top : new Uint8Array(0) }));
    this.worker.postMessage({ id, map: { ...map, levels } } satisfies LengthRequest, [top.buffer]);
    this.entries.set(map, { making: id });
    this.waiting.set(id, map);
    const worker = this.worker;
    setTimeout(() => {
      if (this.waiting.has(id)) this.abandon(worker);
    }, this.limitMs);
    return true;
  }

  /** Gives up on `worker` (if it is still the one): whatever it was making is made here when next asked for. */
  private abandon(worker: Worker): void {
    if (this.worker !== worker) return;
    for (const map of this.waiting.values()) this.entries.set(map, { failed: true });
    this.waiting.clear();
    worker.terminate();
    this.worker = null;
    this.came();
  }

  private listen(worker: Worker): Worker {
    worker.onmessage = (event: MessageEvent<LengthReply>) => {
      const reply = event.data;
      const map = this.waiting.get(reply.id);
      if (!map) return;
      this.waiting.delete(reply.id);
      if ('image' in reply) {
        this.entries.set(map, { made: reply.image });
        this.counts.worker++;
      } else this.entries.set(map, { failed: true }); // made on the page's thread when next asked for
      this.came();
    };
    worker.onerror = (event) => {
      event.preventDefault(); // said here by what follows: the page makes it itself
      this.abandon(worker);
    };
    worker.onmessageerror = () => this.abandon(worker);
    return worker;
  }
}
