/**
 * A WebGL2 context that plans for being lost.
 *
 * The listeners go on the canvas before getContext, so no loss is missed; `preventDefault` on
 * "webglcontextlost" tells the browser we will rebuild, which is what makes it fire
 * "webglcontextrestored" later. Every GL object dies with the context: the owner rebuilds all
 * of them from its CPU-side description in `onRestored`.
 */
export interface ContextHandlers {
  onLost(): void;
  onRestored(gl: WebGL2RenderingContext): void;
}

export class ContextUnavailableError extends Error {
  override readonly name = 'ContextUnavailableError';
}

export function createContext(
  canvas: HTMLCanvasElement,
  handlers: ContextHandlers,
  attributes: WebGLContextAttributes = {},
): {
  gl: WebGL2RenderingContext;
  dispose(): void;
} {
  const lost = (event: Event) => {
    event.preventDefault();
    handlers.onLost();
  };
  const restored = () => {
    if (gl) handlers.onRestored(gl);
  };
  canvas.addEventListener('webglcontextlost', lost);
  canvas.addEventListener('webglcontextrestored', restored);
  const gl = canvas.getContext('webgl2', { antialias: true, alpha: false, ...attributes });
  if (!gl) {
    canvas.removeEventListener('webglcontextlost', lost);
    canvas.removeEventListener('webglcontextrestored', restored);
    throw new ContextUnavailableError('This browser cannot give the page a WebGL2 context, which the lesson needs.');
  }
  return {
    gl,
    dispose() {
      canvas.removeEventListener('webglcontextlost', lost);
      canvas.removeEventListener('webglcontextrestored', restored);
    },
  };
}

/**
 * Makes a context answer as a device without some extensions would: `getExtension` gives null
 * for a name in `hidden()` and `getSupportedExtensions` leaves it out (asked each call, so a
 * change of device profile takes effect at the next query). An extension enabled before it was
 * hidden stays enabled inside GL, as WebGL gives no way back; the lab queries support again and
 * uploads anew after each change, so what it uploads follows the mask.
 */
export function maskExtensions(gl: WebGL2RenderingContext, hidden: () => ReadonlySet<string>): void {
  const getExtension = gl.getExtension.bind(gl) as (name: string) => unknown;
  const getSupported = gl.getSupportedExtensions.bind(gl);
  Object.defineProperty(gl, 'getExtension', {
    configurable: true,
    value: (name: string) => (hidden().has(name) ? null : getExtension(name)),
  });
  Object.defineProperty(gl, 'getSupportedExtensions', {
    configurable: true,
    value: () => getSupported()?.filter((name) => !hidden().has(name)) ?? null,
  });
}
