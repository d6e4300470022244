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

export function createContext(canvas: HTMLCanvasElement, handlers: ContextHandlers, attributes: WebGLContextAttributes = {}): {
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
