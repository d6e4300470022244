/**
 * A yardstick of `npm run bench:startup`: bench/yardsticks/three-startup's cube (the same box, colour PNG,
 * DXT1 map, MeshLambertMaterial, light and camera), drawn by three.js in a module Worker on the
 * canvas handed over as an OffscreenCanvas. It asks whether a first picture drawn off the page's
 * main thread comes sooner. `window.firstFrameAt` is the moment the Worker's render call returned,
 * on this page's clock. Built apart from the site (bench/yardsticks/three-worker/vite.config.ts).
 */
declare global {
  interface Window {
    firstFrameAt?: number;
  }
}

const canvas = document.getElementById('view') as HTMLCanvasElement;
const offscreen = canvas.transferControlToOffscreen();
const worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
worker.onmessage = (event: MessageEvent<{ renderedAt: number }>) => {
  // Both clocks from their own origins: the Worker's moment on this page's clock.
  window.firstFrameAt = event.data.renderedAt - performance.timeOrigin;
};
worker.postMessage({ canvas: offscreen, assets: new URL('../assets/', document.baseURI).href }, [offscreen]);
