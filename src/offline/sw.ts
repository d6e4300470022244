/**
 * The lesson's service worker (built by vite-plugin-pwa, which writes the list of the built
 * site's files into `self.__WB_MANIFEST`; registered from src/app/offline.ts). It installs only
 * the first view's files (src/offline/first-view.ts); every other file of the lesson is kept the
 * first time the page fetches it, so each step a student has opened works again offline, and the
 * page can ask for the rest at once ("Make the whole lesson available offline"). One cache holds
 * them all, each under its revision (src/offline/lesson-files.ts); a new version, once active,
 * drops what it no longer lists. It waits for the lesson's tabs to close before it takes over,
 * so nothing reloads under a student; the first visit is controlled at once.
 */
/// <reference lib="webworker" />
import {
  DOWNLOAD_HEADER,
  LESSON_CACHE,
  fileKey,
  NOT_OFFLINE_HEADER,
  type LessonFile,
  type LessonFilesRequest,
  type ManifestFile,
} from './lesson-files';

declare const self: ServiceWorkerGlobalScope & { __WB_MANIFEST: ManifestFile[] };

const FILES: readonly ManifestFile[] = self.__WB_MANIFEST;
const BASE = self.location.href;
/**
 * Each file by its address (no query), with the key it is kept under. The plugin appends the web
 * manifest and the icons again, without the sizes the build gave them: the first listing stands.
 */
const BY_URL = new Map<string, { file: ManifestFile; key: string }>();
for (const file of FILES) {
  const url = new URL(file.url, BASE).href;
  if (!BY_URL.has(url)) BY_URL.set(url, { file, key: fileKey(file, BASE) });
}
const INDEX = BY_URL.get(new URL('index.html', BASE).href);
/** What the service worker of the lesson's earlier versions kept (Workbox's precache of the whole site). */
const EARLIER_CACHES = [`workbox-precache-v2-${self.registration.scope}`, 'error-pictures'];

/**
 * A file fetched for keeping: a name without a hash is revalidated with the server, so that its
 * content is this revision's (a host that answers with 304 sends nothing again); a hashed name is
 * its content, so the copy the page's own visit just put in the HTTP cache will do.
 */
async function fetchForKeeping(file: ManifestFile): Promise<Response> {
  const response = await fetch(new URL(file.url, BASE), { cache: file.revision ? 'no-cache' : 'force-cache', credentials: 'same-origin' });
  if (!response.ok) throw new Error(`${file.url}: HTTP ${response.status}`);
  return response;
}

self.addEventListener('install', (event) => {
  event.waitUntil(
    (async () => {
      const cache = await caches.open(LESSON_CACHE);
      for (const { file, key } of BY_URL.values()) {
        if (file.later || (await cache.match(key))) continue;
        await cache.put(key, await fetchForKeeping(file));
      }
    })(),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    (async () => {
      const cache = await caches.open(LESSON_CACHE);
      const current = new Set([...BY_URL.values()].map(({ key }) => key));
      for (const request of await cache.keys()) if (!current.has(request.url)) await cache.delete(request);
      for (const name of EARLIER_CACHES) await caches.delete(name);
      await self.clients.claim();
    })(),
  );
});

/** The lesson's answer for a file that is not on this device while the network is gone. */
function notOffline(): Response {
  return new Response(null, { status: 504, statusText: 'Not available offline', headers: { [NOT_OFFLINE_HEADER]: '1' } });
}

/** A file of the lesson: from the cache, else from the network, kept for next time. */
async function lessonFile(event: FetchEvent, key: string): Promise<Response> {
  const cache = await caches.open(LESSON_CACHE);
  const kept = await cache.match(key);
  if (kept) return kept;
  let response: Response;
  try {
    response = await fetch(event.request);
  } catch {
    return notOffline();
  }
  if (response.status === 200) event.waitUntil(cache.put(key, response.clone()).catch(() => {}));
  return response;
}

self.addEventListener('fetch', (event) => {
  const { request } = event;
  // The page's own downloads go to the network; the page keeps them (src/app/offline.ts).
  if (request.method !== 'GET' || request.headers.has(DOWNLOAD_HEADER)) return;
  if (request.mode === 'navigate' && INDEX) {
    // ?step=…&lang=… and share links are the same page: every navigation gets it.
    event.respondWith(lessonFile(event, INDEX.key));
    return;
  }
  const url = new URL(request.url);
  const known = BY_URL.get(`${url.origin}${url.pathname}`);
  if (known) event.respondWith(lessonFile(event, known.key));
});

/** Every file of the lesson, and whether this device holds it. */
async function lessonFiles(): Promise<LessonFile[]> {
  const cache = await caches.open(LESSON_CACHE);
  const held = new Set((await cache.keys()).map((request) => request.url));
  return [...BY_URL.entries()].map(([url, { file, key }]) => ({ url, bytes: file.bytes, key, cached: held.has(key) }));
}

const isRequest = (data: unknown): data is LessonFilesRequest | { type: 'SKIP_WAITING' } =>
  typeof data === 'object' && data !== null && typeof (data as { type?: unknown }).type === 'string';

self.addEventListener('message', (event) => {
  const data: unknown = event.data;
  if (!isRequest(data)) return;
  if (data.type === 'SKIP_WAITING') {
    event.waitUntil(self.skipWaiting());
  } else if (data.type === 'lesson-files') {
    const port = event.ports[0];
    event.waitUntil(
      lessonFiles().then(
        (files) => port?.postMessage({ files }),
        () => port?.postMessage({ files: null }),
      ),
    );
  }
});
