/**
 * Offline use, loaded after the first frame: registers the lesson's service worker
 * (src/offline/sw.ts; a no-op in `npm run dev`), keeps what this page fetched before the worker
 * controlled it (the first visit's own files), and runs the offline control (src/ui/offline-panel.ts):
 * the rest of the lesson, downloaded by the page with its progress and its Cancel, each file put
 * in the lesson's cache once it is whole. A new version waits until every tab of the lesson is
 * closed, so nothing reloads under a student.
 */
import { PhrasedError, phraseOf, type Phrase } from '../i18n/phrase';
import { DOWNLOAD_HEADER, LESSON_CACHE, stillToFetch, type LessonFile } from '../offline/lesson-files';
import { OfflinePanel } from '../ui/offline-panel';
import type { PageStatus } from '../ui/page-status';

/** Files downloaded at once: enough to fill a slow link, few enough for the page to stay responsive. */
const LANES = 3;

/** The controller's list of the lesson's files, or null where it cannot answer. */
function lessonFiles(worker: ServiceWorker): Promise<LessonFile[] | null> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = (event: MessageEvent<{ files: LessonFile[] | null }>) =>
      resolve(Array.isArray(event.data?.files) ? event.data.files : null);
    worker.postMessage({ type: 'lesson-files' }, [channel.port2]);
  });
}

/**
 * Fetches one file past the service worker and keeps it once it is whole; `onBytes` is told of
 * each piece. `mode` 'no-cache' asks the server whether a copy in the HTTP cache is current;
 * 'force-cache' takes the copy this very page fetched, where the browser kept one.
 */
async function keepFile(
  cache: Cache,
  file: LessonFile,
  mode: RequestCache,
  signal: AbortSignal,
  onBytes: (bytes: number) => void,
): Promise<void> {
  const response = await fetch(file.url, { signal, cache: mode, credentials: 'same-origin', headers: { [DOWNLOAD_HEADER]: '1' } });
  if (!response.ok || !response.body)
    throw new PhrasedError({
      key: 'page.assetFailed',
      vars: { name: new URL(file.url).pathname.split('/').pop() ?? file.url, status: response.status },
    });
  const reader = response.body.getReader();
  const pieces: Uint8Array[] = [];
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    pieces.push(value);
    onBytes(value.byteLength);
  }
  // Only the type goes with it: the body is whole and decoded, whatever the server's length and encoding said.
  const type = response.headers.get('Content-Type') ?? '';
  await cache.put(file.key, new Response(new Blob(pieces as BlobPart[], { type }), { status: 200, headers: { 'Content-Type': type } }));
}

/** Keeps `files`, `LANES` at a time; stops at the first failure or when `signal` aborts. */
async function keepAll(
  files: readonly LessonFile[],
  mode: RequestCache,
  signal: AbortSignal,
  onBytes: (bytes: number) => void,
): Promise<void> {
  const cache = await caches.open(LESSON_CACHE);
  const queue = [...files];
  const lane = async () => {
    for (let file = queue.shift(); file && !signal.aborted; file = queue.shift()) await keepFile(cache, file, mode, signal, onBytes);
  };
  await Promise.all(Array.from({ length: LANES }, lane));
}

/** The lesson's files this page fetched before a service worker controlled it (resource timing: the document's own requests). */
function fetchedByThisPage(): Set<string> {
  const urls = performance.getEntriesByType('resource').map((entry) => {
    const url = new URL(entry.name);
    return `${url.origin}${url.pathname}`;
  });
  return new Set(urls);
}

class OfflineControl {
  private readonly panel = new OfflinePanel({ onStart: () => void this.downloadRest(), onCancel: () => this.stop?.abort() });
  private stop: AbortController | null = null;

  constructor(private readonly worker: ServiceWorker) {}

  /** Keeps what the page fetched before the worker was there (quietly), then offers the rest. */
  async start(controlledFromStart: boolean): Promise<void> {
    if (!controlledFromStart) {
      const files = await lessonFiles(this.worker);
      const fetched = fetchedByThisPage();
      // Quiet: a failure only means the file is kept the next time it is used.
      if (files)
        await keepAll(
          files.filter((file) => !file.cached && fetched.has(file.url)),
          'force-cache',
          new AbortController().signal,
          () => {},
        ).catch(() => {});
    }
    await this.offer();
  }

  private async offer(ended?: { kind: 'stopped' } | { kind: 'failed'; reason: Phrase }): Promise<void> {
    const files = await lessonFiles(this.worker);
    if (!files) return;
    const missing = stillToFetch(files).bytes;
    const total = files.reduce((sum, file) => sum + file.bytes, 0);
    if (missing === 0) this.panel.show({ kind: 'done', total });
    else if (ended) this.panel.show({ ...ended, missing });
    else this.panel.show({ kind: 'offer', missing });
  }

  private async downloadRest(): Promise<void> {
    if (this.stop) return;
    const stop = (this.stop = new AbortController());
    const files = await lessonFiles(this.worker);
    if (!files) return;
    const rest = stillToFetch(files);
    let done = 0;
    this.panel.show({ kind: 'working', done, total: rest.bytes });
    let ended: Parameters<OfflineControl['offer']>[0];
    try {
      await keepAll(rest.files, 'no-cache', stop.signal, (bytes) => {
        done += bytes;
        this.panel.show({ kind: 'working', done, total: rest.bytes });
      });
      if (stop.signal.aborted) ended = { kind: 'stopped' };
    } catch (error) {
      stop.abort(); // the other lanes stop too
      ended =
        error instanceof DOMException && error.name === 'AbortError' ? { kind: 'stopped' } : { kind: 'failed', reason: phraseOf(error) };
    } finally {
      this.stop = null;
    }
    await this.offer(ended);
  }
}

/** Registers the service worker and, once it controls the page, shows the offline control. */
export function startOffline(status: PageStatus): void {
  if (!('serviceWorker' in navigator)) return;
  const controlledFromStart = navigator.serviceWorker.controller !== null;
  void import('virtual:pwa-register').then(({ registerSW }) =>
    registerSW({
      immediate: true,
      onNeedRefresh: () => status.add({ kind: 'info', phrase: { key: 'page.newVersion' } }),
      // Offline use is an extra (private windows and some browsers refuse service workers): say so quietly.
      onRegisterError: (error: unknown) =>
        console.info(`The lesson will not work offline: ${error instanceof Error ? error.message : String(error)}`),
    }),
  );
  // The first visit is controlled once the worker has installed the first view's files (it claims the page).
  const controller = new Promise<ServiceWorker>((resolve) => {
    const now = navigator.serviceWorker.controller;
    if (now) return resolve(now);
    const claimed = () => {
      const worker = navigator.serviceWorker.controller;
      if (!worker) return;
      navigator.serviceWorker.removeEventListener('controllerchange', claimed);
      resolve(worker);
    };
    navigator.serviceWorker.addEventListener('controllerchange', claimed);
  });
  void controller.then((worker) => new OfflineControl(worker).start(controlledFromStart));
}
